#pragma once
// Default file locations: relative to the working directory when it is a
// leggo checkout, else relative to the source tree the binary was built from.

#include <filesystem>
#include <string>
#include <system_error>

namespace leggo::app {

inline std::string defaultConfigPath(const std::string& relative) {
  std::error_code ec;  // a name the OS refuses is not found, never thrown
  if (std::filesystem::exists(relative, ec)) return relative;
  const std::filesystem::path in_source = std::filesystem::path(LEGGO_SOURCE_DIR) / relative;
  if (std::filesystem::exists(in_source, ec)) return in_source.string();
  return relative;  // let the loader report it missing, naming the path
}

}  // namespace leggo::app
