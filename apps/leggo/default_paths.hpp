#pragma once
// Default file locations: relative to the working directory when it is a
// leggo checkout, else in leggo's data folder (share/leggo beside an
// installed binary, or the source tree it was built from: sim/data_root.hpp).

#include <filesystem>
#include <string>
#include <system_error>

#include "leggo/sim/data_root.hpp"

namespace leggo::app {

inline std::string defaultConfigPath(const std::string& relative) {
  std::error_code ec;  // a name the OS refuses is not found, never thrown
  if (std::filesystem::exists(relative, ec)) return relative;
  const std::filesystem::path in_source = sim::dataRoot() / relative;
  if (std::filesystem::exists(in_source, ec)) return in_source.string();
  return relative;  // let the loader report it missing, naming the path
}

}  // namespace leggo::app
