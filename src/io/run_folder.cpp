#include "leggo/io/run_folder.hpp"

#include <fcntl.h>
#include <stdio.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace leggo::io {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kMarker = kRunFolderEntries[0];
constexpr std::uintmax_t kMaxMetricsBytes = 1 << 20;  // metrics.json is a few kB

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

bool isRunEntry(const std::string& name) {
  return std::find(kRunFolderEntries.begin(), kRunFolderEntries.end(), name) != kRunFolderEntries.end();
}

// Whether metrics.json in `folder` says the run completed.
bool saysComplete(const fs::path& folder) {
  const fs::path metrics = folder / "metrics.json";
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(metrics, ec))) return false;
  const std::uintmax_t size = fs::file_size(metrics, ec);
  if (ec || size > kMaxMetricsBytes) return false;
  std::string text(static_cast<std::size_t>(size), '\0');
  std::ifstream in(metrics, std::ios::binary);
  if (!in.read(text.data(), static_cast<std::streamsize>(size))) return false;
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  return json.is_object() && json.contains("complete") && json["complete"] == true;
}

void removeOurs(const fs::path& folder) {
  std::error_code ec;
  fs::remove_all(folder, ec);
  if (ec) throw OutputError("cannot remove " + quote(folder) + ": " + ec.message());
}

// rename(2) that never replaces: renameat2's RENAME_NOREPLACE where the file
// system has it, else a plain rename after the caller's check.
void renameNoReplace(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno == EINVAL || errno == ENOSYS || errno == EOPNOTSUPP) {
    if (::rename(from.c_str(), to.c_str()) == 0) return;
  }
  throw OutputError("cannot move " + quote(from) + " to " + quote(to) + ": " + std::strerror(errno));
}

}  // namespace

FolderInspection inspectFolder(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (st.type() == fs::file_type::not_found) return {FolderState::Absent, ""};
  if (ec) return {FolderState::Foreign, "cannot be inspected (" + ec.message() + ")"};
  if (st.type() == fs::file_type::symlink) return {FolderState::Foreign, "is a symbolic link"};
  if (st.type() != fs::file_type::directory) return {FolderState::Foreign, "is not a folder"};
  bool any = false, marker = false, metrics = false;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
    any = true;
    const std::string name = it->path().filename().string();
    if (!isRunEntry(name)) return {FolderState::Foreign, "holds " + quote(name) + ", which a run does not write"};
    if (!fs::is_regular_file(it->symlink_status(ec))) {
      return {FolderState::Foreign, "holds " + quote(name) + ", which is not a regular file"};
    }
    marker = marker || name == kMarker;
    metrics = metrics || name == "metrics.json";
  }
  if (ec) return {FolderState::Foreign, "cannot be listed (" + ec.message() + ")"};
  if (!any) return {FolderState::Empty, ""};
  // Folders from before the marker existed are recognised by their metrics.json.
  if (!marker && !metrics) return {FolderState::Foreign, "has no " + std::string(kMarker) + " marker"};
  return {saysComplete(path) ? FolderState::Complete : FolderState::Incomplete, ""};
}

bool isPlainName(std::string_view name) {
  if (name.empty() || name.size() > 128 || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-' || c == '+';
  });
}

