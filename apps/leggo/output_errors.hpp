#pragma once
// One rule for output errors in every subcommand: a path leggo may not
// replace is bad input (exit 2); a write the system refused is exit 1.

#include <iostream>
#include <string_view>

#include "exit_codes.hpp"
#include "leggo/io/output_file.hpp"

namespace leggo::app {

inline int reportOutputError(std::string_view command, const io::OutputError& e) {
  std::cerr << "leggo " << command << ": " << e.what() << "\n";
  return dynamic_cast<const io::OutputRefused*>(&e) != nullptr ? kExitBadInput : 1;
}

}  // namespace leggo::app
