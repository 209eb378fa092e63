#pragma once
// One owner at a time: an advisory lock on a file that names its holder.
//
// OwnerLock locks a file with an open-file-description lock (fcntl
// F_OFD_SETLK: released by the kernel when its holder dies, kill -9
// included; honoured over NFS) and writes the holder's PID, command and
// start time into it, for the message of whoever is refused. A lock file
// left by a dead holder is free to take; taking it over is said in note().
// The holder removes the file when it lets go.
//
// Used for run folders (FolderLock: a Slurm task submitted twice must not
// splice its log into the first one's) and for the two ends of a
// shared-memory link (one driver, one controller per link).

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace leggo::io {

class OwnerLock {
 public:
  /// Takes the lock of `path` for `command` (e.g. "leggo run"), creating
  /// the file. Returns nullptr when another process holds it, with
  /// `holder` set to "PID 12 (leggo run, started …)" (or "another
  /// process"). Throws OutputRefused when `path` is not a regular file,
  /// OutputError when it cannot be created or locked.
  static std::unique_ptr<OwnerLock> tryTake(const std::filesystem::path& path, std::string_view command,
                                            std::string& holder);
  ~OwnerLock();
  OwnerLock(const OwnerLock&) = delete;
  OwnerLock& operator=(const OwnerLock&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// "PID 12 (leggo run, started …)" of a holder that died holding it; empty if none.
  const std::string& previousHolder() const { return previous_; }

 private:
  OwnerLock(std::filesystem::path path, int fd, std::string previous);
  std::filesystem::path path_;
  int fd_ = -1;
  std::string previous_;
};

/// The lock of an output folder: the hidden file `.<name>.lock` beside it.
class FolderLock {
 public:
  /// Throws OutputRefused naming the holder when another process writes the folder.
  FolderLock(const std::filesystem::path& folder, std::string_view command);

  static std::filesystem::path lockPath(const std::filesystem::path& folder);
  const std::filesystem::path& path() const { return lock_->path(); }
  /// "took over the lock of 'D' left by PID 123 (leggo run, …), which is no longer running"; empty if none.
  const std::string& note() const { return note_; }

 private:
  std::unique_ptr<OwnerLock> lock_;
  std::string note_;
};

}  // namespace leggo::io
