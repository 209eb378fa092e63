#include "leggo/io/data_root.hpp"

#include <system_error>

namespace leggo::io {
namespace {

std::filesystem::path findDataRoot() {
  std::error_code ec;  // an unreadable /proc or a deleted binary: fall back, never throw
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "leggo";
    if (std::filesystem::is_directory(installed / "config", ec)) return installed;
  }
  return LEGGO_SOURCE_DIR;
}

}  // namespace

const std::filesystem::path& dataRoot() {
  static const std::filesystem::path root = findDataRoot();
  return root;
}

}  // namespace leggo::io
