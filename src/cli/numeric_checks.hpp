#pragma once

#include <CLI/CLI.hpp>

namespace vaup::cli {

// Checks of numeric options, given to Option::transform: they run on the text before CLI11
// converts it, and leave it in a form the conversion reads exactly. CLI11 2.1 converts with
// strtoull/strtoll in base 0: "010" is 8, "-1" wraps to 2^64 - 1, a value beyond 2^64 - 1 clamps to
// it, and strtod takes "nan", "inf" and "1e999" (inf). A failed check is a CLI::ValidationError:
// "--seed: -1 is negative", one line, exit 2.

// A decimal integer in 0 ... 2^64 - 1, exactly (seeds).
CLI::Validator unsigned64();
// A decimal integer of at least `low` and at most `cap` ("... exceeds the cap of N").
CLI::Validator count_in(long long low, long long cap);
// A finite real number: "nan is not a number", "inf is not finite".
CLI::Validator finite();

}  // namespace vaup::cli
