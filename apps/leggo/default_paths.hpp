#pragma once
// Default file locations: relative to the working directory when it is a
// leggo checkout, else in leggo's data folder (share/leggo beside an
// installed binary, or the source tree it was built from: sim/data_root.hpp).

#include <filesystem>
#include <string>
#include <system_error>

#include "leggo/config/config_error.hpp"
#include "leggo/io/data_root.hpp"

namespace leggo::app {

/// A file the user named on the command line: as given (from the working
/// directory), else from leggo's data folder — as a path inside a scenario
/// resolves — so `leggo run scenarios/flat_tripod.yaml` works from any
/// folder. Found nowhere: a ConfigError that says where it looked.
inline std::string inputFile(const std::string& given) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (given.empty() || fs::exists(given, ec)) return given;
  const fs::path p(given);
  if (p.is_absolute()) return given;  // the loader says it does not exist
  const fs::path in_data = io::dataRoot() / p;
  if (fs::exists(in_data, ec)) return in_data.lexically_normal().string();
  throw config::ConfigError(given, 0, "", "no such file: looked in the working directory (" +
                                              fs::absolute(p, ec).lexically_normal().string() +
                                              ") and in leggo's data folder (" + in_data.lexically_normal().string() +
                                              ")");
}

inline std::string defaultConfigPath(const std::string& relative) {
  std::error_code ec;  // a name the OS refuses is not found, never thrown
  if (std::filesystem::exists(relative, ec)) return relative;
  const std::filesystem::path in_source = io::dataRoot() / relative;
  if (std::filesystem::exists(in_source, ec)) return in_source.string();
  return relative;  // let the loader report it missing, naming the path
}

/// An optional file argument: the shipped `fallback` when none was given,
/// else found as inputFile() finds it.
inline std::string fileOrDefault(const std::string& given, const std::string& fallback) {
  return given.empty() ? defaultConfigPath(fallback) : inputFile(given);
}

}  // namespace leggo::app