RunFolder::RunFolder(const std::string& target) {
  fs::path p = fs::path(target).lexically_normal();
  if (!p.empty() && !p.has_filename()) p = p.parent_path();  // "D/" names D
  const std::string last = p.filename().string();
  if (p.empty() || last == "." || last == ".." || last == "/") {
    throw OutputRefused("run folder " + quote(target) + " names no folder of its own; give one, e.g. runs/flat");
  }
  target_ = p;
  staging_ = p.string() + ".partial";
  old_ = p.string() + ".old";

  std::error_code ec;
  if (target_.has_parent_path()) {
    fs::create_directories(target_.parent_path(), ec);
    if (ec) throw OutputError("cannot create " + quote(target_.parent_path()) + ": " + ec.message());
  }
  lock_.emplace(target_, "leggo run");
  if (!lock_->note().empty()) notes_.push_back(lock_->note());
  recover();
  const FolderInspection t = inspectFolder(target_);
  if (t.state == FolderState::Foreign) {
    throw OutputRefused("run folder " + quote(target_) + " exists and " + t.reason +
                        "; leggo replaces only its own run folders. Give another --out, or move it away");
  }
  clearStaging();
  if (!fs::create_directory(staging_, ec) || ec) {
    throw OutputError("cannot create " + quote(staging_) + ": " + (ec ? ec.message() : "it exists"));
  }
  writeNewFile(staging_ / kMarker, "leggo run folder: written by `leggo run`; the next run over it may replace it\n");
}

// A publish cut short leaves `old_` (the previous run) and perhaps the new
// run in `staging_`, without a target: finish it when the new run is
// complete, else put the previous run back. With a target, `old_` is a
// superseded run whose removal was cut short.
void RunFolder::recover() {
  const FolderInspection old = inspectFolder(old_);
  if (old.state == FolderState::Absent) return;
  if (old.state == FolderState::Foreign) {
    throw OutputRefused(quote(old_) + " exists and " + old.reason +
                        "; leggo uses that name while it replaces " + quote(target_) + ". Move it away");
  }
  if (inspectFolder(target_).state != FolderState::Absent) {
    removeOurs(old_);
    return;
  }
  if (inspectFolder(staging_).state == FolderState::Complete) {
    renameNoReplace(staging_, target_);
    removeOurs(old_);
    notes_.push_back("finished an interrupted publish: " + quote(target_) + " now holds the run that was left in " +
                     quote(staging_));
  } else {
    renameNoReplace(old_, target_);
    notes_.push_back("restored " + quote(target_) + " from " + quote(old_) + ", left by an interrupted publish");
  }
  syncFolder(target_.has_parent_path() ? target_.parent_path() : fs::path("."));
}

void RunFolder::clearStaging() {
  const FolderInspection s = inspectFolder(staging_);
  if (s.state == FolderState::Absent) return;
  if (s.state == FolderState::Foreign) {
    throw OutputRefused(quote(staging_) + " exists and " + s.reason + "; leggo stages the run for " +
                        quote(target_) + " there. Move it away");
  }
  if (s.state == FolderState::Incomplete) {
    notes_.push_back("removed the unfinished run left in " + quote(staging_) + " by an earlier, interrupted run");
  }
  removeOurs(staging_);
}

fs::path RunFolder::publish(bool complete) {
  const FolderInspection t = inspectFolder(target_);
  if (t.state == FolderState::Foreign) {
    throw OutputRefused(quote(target_) + " changed during the run and now " + t.reason + "; this run stays in " +
                        quote(staging_));
  }
  if (!complete && t.state == FolderState::Complete) return staging_;
  if (t.state == FolderState::Absent) {
    renameNoReplace(staging_, target_);
  } else {
    replaceTarget();
  }
  syncFolder(target_.has_parent_path() ? target_.parent_path() : fs::path("."));
  return target_;
}

// Swap staging and target in one step, then remove the previous run (now in
// staging). Without RENAME_EXCHANGE: target -> old, staging -> target, remove
// old; recover() repairs a kill between the two renames.
void RunFolder::replaceTarget() {
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    removeOurs(staging_);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP) {
    throw OutputError("cannot move " + quote(staging_) + " over " + quote(target_) + ": " + std::strerror(errno));
  }
  renameNoReplace(target_, old_);
  try {
    renameNoReplace(staging_, target_);
  } catch (...) {
    renameNoReplace(old_, target_);
    throw;
  }
  removeOurs(old_);
}

void RunFolder::discard() {
  const FolderState s = inspectFolder(staging_).state;
  if (s != FolderState::Foreign && s != FolderState::Absent) removeOurs(staging_);
}

}  // namespace leggo::io
