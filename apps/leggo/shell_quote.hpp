#pragma once
// Quoting for the few commands leggo hands to /bin/sh (the Python tools).

#include <string>

namespace leggo::app {

/// `s` as one single-quoted shell word, whatever characters it holds.
inline std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace leggo::app
