#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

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

// Runs `work` and returns what it returns, with what it throws of bad input (a missing or
// malformed file, config, dataset or record: std::invalid_argument, or std::runtime_error and
// what derives from it, study::ConfigError, dataset::DatasetError, ...) made a UsageError of the
// same message: one line on stderr, exit 2. What else it throws passes unchanged, and so do a
// UsageError and a CommandExit (a runtime_error too), which keeps its exit code.
template <class Work>
decltype(auto) as_usage_error(Work&& work) {
  try {
    return std::forward<Work>(work)();
  } catch (const UsageError&) {
    throw;
  } catch (const CommandExit&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
}

// Runs `parse`, which reads the value of `option` (e.g. "--env"), and returns what it returns;
// the std::invalid_argument it throws for a value it does not know is a UsageError
// "OPTION: reason".
template <class Parse>
decltype(auto) parse_option(std::string_view option, Parse&& parse) {
  try {
    return std::forward<Parse>(parse)();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(option) + ": " + e.what());
  }
}

}  // namespace vaup::cli
