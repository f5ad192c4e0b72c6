#pragma once

#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace vaup::study {

// A config that cannot run: the message names the file and the key, in one line.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& what)
      : std::runtime_error(
            one_line(file + ": " + (key.empty() ? "" : "key '" + key + "': ") + what)) {}
  // A message that already names the file (a JsonTextError's).
  explicit ConfigError(const std::string& message) : std::runtime_error(one_line(message)) {}

  // Control characters of the config's own text (a key or an id with a newline or a NUL, which
  // would end what() early) written as \xNN, so the message stays one whole line.
  static std::string one_line(const std::string& s) {
    std::string out;
    for (const char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7f)
        out += fmt::format("\\x{:02x}", u);
      else
        out += c;
    }
    return out;
  }
};

}  // namespace vaup::study
