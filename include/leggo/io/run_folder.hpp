#pragma once
// A run folder's life: staged beside its target, published over it at the
// end, never destroying what leggo did not create.
//
// - The target may be absent, an empty folder, or a leggo run folder: one
//   that holds nothing but what a run writes (kRunFolderEntries). Anything
//   else — a regular file, a folder with other files in it — is refused
//   before the run starts.
// - The run is written into `<target>.partial`; a complete run then replaces
//   the target. An incomplete (interrupted) run replaces only an absent or
//   incomplete target: a complete run is never replaced by an incomplete one,
//   which then stays in `<target>.partial`.
// - Publishing is one atomic exchange of the two folders (renameat2), or,
//   where the file system cannot exchange, two renames through
//   `<target>.old`; a publish cut short by a kill is finished or rolled back
//   by the next RunFolder on the same target.
// - One run at a time: a RunFolder holds the target's FolderLock from
//   before it touches anything until it is destroyed (after publish()); a
//   second RunFolder on the same target is refused, naming the holder.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "leggo/io/owner_lock.hpp"
#include "leggo/io/output_file.hpp"

namespace leggo::io {

/// Everything a run writes into its folder; the marker comes first.
inline constexpr std::array<std::string_view, 8> kRunFolderEntries = {
    ".leggo-run", "log.csv", "log.h5", "log.mcap", "log_columns.json", "metrics.json", "scenario.yaml", "video.mp4"};

/// What a path is, as far as replacing it goes.
enum class FolderState {
  Absent,      ///< nothing there
  Empty,       ///< an empty folder
  Incomplete,  ///< a leggo run folder whose metrics.json does not say complete: true
  Complete,    ///< a leggo run folder of a finished run
  Foreign,     ///< anything else: never replaced
};

struct FolderInspection {
  FolderState state = FolderState::Absent;
  std::string reason;  ///< for Foreign: why (what it is, or the first foreign entry)
};

/// Classify `path` without changing anything.
FolderInspection inspectFolder(const std::filesystem::path& path);

/// A single path component usable as a folder name: letters, digits and
/// `._+-`, not starting with a dot, at most 128 characters. Scenario names
/// become default run folders, so they must never climb out of `runs/`.
bool isPlainName(std::string_view name);

class RunFolder {
 public:
  /// Locks `target` (a trailing slash is fine), finishes or rolls back an
  /// interrupted publish, and creates a fresh staging folder holding the
  /// marker. Throws OutputRefused when another run holds the target's lock,
  /// or the target or a staging sibling is not leggo's to replace;
  /// OutputError when it cannot be created.
  explicit RunFolder(const std::string& target);

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  /// What preparing did that the user should hear about (one line each).
  const std::vector<std::string>& notes() const { return notes_; }

  /// Publish the staged run (see the header comment). Returns the folder that
  /// now holds this run: the target, or the staging folder when an
  /// incomplete run could not replace a complete one. Throws OutputError
  /// (the staged run left where it is) when the target changed meanwhile
  /// into something that may not be replaced, or a rename fails.
  std::filesystem::path publish(bool complete);

  /// Remove the staging folder (after a failure; nothing is published).
  void discard();

 private:
  void recover();
  void clearStaging();
  void replaceTarget();

  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::filesystem::path old_;
  std::vector<std::string> notes_;
  std::optional<FolderLock> lock_;  // held from construction to destruction
};

}  // namespace leggo::io
