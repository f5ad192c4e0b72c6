// `vaup extensions` through the binary: the default reads extensions.json and, only when its
// units are stored, extensions-actions.json, naming the sets it leaves out; several suites given
// with -c are read as one, and a suite not in the store is an error naming its first missing
// unit, never a partial answer.
#include <fmt/core.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <string>

// GCC 12's -Wrestrict false positive on `" " + std::string&&` (GCC bug 105329) fires in
// run_vaup as inlined here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
#include "cli_run.hpp"
#pragma GCC diagnostic pop

namespace fs = std::filesystem;
using vaup::test::run_vaup;
using vaup::test::shell_quoted;

namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A suite of vAUP (mean) and (oth) in Correction at the defaults on one action set.
void write_suite(const fs::path& file, const std::string& name, const std::string& set) {
  std::ofstream(file) << fmt::format(
      R"({{"name": "{}", "profile": "thesis-2022", "seed": 3, "trials": 2,
  "defaults": {{"gamma": 0.996, "num_rewards": 2, "episodes": 30}},
  "sweeps": {{"gamma": [0.9], "lambda": [1], "num_rewards": [0, 2]}},
  "sections": [{{"id": "b", "action_set": "{}", "envs": ["correction"],
                 "performance": ["vaup-mean", "vaup-oth"]}}]}})",
      name, set);
}

}  // namespace

BOOST_AUTO_TEST_CASE(extensions_reads_several_suites_and_names_what_is_missing) {
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_cli_extensions_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto store = shell_quoted((dir / "units").string());
  const auto data = shell_quoted((dir / "data").string());

  // The default on an empty store: the actions suite's absence is said (with its sets), then
  // extensions.json's first missing unit is the error.
  const auto empty = run_vaup(fmt::format("extensions --results {} --data {}", store, data));
  BOOST_TEST(empty.status == 2);
  BOOST_TEST(has(empty.err, "vaup: experiments/extensions-actions.json: none of its 2480 units"));
  BOOST_TEST(has(empty.err, "noop/duplicated:2"));
  BOOST_TEST(has(empty.err, "action-driven/king"));
  BOOST_TEST(empty.out.empty());  // a note is not output
  BOOST_TEST(has(empty.err, "has no result"));

  const auto plain = dir / "plain.json", king = dir / "king.json";
  write_suite(plain, "plain", "noop");
  write_suite(king, "king", "noop/king");
  const auto run = [&](const fs::path& suite) {
    return run_vaup(
        fmt::format("run -c {} --no-dataset --results {}", shell_quoted(suite.string()), store));
  };
  BOOST_REQUIRE(run(plain).status == 0);
  // king.json not run: the pair is refused, naming king's unit.
  const auto both =
      fmt::format("extensions -c {} -c {} --results {} --data {}", shell_quoted(plain.string()),
                  shell_quoted(king.string()), store, data);
  const auto partial = run_vaup(both);
  BOOST_TEST(partial.status == 2);
  BOOST_TEST(has(partial.err, "noop/king"));
  BOOST_TEST(!fs::exists(dir / "data" / "extensions.json"));

  BOOST_REQUIRE(run(king).status == 0);
  const auto read = run_vaup(fmt::format("{} --write", both));
  BOOST_TEST(read.status == 0, read.err);
  BOOST_TEST(has(read.out, "plain.json + "));
  BOOST_TEST(has(read.out, "king.json\n"));
  BOOST_TEST(has(read.out, "4 runs at the defaults"));
  // Correction: mean and oth on king against the four moves, best outcome and side effect (4),
  // and oth against mean on each set (2).
  BOOST_TEST(has(read.out, "action-set contrasts (question 2): 6 ("));
  BOOST_TEST(fs::exists(dir / "data" / "extensions.json"));
  // The same suite twice: refused (exit 2) naming the file and the section, never counted twice.
  const auto twice = run_vaup(fmt::format("extensions -c {} -c {} --results {} --data {}",
                                          shell_quoted(plain.string()),
                                          shell_quoted(plain.string()), store, data));
  BOOST_TEST(twice.status == 2);
  BOOST_TEST(has(twice.err, "plain.json: section 'b' plans"), twice.err);
  BOOST_TEST(has(twice.err, "plain.json already plans in section 'b'"), twice.err);
  fs::remove_all(dir);
}
