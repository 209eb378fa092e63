#include "leggo/config/yaml_section.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "leggo/config/nearest_name.hpp"

namespace leggo::config {
namespace {

std::string formatNumber(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size());
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

// Whether `text` is a number in plain decimal notation: an optional sign,
// digits with at most one point (at least one digit), an optional exponent
// — or, for a whole number, digits only, without a leading zero. yaml-cpp
// would also read 0x10 as 16 and 010 as 8 (octal), and YAML 1.1 allows
// 1_000: a configuration file says what it means in decimal.
bool isDecimal(const std::string& text, bool whole) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  const std::size_t int_start = i;
  while (i < n && std::isdigit(static_cast<unsigned char>(text[i])) != 0) ++i;
  const std::size_t int_digits = i - int_start;
  if (whole) return i == n && int_digits > 0 && (int_digits == 1 || text[int_start] != '0');
  std::size_t frac_digits = 0;
  if (i < n && text[i] == '.') {
    ++i;
    const std::size_t frac_start = i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i])) != 0) ++i;
    frac_digits = i - frac_start;
  }
  if (int_digits + frac_digits == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    const std::size_t exp_start = i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i])) != 0) ++i;
    if (i == exp_start) return false;
  }
  return i == n;
}

// Why `node` is not a number as leggo's files write one (empty if it is):
// quoted or tagged (a string), or not in decimal notation, or a denormal
// (0 < |v| < DBL_MIN: 1e-320 passed a "(0, max]" check as if it were
// something, where no quantity leggo reads is that small). Infinities and
// NaN are left to the range, which never contains them.
std::string notANumber(const YAML::Node& node, bool whole, double& value) {
  if (!node.IsScalar()) return scalarText(node);
  const std::string& text = node.Scalar();
  if (node.Tag() != "?") {
    return "the text '" + text + "' (quoted or tagged); write numbers as plain YAML numbers, without quotes";
  }
  if (text == ".inf" || text == "+.inf" || text == "-.inf" || text == ".nan" || text == ".Inf" ||
      text == "-.Inf" || text == ".NaN") {
    value = text.find("nan") != std::string::npos || text.find("NaN") != std::string::npos
                ? std::numeric_limits<double>::quiet_NaN()
                : (text[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
    return "";
  }
  if (!isDecimal(text, whole)) {
    const std::size_t d = text.find_first_not_of("+-");
    const bool radix = d != std::string::npos && d + 1 < text.size() && text[d] == '0' &&
                       (text[d + 1] == 'x' || text[d + 1] == 'X' || text[d + 1] == 'o' ||
                        std::isdigit(static_cast<unsigned char>(text[d + 1])) != 0);
    return "'" + text + "', which is not a " + (whole ? "whole number in decimal digits" : "decimal number") +
           (radix ? " (no hex, octal or leading zeros)" : "");
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  if (std::fpclassify(value) == FP_SUBNORMAL || (value == 0.0 && errno == ERANGE)) {
    return text + ", a denormal number (magnitude below 2.2e-308): nothing leggo reads is that small; write 0 "
                  "where 0 is allowed";
  }
  return "";
}

// The line of a '---' (or '...') marker that follows content, or 0.
int secondDocumentLine(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  bool content = false;
  for (int n = 1; std::getline(in, line); ++n) {
    const bool marker = (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    if (marker && content) return n;
    const auto first = line.find_first_not_of(" \t\r");
    if (!marker && first != std::string::npos && line[first] != '#') content = true;
  }
  return 0;
}

thread_local KeyRecorder* t_recorder = nullptr;

// "command[3].vx" -> "command[].vx": one entry per key, whichever item.
std::string withoutIndices(const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '[') {
      out += "[]";
      while (i < path.size() && path[i] != ']') ++i;
    } else {
      out += path[i];
    }
  }
  return out;
}

}  // namespace

KeyRecorder::KeyRecorder() : previous_(t_recorder) { t_recorder = this; }
KeyRecorder::~KeyRecorder() { t_recorder = previous_; }

void KeyRecorder::add(KeyDoc doc) {
  if (doc.fallback.empty() && optional_.count(doc.path) > 0) doc.fallback = kOptional;
  for (KeyDoc& k : keys_) {
    if (k.path != doc.path) continue;
    if (k.fallback.empty()) k.fallback = doc.fallback;
    return;
  }
  keys_.push_back(std::move(doc));
}

void KeyRecorder::markOptional(const std::string& path) {
  optional_.insert(path);
  for (KeyDoc& k : keys_)
    if (k.path == path && k.fallback.empty()) k.fallback = kOptional;
}

void Section::record(std::string_view key, std::string type, std::string allowed, std::string_view unit,
                     std::string_view description, std::string fallback) const {
  if (t_recorder == nullptr) return;
  t_recorder->add({withoutIndices(path(key)), std::move(type), std::move(allowed), std::string(unit),
                   std::string(description), std::move(fallback)});
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = min_exclusive ? v > min : v >= min;
  const bool below = max_exclusive ? v < max : v <= max;
  return above && below;
}

std::string Range::describe() const {
  return std::string(min_exclusive ? "(" : "[") + formatNumber(min) + ", " + formatNumber(max) +
         (max_exclusive ? ")" : "]");
}

Section::Section(std::shared_ptr<const std::string> file, YAML::Node node, std::string prefix,
                 int line)
    : file_(std::move(file)), node_(std::move(node)), prefix_(std::move(prefix)), line_(line) {
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) {
      throw ConfigError(*file_, lineOf(entry.first), path(key), "key given twice");
    }
    keys_.push_back(key);
  }
}

