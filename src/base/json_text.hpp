#pragma once

#include <fmt/format.h>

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

namespace detail {

// nlohmann's DOM builder, but an error keeps its byte position: json::parse reports a number
// too large for a double ("1e999") as out_of_range.406, which carries none, and not as a
// parse_error, so a caller catching parse_error alone lets it escape.
struct PositionedDomParser : nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
  using nlohmann::detail::json_sax_dom_parser<nlohmann::json>::json_sax_dom_parser;
  std::size_t error_at = 0;
  std::string error;
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& /*token*/, const Exception& ex) {
    error_at = position;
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
// "<file>: not valid JSON at byte N: <reason>" on any error, a number overflow included.
inline nlohmann::json parse_json_text(std::string_view text, const std::string& file) {
  nlohmann::json j;
  detail::PositionedDomParser sax(j, false);
  if (!nlohmann::json::sax_parse(text, &sax) || sax.error_at != 0 || !sax.error.empty())
    throw JsonTextError(
        fmt::format("{}: not valid JSON at byte {}: {}", file, sax.error_at, sax.error));
  return j;
}

}  // namespace vaup
