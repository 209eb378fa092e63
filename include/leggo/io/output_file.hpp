#pragma once
// Output files that never destroy what leggo did not create and never leave
// half a file over a good one: the target must be absent or a regular file;
// the text goes to a fresh temporary file beside it, is flushed to disk and
// only then renamed over the target. Every write is checked, so a full disk
// is an error that names the file, not a silently truncated result.

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace leggo::io {

/// A file or folder could not be written, or may not be replaced. The
/// message names the path and the reason (strerror for system errors).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The path exists and is not leggo's to replace: bad input (exit 2), not a
/// failure of the system.
class OutputRefused : public OutputError {
 public:
  using OutputError::OutputError;
};

/// Throws OutputRefused unless `path` is absent or a regular file: a directory,
/// device, FIFO, socket or symbolic link is never replaced. `what` names the
/// option or role in the message (e.g. "--csv").
void requireReplaceableFile(const std::filesystem::path& path, std::string_view what);

/// Replace (or create) `path` with `text`, atomically: on any error the old
/// file is untouched and OutputError says why.
void writeFileAtomically(const std::filesystem::path& path, std::string_view text, std::string_view what);

/// Create `path`, which must not exist yet, holding `text`, flushed to disk
/// (for files inside a folder leggo is staging). OutputError on any error.
void writeNewFile(const std::filesystem::path& path, std::string_view text);

/// Make `folder` leggo's to write into (a suite or report folder, whose
/// files leggo then replaces by name): created when absent; an existing one
/// must be empty or already carry the marker `.leggo-folder`, else
/// OutputRefused. Writes the marker. OutputError when it cannot be created.
void claimOutputFolder(const std::filesystem::path& folder, std::string_view what);

/// Flush a folder's entries (a rename or a new file in it) to disk; best effort.
void syncFolder(const std::filesystem::path& folder);

/// A file written through a stream into a temporary file beside the target,
/// and moved over it by commit(). Destroyed without commit, the temporary is
/// removed and the target is untouched. Both throw OutputError.
class AtomicOutputFile {
 public:
  AtomicOutputFile(std::filesystem::path target, std::string what);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ofstream& stream() { return out_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::string what_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace leggo::io
