#pragma once

#include <CLI/CLI.hpp>

namespace vaup::cli {

// Whether the option was given on the command line (a null option never is): what the checks
// that refuse an option where it does not apply ask.
inline bool given(const CLI::Option* option) {
  return option != nullptr && option->count() > 0;
}

}  // namespace vaup::cli
