#include "leggo/config/overrides.hpp"

#include <sstream>

#include "leggo/config/config_error.hpp"

namespace leggo::config {
namespace {

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '.')) parts.push_back(part);
  if (!key.empty() && key.back() == '.') parts.emplace_back();
  return parts;
}

std::string keysOf(const YAML::Node& map) {
  std::string names;
  for (const auto& entry : map) names += (names.empty() ? "" : ", ") + entry.first.Scalar();
  return names.empty() ? "none" : names;
}

// The override's error: at its own file, line and key.
[[noreturn]] void failAt(const Override& o, const std::string& message) {
  throw ConfigError(o.file, o.line, o.origin, message);
}

}  // namespace

void emitValue(YAML::Emitter& out, const YAML::Node& node) {
  if (node.IsSequence()) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& item : node) emitValue(out, item);
    out << YAML::EndSeq;
  } else if (node.IsScalar()) {
    // yaml-cpp marks a quoted scalar with the tag "!" and a plain one with "?".
    if (node.Tag() == "!") out << YAML::SingleQuoted;
    out << node.Scalar();
  } else {
    out << YAML::Null;
  }
}

std::string flowText(const YAML::Node& node) {
  YAML::Emitter out;
  emitValue(out, node);
  return out.c_str();
}

void applyOverrides(YAML::Node& root, const std::string& path, const Overrides& overrides) {
  for (const Override& o : overrides) {
    const std::vector<std::string> parts = splitKey(o.key);
    for (const std::string& p : parts)
      if (p.empty()) failAt(o, "'" + o.key + "' is not a dotted key of " + path);
    YAML::Node at = root;
    std::string walked;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      const YAML::Node& here = at;  // const: looking a key up must not add it
      const YAML::Node next = here[parts[i]];
      walked += (walked.empty() ? "" : ".") + parts[i];
      if (!next.IsDefined() || !next.IsMap()) {
        failAt(o, path + " has no section '" + walked + "' (there: " + keysOf(at) + ")");
      }
      at.reset(next);  // rebinds (operator= would overwrite what `at` refers to)
    }
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      failAt(o, "'" + o.value + "' is not a YAML value: " + e.msg);
    }
    at[parts.back()] = value;
  }
}

void rethrowAtOverride(const ConfigError& error, const std::string& path, const Overrides& overrides) {
  // The last override of a key is the one that took effect.
  for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
    const Override& o = *it;
    const std::string& k = error.key();
    const bool at = k == o.key || k.rfind(o.key + ".", 0) == 0 || k.rfind(o.key + "[", 0) == 0;
    if (at) failAt(o, error.message() + " (overriding " + path + "'s " + o.key + ")");
  }
}

}  // namespace leggo::config
