// Bad input made a usage error (cli/usage_error.hpp): the message kept whole, what is not bad
// input passed on unchanged.
#include "cli/usage_error.hpp"

#include <boost/test/unit_test.hpp>
#include <stdexcept>
#include <string>

#include "study/config/config_error.hpp"

using vaup::cli::as_usage_error;
using vaup::cli::parse_option;
using vaup::cli::UsageError;

namespace {

// What `work` throws: its type's name and message.
template <class Work>
std::string thrown(Work&& work) {
  try {
    work();
  } catch (const UsageError& e) {
    return std::string("usage: ") + e.what();
  } catch (const std::runtime_error& e) {
    return std::string("runtime: ") + e.what();
  } catch (const std::logic_error& e) {
    return std::string("logic: ") + e.what();
  }
  return "nothing";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(usage_errors)

BOOST_AUTO_TEST_CASE(bad_input_becomes_a_usage_error_of_the_same_message) {
  BOOST_TEST(thrown([] { as_usage_error([] { throw std::invalid_argument("a: bad"); }); }) ==
             "usage: a: bad");
  BOOST_TEST(thrown([] {
               as_usage_error([] { throw std::runtime_error("b.json: unreadable"); });
             }) == "usage: b.json: unreadable");
  BOOST_TEST(thrown([] {
               as_usage_error([] { throw vaup::study::ConfigError("c.json", "trials", "not 0"); });
             }) == "usage: c.json: key 'trials': not 0");
  // Not bad input: passed on as it is.
  BOOST_TEST(thrown([] { as_usage_error([] { throw std::out_of_range("d"); }); }) == "logic: d");
}

BOOST_AUTO_TEST_CASE(a_command_s_own_exit_passes_with_its_code) {
  // A CommandExit is a runtime_error too; made a usage error it would exit 2, not 130 or 1.
  try {
    as_usage_error([] { throw vaup::cli::CommandExit(130, "interrupted"); });
    BOOST_FAIL("nothing thrown");
  } catch (const vaup::cli::CommandExit& e) {
    BOOST_TEST(e.code() == 130);
    BOOST_TEST(std::string(e.what()) == "interrupted");
  }
}

BOOST_AUTO_TEST_CASE(the_work_s_value_is_returned) {
  BOOST_TEST(as_usage_error([] { return 41 + 1; }) == 42);
  int ran = 0;
  as_usage_error([&] { ++ran; });
  BOOST_TEST(ran == 1);
}

BOOST_AUTO_TEST_CASE(an_unknown_option_value_is_named_with_its_option) {
  BOOST_TEST(thrown([] {
               parse_option("--env", []() -> int { throw std::invalid_argument("no level 'x'"); });
             }) == "usage: --env: no level 'x'");
  BOOST_TEST(parse_option("--agent", [] { return 7; }) == 7);
  // Only an unknown value is the option's fault; other errors pass unchanged.
  BOOST_TEST(thrown([] {
               parse_option("--env", []() -> int { throw std::runtime_error("disk"); });
             }) == "runtime: disk");
}

BOOST_AUTO_TEST_SUITE_END()