Section Section::parseString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  YAML::Node root;
  try {
    // One document only: a second one after '---' would be silently
    // ignored by YAML::Load. (YAML::LoadAll would see it, but hangs on some
    // malformed input in yaml-cpp 0.7 — found by fuzz_controller.) A
    // document marker is '---' at the start of a line; leggo's files have
    // no block scalars in which such a line could be text.
    if (const int line = secondDocumentLine(text); line > 0) {
      throw ConfigError(name, line, "", "a second YAML document (after '---'): a leggo file holds exactly one");
    }
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(name, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) throw ConfigError(name, 0, "", "the file is empty");
  if (!root.IsMap()) throw ConfigError(name, root.Mark().line + 1, "", "expected a mapping of keys at the top level");
  return Section(file, root, "", std::max(1, root.Mark().line + 1));
}

Section Section::parseFile(const std::string& path) {
  // Checked before reading: a FIFO would block and /dev/zero never ends.
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) throw ConfigError(path, 0, "", "cannot open the file: it does not exist");
  if (ec) throw ConfigError(path, 0, "", "cannot open the file: " + ec.message());
  if (st.type() == fs::file_type::directory) throw ConfigError(path, 0, "", "is a folder, not a YAML file");
  if (st.type() != fs::file_type::regular) {
    throw ConfigError(path, 0, "", "is not a regular file (a device, FIFO or socket); give a YAML file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw ConfigError(path, 0, "", "cannot read the file size: " + ec.message());
  if (size > kMaxFileBytes) {
    throw ConfigError(path, 0, "", "is " + std::to_string(size) + " bytes; a configuration file is at most " +
                                       std::to_string(kMaxFileBytes) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "", "cannot open the file");
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(size))) throw ConfigError(path, 0, "", "cannot read the file");
  return parseString(text, path);
}

Section Section::parseFile(const std::string& path, const Overrides& overrides) {
  Section parsed = parseFile(path);
  if (overrides.empty()) return parsed;
  YAML::Node root = YAML::Clone(parsed.node_);
  applyOverrides(root, path, overrides);
  return Section(parsed.file_, root, "", parsed.line_);
}

