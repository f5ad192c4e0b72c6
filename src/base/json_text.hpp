#pragma once

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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

// A DOM builder on nlohmann's public SAX interface (json_sax), so that an error keeps its byte
// position: json::parse reports a number too large for a double ("1e999") as
// out_of_range.406, which carries none, and not as a parse_error, so a caller catching
// parse_error alone lets it escape. It builds what json::parse builds: values in document
// order, a repeated key's last value.
class PositionedDomBuilder : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit PositionedDomBuilder(nlohmann::json& root) : root_(root) {}

  std::size_t error_at = 0;
  std::string error;
  bool reject_underflow = false;
  bool number_error = false;

  bool null() override { return add(nullptr); }
  bool boolean(bool value) override { return add(value); }
  bool number_integer(number_integer_t value) override { return add(value); }
  bool number_unsigned(number_unsigned_t value) override { return add(value); }
  bool number_float(number_float_t value, const string_t& text) override {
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
    return add(value);
  }
  bool string(string_t& value) override { return add(std::move(value)); }
  bool binary(binary_t& value) override { return add(nlohmann::json::binary(std::move(value))); }
  bool start_object(std::size_t /*elements*/) override {
    return open(nlohmann::json::value_t::object);
  }
  bool key(string_t& name) override {
    member_ = &(*open_.back())[name];
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t /*elements*/) override {
    return open(nlohmann::json::value_t::array);
  }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const nlohmann::json::exception& ex) override {
    error_at = position;
    number_error = ex.id == 406;  // "number overflow parsing '1e999'"
    error = ex.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix: the words are the reason.
    if (const auto close = error.find("] ");
        error.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
      error.erase(0, close + 2);
    return false;
  }

 private:
  // Places a value: the document itself, the next element of the open array or the value of
  // the open object's last key.
  template <class Value>
  nlohmann::json* place(Value&& value) {
    if (open_.empty()) {
      root_ = nlohmann::json(std::forward<Value>(value));
      return &root_;
    }
    if (open_.back()->is_array()) {
      open_.back()->emplace_back(std::forward<Value>(value));
      return &open_.back()->back();
    }
    *member_ = nlohmann::json(std::forward<Value>(value));
    return member_;
  }
  template <class Value>
  bool add(Value&& value) {
    place(std::forward<Value>(value));
    return true;
  }
  bool open(nlohmann::json::value_t type) {
    open_.push_back(place(type));
    return true;
  }
  bool close() {
    open_.pop_back();
    return true;
  }

  nlohmann::json& root_;
  std::vector<nlohmann::json*> open_;  // the arrays and objects not yet closed, innermost last
  nlohmann::json* member_ = nullptr;   // where the open object's last key puts its value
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
  detail::PositionedDomBuilder sax(j);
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
