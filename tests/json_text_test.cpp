// base/json_text.hpp's reader, built on nlohmann's public SAX interface: the value it builds is
// the one json::parse builds, and its errors keep their byte position.
#include <boost/test/unit_test.hpp>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "base/json_text.hpp"

using namespace vaup;

BOOST_AUTO_TEST_SUITE(json_text)

BOOST_AUTO_TEST_CASE(builds_what_json_parse_builds) {
  for (const std::string& text :
       {std::string(R"({"a": [1, -2, 3.5, 18446744073709551615, true, false, null, "x"],)"
                    R"( "b": {"c": {"d": [[], {}, [[1]], {"e": []}]}, "f": "\u00e9\n"},)"
                    R"( "a2": 1e-5, "z": {"k": 1, "k": 2}})"),
        std::string("[]"), std::string("{}"), std::string("7"), std::string("\"s\""),
        std::string("[{\"x\": [1, {\"y\": [2, [3]]}]}, 4]"), std::string("null")}) {
    const auto ours = parse_json_text(text, "t.json");
    const auto theirs = nlohmann::json::parse(text);
    BOOST_TEST(ours == theirs, text);
    // Same types too (1 stays an integer, 18446744073709551615 unsigned, a repeated key's last
    // value kept): the dumps agree byte for byte.
    BOOST_TEST(ours.dump() == theirs.dump(), text);
  }
}

BOOST_AUTO_TEST_CASE(errors_name_the_file_and_the_byte) {
  const auto message = [](const std::string& text, bool reject_underflow) {
    try {
      parse_json_text(text, "t.json", reject_underflow);
    } catch (const JsonTextError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // "[1, ]": the reader stops at the fifth byte, the "]" where a value was due.
  BOOST_TEST(message("[1, ]", false).rfind("t.json: not valid JSON at byte 5: ", 0) == 0u);
  BOOST_TEST(message("[1e999]", false) ==
             "t.json: not valid JSON at byte 6: number overflow parsing '1e999'");
  BOOST_CHECK_THROW(parse_json_text("[1e999]", "t.json"), JsonNumberError);
  BOOST_TEST(message("[1e-400]", false) == "no error");
  BOOST_TEST(message("[1e-400]", true) ==
             "t.json: number underflow: 1e-400 is below the smallest normal double (2.2e-308) "
             "and would read as 0");
  BOOST_TEST(message("[0e-400]", true) == "no error");  // a zero mantissa is a true 0
}

BOOST_AUTO_TEST_SUITE_END()
