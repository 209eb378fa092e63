#include "output_errors.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "exit_codes.hpp"
#include "leggo/config/config_error.hpp"
#include "leggo/hardware/shm_link.hpp"
#include "leggo/io/output_file.hpp"

namespace leggo::app {

int exitFor(std::string_view command, const std::exception& e) {
  std::cerr << "leggo " << command << ": " << e.what() << "\n";
  if (dynamic_cast<const config::ConfigError*>(&e) != nullptr) return kExitBadInput;
  if (dynamic_cast<const io::OutputRefused*>(&e) != nullptr) return kExitBadInput;
  if (dynamic_cast<const hardware::LinkError*>(&e) != nullptr) return kExitNoRobot;
  return 1;
}

int checkStandardOutput(std::string_view command, int rc) {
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
