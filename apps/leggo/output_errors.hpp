#pragma once
// One rule for output errors in every subcommand: a path leggo may not
// replace is bad input (exit 2); a write the system refused is exit 1.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string_view>

#include "exit_codes.hpp"
#include "leggo/io/output_file.hpp"

namespace leggo::app {

inline int reportOutputError(std::string_view command, const io::OutputError& e) {
  std::cerr << "leggo " << command << ": " << e.what() << "\n";
  return dynamic_cast<const io::OutputRefused*>(&e) != nullptr ? kExitBadInput : 1;
}

/// After a command: what it printed must have reached standard output
/// (`leggo model > /dev/full` exited 0 with nothing written). A failed write
/// or flush is exit 1 with the reason, unless the command already failed.
inline int checkStandardOutput(std::string_view command, int rc) {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && std::ferror(stdout) == 0 && std::cout.good()) return rc;
  std::cerr << "leggo " << command << ": cannot write standard output"
            << (error != 0 ? std::string(": ") + std::strerror(error) : std::string()) << "\n";
  return rc == kExitOk ? 1 : rc;
}

}  // namespace leggo::app
