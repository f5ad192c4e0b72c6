#pragma once

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vaup {

// Text that is not JSON: the message names the file and the byte where reading stopped.
class JsonTextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A number no double holds: beyond the largest (overflow, "1e999") or, where asked, below the
// smallest normal one (underflow, "1e-400", which would read as 0).
class JsonNumberError : public JsonTextError {
 public:
  using JsonTextError::JsonTextError;
};

namespace detail {

// nlohmann's DOM builder, but an error keeps its byte position: json::parse reports a number
// too large for a double ("1e999") as out_of_range.406, which carries none, and not as a
// parse_error, so a caller catching parse_error alone lets it escape.
struct PositionedDomParser : nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
  using nlohmann::detail::json_sax_dom_parser<nlohmann::json>::json_sax_dom_parser;
  std::size_t error_at = 0;
  std::string error;
  bool reject_underflow = false;
  bool number_error = false;
  bool number_float(double value, const std::string& text) {
    // A mantissa with a non-zero digit that reads as 0 or as a denormal lost its value.
    const auto mantissa = text.substr(0, text.find_first_of("eE"));
    const bool nonzero = mantissa.find_first_of("123456789") != std::string::npos;
    if (reject_underflow && nonzero && (value == 0 || std::fpclassify(value) == FP_SUBNORMAL)) {
      number_error = true;
      error = fmt::format(
          "number underflow: {} is below the smallest normal double (2.2e-308) and would read "
          "as {}",
          text, value == 0 ? "0" : fmt::format("{}", value));
      return false;
    }
    return nlohmann::detail::json_sax_dom_parser<nlohmann::json>::number_float(value, text);
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& ex) {
    error_at = position;
    number_error = ex.id == 406;  // "number overflow parsing '1e999'"
    (void)token;
    error = ex.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix: the words are the reason.
    if (const auto close = error.find("] ");
        error.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
      error.erase(0, close + 2);
    return false;
  }
};

}  // namespace detail

// Parses `text` (read from `file`) as one JSON value; throws JsonTextError
// "<file>: not valid JSON at byte N: <reason>" on any error; JsonNumberError (one of them) for a
// number too large for a double ("number overflow parsing '1e999'") and, with
// `reject_underflow` (a config, where a value silently read as 0 changes a study) for one
// too small.
inline nlohmann::json parse_json_text(std::string_view text, const std::string& file,
                                      bool reject_underflow = false) {
  nlohmann::json j;
  detail::PositionedDomParser sax(j, false);
  sax.reject_underflow = reject_underflow;
  if (!nlohmann::json::sax_parse(text, &sax) || sax.error_at != 0 || !sax.error.empty()) {
    if (sax.number_error && sax.error_at == 0)
      throw JsonNumberError(fmt::format("{}: {}", file, sax.error));
    if (sax.number_error)
      throw JsonNumberError(
          fmt::format("{}: not valid JSON at byte {}: {}", file, sax.error_at, sax.error));
    throw JsonTextError(
        fmt::format("{}: not valid JSON at byte {}: {}", file, sax.error_at, sax.error));
  }
  return j;
}

}  // namespace vaup
