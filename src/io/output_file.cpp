#include "leggo/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace leggo::io {
namespace fs = std::filesystem;

namespace {

std::string systemError(const std::string& doing, const fs::path& path, int error) {
  return "cannot " + doing + " " + path.string() + ": " + std::strerror(error);
}

// Write all of `text` to `fd`, then fsync: a short write, ENOSPC or EIO all
// become an OutputError naming `path`.
void writeAll(int fd, std::string_view text, const fs::path& path) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw OutputError(systemError("write", path, errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) throw OutputError(systemError("flush", path, errno));
}

const char* kindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::symlink: return "a symbolic link";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

fs::path folderOf(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

// A new, empty, uniquely named file beside `target` (hidden, so a crash
// leaves nothing that looks like a result), with the usual 0666 & ~umask.
fs::path makeTemporaryBeside(const fs::path& target, int& fd) {
  const std::string pattern = (folderOf(target) / ("." + target.filename().string() + ".XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  fd = ::mkstemp(name.data());
  if (fd < 0) throw OutputError(systemError("create a file in", folderOf(target), errno));
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  return fs::path(name.data());
}

// Move a finished temporary over `target`, checking once more, just before
// the rename, that the target is still something leggo may replace.
void publishTemporary(const fs::path& temp, const fs::path& target, std::string_view what) {
  requireReplaceableFile(target, what);
  if (::rename(temp.c_str(), target.c_str()) != 0) throw OutputError(systemError("replace", target, errno));
  syncFolder(folderOf(target));
}

}  // namespace

void requireReplaceableFile(const fs::path& path, std::string_view what) {
  if (path.empty()) throw OutputRefused(std::string(what) + ": no file name given");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec && st.type() != fs::file_type::not_found) throw OutputError(systemError("inspect", path, ec.value()));
  if (st.type() == fs::file_type::not_found || st.type() == fs::file_type::regular) return;
  throw OutputRefused(std::string(what) + " " + path.string() + " is " + kindOf(st.type()) +
                    "; leggo only replaces regular files");
}

void writeFileAtomically(const fs::path& path, std::string_view text, std::string_view what) {
  requireReplaceableFile(path, what);
  int fd = -1;
  const fs::path temp = makeTemporaryBeside(path, fd);
  try {
    writeAll(fd, text, path);
    if (::close(fd) != 0) throw OutputError(systemError("close", path, errno));
    fd = -1;
    publishTemporary(temp, path, what);
  } catch (...) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    throw;
  }
}

void writeNewFile(const fs::path& path, std::string_view text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw OutputError(systemError("create", path, errno));
  try {
    writeAll(fd, text, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw OutputError(systemError("close", path, errno));
}

void claimOutputFolder(const fs::path& folder, std::string_view what) {
  constexpr const char* kMarker = ".leggo-folder";
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(folder, ec);
  if (st.type() == fs::file_type::not_found) {
    fs::create_directories(folder, ec);
    if (ec) throw OutputError(std::string(what) + ": cannot create " + folder.string() + ": " + ec.message());
  } else if (st.type() != fs::file_type::directory) {
    throw OutputRefused(std::string(what) + " " + folder.string() + " exists and is " + kindOf(st.type()) +
                        ", not a folder");
  } else if (!fs::exists(folder / kMarker, ec)) {
    if (!fs::is_empty(folder, ec) || ec) {
      throw OutputRefused(std::string(what) + " " + folder.string() +
                          " exists, is not empty and was not written by leggo (no " + kMarker +
                          "); give another folder, or an empty one");
    }
  }
  if (!fs::exists(folder / kMarker, ec)) {
    writeNewFile(folder / kMarker, "written by leggo; leggo replaces its own files here by name\n");
  }
}

void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

AtomicOutputFile::AtomicOutputFile(fs::path target, std::string what)
    : target_(std::move(target)), what_(std::move(what)) {
  requireReplaceableFile(target_, what_);  // refuse before any work is done
  int fd = -1;
  temp_ = makeTemporaryBeside(target_, fd);
  ::close(fd);
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    ::unlink(temp_.c_str());
    throw OutputError("cannot write " + temp_.string());
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) {
    out_.close();
    ::unlink(temp_.c_str());
  }
}

void AtomicOutputFile::commit() {
  errno = 0;
  out_.flush();
  const bool written = out_.good();
  out_.close();
  if (!written || out_.fail()) {
    const int error = errno != 0 ? errno : EIO;  // the failed write's errno, when the stream kept it
    throw OutputError(systemError("write", target_, error) + " (" + what_ + ")");
  }
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || (::fsync(fd) != 0 && errno != EINVAL)) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    throw OutputError(systemError("flush", target_, error));
  }
  ::close(fd);
  publishTemporary(temp_, target_, what_);
  committed_ = true;
}

}  // namespace leggo::io
