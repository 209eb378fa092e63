#pragma once
// One writer per output folder: an advisory lock held by the process that
// writes a run (or a campaign) from before its first file until it has
// published, so that a second `leggo run --out D` (a Slurm task submitted
// twice, two terminals) is refused at once instead of interleaving its log
// into the first one's.
//
// The lock is the hidden file `.<name>.lock` beside the folder, locked with
// an open-file-description lock (fcntl F_OFD_SETLK: released by the kernel
// when its holder dies, kill -9 included; honoured over NFS), holding the
// holder's PID, command and start time for the refusal's message. A lock
// file left by a dead holder is free to take; taking it over is said in
// note(). The holder removes the file when it is done.

#include <filesystem>
#include <string>
#include <string_view>

namespace leggo::io {

class FolderLock {
 public:
  /// Takes the lock of `folder` for `command` (e.g. "leggo run"). Throws
  /// OutputRefused naming the holder when another process holds it, and
  /// OutputError when the lock file cannot be created.
  FolderLock(const std::filesystem::path& folder, std::string_view command);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  /// The lock file's path: `.<name>.lock` beside the folder.
  static std::filesystem::path lockPath(const std::filesystem::path& folder);
  const std::filesystem::path& path() const { return path_; }
  /// "took over the lock of 'D' left by PID 123 (leggo run, …), which is no longer running"; empty if none.
  const std::string& note() const { return note_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::string note_;
};

}  // namespace leggo::io
