#pragma once

#include <stdexcept>
#include <string>

namespace vaup::cli {

// Bad input from the user: reported as one line on stderr with exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitUsage = 2;

// A command that ran but ends with a particular exit code (an interrupted run, a failed check);
// the message, if any, is printed as one line on stderr.
class CommandExit : public std::runtime_error {
 public:
  CommandExit(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

}  // namespace vaup::cli
