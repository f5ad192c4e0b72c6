#pragma once

#include <stdexcept>
#include <string>

namespace vaup::study {

// A config that cannot run: the message names the file and the key, in one line.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& what)
      : std::runtime_error(file + ": " + (key.empty() ? "" : "key '" + key + "': ") + what) {}
  // A message that already names the file (a JsonTextError's).
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace vaup::study
