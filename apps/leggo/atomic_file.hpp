#pragma once
// Writing output files so that a failure never leaves half a file over a
// good one: write beside the target, then rename over it.

#include <filesystem>
#include <fstream>
#include <string>

namespace leggo::app {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target)
      : target_(std::move(target)), temp_(target_.string() + ".partial") {
    out_.open(temp_, std::ios::binary | std::ios::trunc);
  }
  ~AtomicFile() {
    if (!committed_) {
      out_.close();
      std::error_code ec;
      std::filesystem::remove(temp_, ec);
    }
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  bool ok() const { return out_.good(); }
  std::ofstream& stream() { return out_; }

  /// Flush, close and move into place; false (and the target untouched) on error.
  bool commit() {
    out_.flush();
    if (!out_.good()) return false;
    out_.close();
    std::error_code ec;
    std::filesystem::rename(temp_, target_, ec);
    committed_ = !ec;
    return committed_;
  }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace leggo::app
