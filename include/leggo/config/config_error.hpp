#pragma once
// The one error type of configuration loading. Its message always names the
// file, the line and the dotted key, so a user can go straight to the fault.

#include <stdexcept>
#include <string>

namespace leggo::config {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 when the fault has no line (missing file)
  const std::string& key() const { return key_; }
  /// What is wrong, without the file, line and key.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

}  // namespace leggo::config
