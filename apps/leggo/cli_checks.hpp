#pragma once
// Validators for command-line numbers. CLI11's Range lets NaN through (every
// comparison with NaN is false) and an unsigned option wraps "-1" round to
// 2^64 − 1; these check the text itself.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <string>

namespace leggo::app {

/// A finite number in [min, max].
inline CLI::Validator finiteIn(double min, double max) {
  const std::string range = "[" + CLI::detail::to_string(min) + ", " + CLI::detail::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end == nullptr || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (v < min || v > max) return text + " is outside the allowed " + range;
        return "";
      },
      "NUMBER in " + range);
}

/// A whole number in [0, max], written as digits only (no sign, no fraction).
inline CLI::Validator wholeUpTo(unsigned long long max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos) {
          return "'" + text + "' is not a whole number in [0, " + std::to_string(max) + "]";
        }
        if (std::strtoull(text.c_str(), nullptr, 10) > max || text.size() == 20) {
          return text + " is above the largest allowed, " + std::to_string(max);
        }
        return "";
      },
      "INTEGER in [0, " + std::to_string(max) + "]");
}

}  // namespace leggo::app
