#pragma once

#include <stdexcept>

namespace vaup::cli {

// Bad input from the user: reported as one line on stderr with exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitUsage = 2;

}  // namespace vaup::cli