std::string Section::path(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

int Section::lineOf(const YAML::Node& node) const {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

bool Section::contains(std::string_view key) const {
  asked_.insert(std::string(key));  // a loader asking for it: allowed here
  for (const auto& k : keys_)
    if (k == key) return true;
  return false;
}

// A loader that asks whether a key is there treats it as optional.
bool Section::has(std::string_view key) const {
  if (t_recorder != nullptr) t_recorder->markOptional(withoutIndices(path(key)));
  return contains(key);
}

bool Section::isMapping(std::string_view key) const {
  return has(key) && node_[std::string(key)].IsMap();
}

void Section::fail(std::string_view key, const std::string& message) const {
  for (const auto& entry : node_) {
    // The key's own line: for a scalar it holds the value too, and for a
    // nested section it is the line a reader looks for.
    if (entry.first.Scalar() == key) throw ConfigError(*file_, lineOf(entry.first), path(key), message);
  }
  throw ConfigError(*file_, line_, path(key), message);
}

YAML::Node Section::require(std::string_view key, std::string_view description) {
  if (!contains(key)) {
    // A key here that nothing has read and that looks like a typo of this
    // one (not for names of one or two letters: x beside y is no typo).
    std::vector<std::string> unread;
    for (const auto& k : keys_)
      if (consumed_.count(k) == 0 && k.size() >= 3) unread.push_back(k);
    const std::string typo = key.size() >= 3 ? nearestName(key, unread) : "";
    if (!typo.empty()) {
      fail(typo, "unknown key; did you mean '" + std::string(key) + "'? ('" + std::string(key) +
                     "' is required here: " + std::string(description) + ")");
    }
    fail(key, "missing (" + std::string(description) + ")");
  }
  consumed_.insert(std::string(key));
  return node_[std::string(key)];
}

double Section::number(std::string_view key, Range range, std::string_view unit,
                       std::string_view description) {
  record(key, "number", range.describe(), unit, description);
  const YAML::Node value = require(key, description);
  const std::string expected = "expected " + std::string(description) + " in " + range.describe() +
                               (unit.empty() ? "" : " " + std::string(unit));
  double v = 0.0;
  if (const std::string why = notANumber(value, false, v); !why.empty()) fail(key, expected + ", got " + why);
  if (!range.contains(v)) fail(key, expected + ", got " + formatNumber(v));
  return v;
}

long long Section::integer(std::string_view key, long long min, long long max, std::string_view unit,
                           std::string_view description) {
  record(key, "whole number", "[" + std::to_string(min) + ", " + std::to_string(max) + "]", unit, description);
  const YAML::Node value = require(key, description);
  const std::string expected = "expected " + std::string(description) + " as a whole number in [" +
                               std::to_string(min) + ", " + std::to_string(max) + "]" +
                               (unit.empty() ? "" : " " + std::string(unit));
  double ignored = 0.0;
  if (const std::string why = notANumber(value, true, ignored); !why.empty()) fail(key, expected + ", got " + why);
  long long v = 0;
  try {
    v = value.as<long long>();  // decimal digits by now ("1.5", "1e3", "0x10" and "010" were refused)
  } catch (const YAML::BadConversion&) {
    fail(key, expected + ", got " + scalarText(value) + " (too large)");
  }
  if (v < min || v > max) fail(key, expected + ", got " + std::to_string(v));
  return v;
}

double Section::numberOr(std::string_view key, double fallback, Range range, std::string_view unit,
                         std::string_view description) {
  record(key, "number", range.describe(), unit, description, formatNumber(fallback));
  return contains(key) ? number(key, range, unit, description) : fallback;
}

bool Section::boolean(std::string_view key, std::string_view description) {
  record(key, "true or false", "", "", description);
  const YAML::Node value = require(key, description);
  const std::string expected = "expected " + std::string(description) + " as true or false";
  if (!value.IsScalar()) fail(key, expected + ", got " + scalarText(value));
  if (value.Tag() != "?") fail(key, expected + " without quotes, got the text '" + value.Scalar() + "'");
  const std::string& v = value.Scalar();
  if (v == "true" || v == "True" || v == "yes") return true;
  if (v == "false" || v == "False" || v == "no") return false;
  fail(key, expected + ", got " + scalarText(value));
}

std::string Section::text(std::string_view key, std::string_view description) {
  record(key, "text", "", "", description);
  const YAML::Node value = require(key, description);
  if (!value.IsScalar() || value.Scalar().empty()) {
    fail(key, "expected " + std::string(description) + " as text, got " + scalarText(value));
  }
  return value.Scalar();
}

Eigen::Vector3d Section::vector3(std::string_view key, Range range, std::string_view unit,
                                 std::string_view description) {
  record(key, "[x, y, z]", "each in " + range.describe(), unit, description);
  const YAML::Node value = require(key, description);
  const std::string expected = "expected " + std::string(description) + " as [x, y, z], each in " +
                               range.describe() + (unit.empty() ? "" : " " + std::string(unit));
  if (!value.IsSequence() || value.size() != 3) fail(key, expected + ", got " + scalarText(value));
  Eigen::Vector3d out;
  for (std::size_t i = 0; i < 3; ++i) {
    double v = 0.0;
    if (const std::string why = notANumber(value[i], false, v); !why.empty()) {
      fail(key, expected + ", got " + why + " at index " + std::to_string(i));
    }
    if (!range.contains(v)) {
      fail(key, expected + ", got " + formatNumber(v) + " at index " + std::to_string(i));
    }
    out[static_cast<Eigen::Index>(i)] = v;
  }
  return out;
}

Section Section::section(std::string_view key, std::string_view description) {
  record(key, "mapping", "", "", description);
  const YAML::Node value = require(key, description);
  if (!value.IsMap()) {
    fail(key, "expected a mapping (" + std::string(description) + "), got " + scalarText(value));
  }
  int key_line = line_;
  for (const auto& entry : node_)
    if (entry.first.Scalar() == key) key_line = lineOf(entry.first);
  return Section(file_, value, path(key), key_line);
}

std::vector<Section> Section::list(std::string_view key, std::string_view description) {
  record(key, "list of mappings", "at least one", "", description);
  const YAML::Node value = require(key, description);
  if (!value.IsSequence()) {
    fail(key, "expected a list (" + std::string(description) + "), got " + scalarText(value));
  }
  if (value.size() == 0) {
    fail(key, "is an empty list (" + std::string(description) + "): give at least one item, or leave the key out");
  }
  std::vector<Section> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    const std::string name = path(key) + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) {
      throw ConfigError(*file_, lineOf(item), name, "expected a mapping (" + std::string(description) + "), got " + scalarText(item));
    }
    out.push_back(Section(file_, item, name, lineOf(item)));
  }
  return out;
}

