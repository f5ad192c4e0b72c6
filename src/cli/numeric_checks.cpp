#include "cli/numeric_checks.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <system_error>

namespace vaup::cli {

namespace {

// Digits, with a '-' in front when negative: what a user means by an integer here.
bool decimal(const std::string& s) {
  const std::size_t first = !s.empty() && s[0] == '-' ? 1 : 0;
  return s.size() > first && s.find_first_not_of("0123456789", first) == std::string::npos;
}

// Without leading zeros, so that CLI11's base-0 conversion cannot read it as octal.
void canonical(std::string& s) {
  const bool negative = s[0] == '-';
  const std::size_t first = negative ? 1 : 0;
  const std::size_t nonzero = s.find_first_not_of('0', first);
  std::string digits = nonzero == std::string::npos ? "0" : s.substr(nonzero);
  s = (negative && digits != "0" ? "-" : "") + digits;
}

}  // namespace

CLI::Validator unsigned64() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (!decimal(s)) return fmt::format("'{}' is not an integer in 0 ... 2^64 - 1", s);
        if (s[0] == '-') return fmt::format("{} is negative", s);
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec == std::errc::result_out_of_range || end != s.data() + s.size())
          return fmt::format("{} exceeds 2^64 - 1 = 18446744073709551615", s);
        s = std::to_string(v);
        return "";
      },
      "UINT64");
}

CLI::Validator count_in(long long low, long long cap) {
  return CLI::Validator(
      [low, cap](std::string& s) -> std::string {
        if (!decimal(s))
          return fmt::format("'{}' is not an integer (a count from {} to the cap of {})", s, low,
                             cap);
        canonical(s);
        long long v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec == std::errc::result_out_of_range || end != s.data() + s.size())
          return fmt::format("{} exceeds the cap of {}", s, cap);
        if (v < low)
          return low == 0 ? fmt::format("{} is negative", v)
                          : fmt::format("{} must be at least {}", v, low);
        if (v > cap) return fmt::format("{} exceeds the cap of {}", v, cap);
        return "";
      },
      fmt::format("INT in {}..{}", low, cap));
}

CLI::Validator finite() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || end != s.data() + s.size() ||
            (ec != std::errc() && ec != std::errc::result_out_of_range))
          return fmt::format("'{}' is not a number", s);
        if (std::isnan(v)) return fmt::format("{} is not a number", s);
        // Out of range: beyond the largest double ("1e999", not finite) or below the smallest
        // normal one ("1e-999", which strtod rounds to 0 or a denormal: underflow). Neither is
        // taken as the nearest double, which would silently be another setting.
        if (ec == std::errc::result_out_of_range) {
          v = std::strtod(s.c_str(), nullptr);
          if (std::isinf(v)) return fmt::format("{} is not finite", s);
          return fmt::format(
              "{}: number underflow (below the smallest normal double, 2.2e-308; it would read "
              "as {})",
              s, v == 0 ? std::string("0") : fmt::format("{}", v));
        }
        if (std::isinf(v)) return fmt::format("{} is not finite", s);
        // -0 is 0: the same setting, so the same unit identity.
        v += 0.0;
        // The shortest text that reads back as v: CLI11's strtod then gives v exactly.
        s = fmt::format("{}", v);
        return "";
      },
      "FINITE");
}

}  // namespace vaup::cli
