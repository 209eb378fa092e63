#include "leggo/io/owner_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <utility>

#include "leggo/io/output_file.hpp"

namespace leggo::io {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxAttempts = 20;       // a lock file removed under us each time is not plausible beyond this
constexpr std::size_t kMaxHolder = 512;  // what is read of a lock file: three short lines

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

// The exclusive lock on the whole file, without waiting. OFD locks belong to
// the open file description (not to the process, as classic POSIX locks do),
// so a child that inherits the descriptor and closes it does not release it;
// flock where the kernel has no OFD locks.
bool tryLock(int fd, int& error) {
  struct flock fl {};
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
  if (::fcntl(fd, F_OFD_SETLK, &fl) == 0) return true;
  error = errno;
  if (error == EINVAL) {
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return true;
    error = errno;
  }
  return false;
}

// Who wrote the lock file, as one printable line: "PID 12 (leggo run, started …)".
std::string holderOf(int fd) {
  char buf[kMaxHolder + 1];
  const ssize_t n = ::pread(fd, buf, kMaxHolder, 0);
  if (n <= 0) return "";
  std::string pid, command, started;
  std::string text(buf, static_cast<std::size_t>(n));
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) continue;
    std::string value;
    for (char c : line.substr(space + 1))
      if (c >= ' ' && c <= '~') value += c;  // a foreign file's bytes stay out of the message
    const std::string key = line.substr(0, space);
    if (key == "pid") pid = value;
    if (key == "command") command = value;
    if (key == "started") started = value;
  }
  if (pid.empty()) return "";
  std::string who = "PID " + pid;
  if (!command.empty() || !started.empty()) {
    who += " (" + command + (command.empty() || started.empty() ? "" : ", ") +
           (started.empty() ? "" : "started " + started) + ")";
  }
  return who;
}

std::string nowUtc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool sameFile(int fd, const fs::path& path) {
  struct stat a {}, b {};
  if (::fstat(fd, &a) != 0 || ::stat(path.c_str(), &b) != 0) return false;
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

OwnerLock::OwnerLock(fs::path path, int fd, std::string previous)
    : path_(std::move(path)), fd_(fd), previous_(std::move(previous)) {}

std::unique_ptr<OwnerLock> OwnerLock::tryTake(const fs::path& path, std::string_view command, std::string& holder) {
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
    if (fd < 0) {
      if (errno == ELOOP || errno == EISDIR || errno == ENXIO) {
        throw OutputRefused(quote(path) + " exists and is not a regular file; leggo keeps a lock there. Move it away");
      }
      throw OutputError("cannot create the lock " + quote(path) + ": " + std::strerror(errno));
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd);
      throw OutputRefused(quote(path) + " exists and is not a regular file; leggo keeps a lock there. Move it away");
    }
    int error = 0;
    if (!tryLock(fd, error)) {
      holder = holderOf(fd);
      if (holder.empty()) holder = "another process";
      ::close(fd);
      if (error == EAGAIN || error == EACCES || error == EWOULDBLOCK) return nullptr;
      throw OutputError("cannot lock " + quote(path) + ": " + std::strerror(error));
    }
    // Locked — but perhaps a file its last holder had already removed: then
    // lock the one that is there now.
    if (!sameFile(fd, path)) {
      ::close(fd);
      continue;
    }
    std::string previous = holderOf(fd);
    const std::string text = "pid " + std::to_string(::getpid()) + "\ncommand " + std::string(command) +
                             "\nstarted " + nowUtc() + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
      const int e = errno;
      ::unlink(path.c_str());
      ::close(fd);
      throw OutputError("cannot write the lock " + quote(path) + ": " + std::strerror(e));
    }
    return std::unique_ptr<OwnerLock>(new OwnerLock(path, fd, std::move(previous)));
  }
  throw OutputError("cannot lock " + quote(path) + ": it was removed and re-created " + std::to_string(kMaxAttempts) +
                    " times while leggo took it");
}

OwnerLock::~OwnerLock() {
  // Removed while still held, so that whoever opens it next either finds it
  // gone or finds it removed (sameFile) and starts again.
  ::unlink(path_.c_str());
  ::close(fd_);
}

fs::path FolderLock::lockPath(const fs::path& folder) {
  fs::path p = folder.lexically_normal();
  if (!p.empty() && !p.has_filename()) p = p.parent_path();
  return p.parent_path() / ("." + p.filename().string() + ".lock");
}

FolderLock::FolderLock(const fs::path& folder, std::string_view command) {
  std::string holder;
  lock_ = OwnerLock::tryTake(lockPath(folder), command, holder);
  if (!lock_) {
    throw OutputRefused(quote(folder) + " is being written by " + holder +
                        "; one run writes a folder at a time. Wait for it to end, or give another --out");
  }
  if (!lock_->previousHolder().empty()) {
    note_ = "took over the lock of " + quote(folder) + " left by " + lock_->previousHolder() +
            ", which is no longer running";
  }
}

}  // namespace leggo::io