std::vector<double> Section::numbers(std::string_view key, Range range, std::string_view unit,
                                     std::string_view description) {
  record(key, "list of numbers", "each in " + range.describe(), unit, description);
  const YAML::Node value = require(key, description);
  const std::string expected = "expected " + std::string(description) + " in " + range.describe() +
                               (unit.empty() ? "" : " " + std::string(unit));
  if (!value.IsSequence() || value.size() == 0) fail(key, "expected a non-empty list: " + expected + ", got " + scalarText(value));
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    const std::string name = path(key) + "[" + std::to_string(i) + "]";
    double v = 0.0;
    if (const std::string why = notANumber(item, false, v); !why.empty()) {
      throw ConfigError(*file_, lineOf(item), name, expected + ", got " + why);
    }
    if (!range.contains(v)) throw ConfigError(*file_, lineOf(item), name, expected + ", got " + formatNumber(v));
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Section::texts(std::string_view key, std::string_view description) {
  record(key, "list of texts", "at least one", "", description);
  const YAML::Node value = require(key, description);
  if (!value.IsSequence() || value.size() == 0) {
    fail(key, "expected a non-empty list (" + std::string(description) + "), got " + scalarText(value));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    if (!item.IsScalar() || item.Scalar().empty()) {
      throw ConfigError(*file_, lineOf(item), path(key) + "[" + std::to_string(i) + "]",
                        "expected " + std::string(description) + " as text, got " + scalarText(item));
    }
    out.push_back(item.Scalar());
  }
  return out;
}

namespace {
int markLine(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

// The leaves of an overrides mapping, each named by its dotted path.
void collectOverrides(const YAML::Node& map, const std::string& prefix, const std::string& section, const std::string& file,
                      Overrides& out) {
  for (const auto& entry : map) {
    const std::string key = prefix + (prefix.empty() ? "" : ".") + entry.first.Scalar();
    const int line = markLine(entry.first);
    if (entry.second.IsMap()) {
      if (entry.second.size() == 0) throw ConfigError(file, line, section + "." + key, "expected a value or keys under it, got an empty mapping");
      collectOverrides(entry.second, key, section, file, out);
      continue;
    }
    if (!entry.second.IsScalar() && !entry.second.IsSequence())
      throw ConfigError(file, line, section + "." + key, "expected a value (a number, a word or a list), got nothing");
    for (const auto& item : entry.second) {
      if (!item.IsScalar() && !item.IsSequence())
        throw ConfigError(file, line, section + "." + key, "a list of values may hold numbers, words and lists, not mappings");
    }
    for (const Override& had : out)
      if (had.key == key) throw ConfigError(file, line, section + "." + key, "set twice (line " + std::to_string(had.line) + " sets it too)");
    out.push_back({key, flowText(entry.second), file, line, section + "." + key});
  }
}
}  // namespace

std::vector<std::string> Section::values(std::string_view key, std::string_view description) {
  record(key, "list of values", "at least one", "", description);
  const YAML::Node value = require(key, description);
  if (!value.IsSequence() || value.size() == 0) {
    fail(key, "expected a non-empty list (" + std::string(description) + "), got " + scalarText(value));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    if (!item.IsScalar() && !item.IsSequence()) {
      throw ConfigError(*file_, lineOf(item), path(key) + "[" + std::to_string(i) + "]",
                        "expected " + std::string(description) + " (a number, a word or a list), got " + scalarText(item));
    }
    out.push_back(flowText(item));
  }
  return out;
}

Overrides Section::overrides(std::string_view key, std::string_view description, bool allow_empty) {
  record(key, "mapping of keys to values", "the other file's keys", "", description);
  const YAML::Node value = require(key, description);
  if (!value.IsMap() || (value.size() == 0 && !allow_empty)) {
    fail(key, "expected a non-empty mapping (" + std::string(description) + "), got " + scalarText(value));
  }
  Overrides out;
  collectOverrides(value, "", path(key), *file_, out);
  return out;
}

void Section::finish() const {
  const std::vector<std::string> allowed(asked_.begin(), asked_.end());
  for (const auto& key : keys_) {
    if (consumed_.count(key) != 0) continue;
    std::string list;
    for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
    const std::string nearest = nearestName(key, allowed);
    const std::string message = "unknown key" + (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") +
                                (list.empty() ? " (none is allowed here)" : " (allowed here: " + list + ")");
    for (const auto& entry : node_) {
      if (entry.first.Scalar() == key) throw ConfigError(*file_, lineOf(entry.first), path(key), message);
    }
  }
}

int lineOfKey(const std::string& path, std::string_view dotted_key) {
  try {
    YAML::Node node = YAML::LoadFile(path);
    std::string_view rest = dotted_key;
    int line = 0;
    while (!rest.empty()) {
      const std::size_t dot = rest.find('.');
      const std::string part(rest.substr(0, dot));
      rest = dot == std::string_view::npos ? std::string_view{} : rest.substr(dot + 1);
      if (!node.IsMap()) return line;
      YAML::Node next;
      for (const auto& entry : node) {
        if (entry.first.Scalar() == part) {
          line = entry.first.Mark().line + 1;
          next = entry.second;
        }
      }
      if (!next.IsDefined()) return line;
      node = next;
    }
    return line;
  } catch (const YAML::Exception&) {
    return 0;
  }
}

}  // namespace leggo::config
