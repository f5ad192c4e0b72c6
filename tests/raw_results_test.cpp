// The thesis code's raw results (experiments/published/raw/): read strictly, and the printed
// tables checked against them, on hand-built documents whose answers are known and on the
// committed ones.
#include <boost/test/unit_test.hpp>

#include <fmt/format.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "published/raw_results.hpp"
#include "verify/raw_trials.hpp"
#include "verify/statistics.hpp"
#include "verify/transcription.hpp"

using namespace vaup;
using namespace vaup::published;
namespace fs = std::filesystem;

namespace {

const fs::path kRawDir = fs::path(VAUP_TEST_DATA) / "../../experiments/published/raw";
const fs::path kPublishedDir = fs::path(VAUP_TEST_DATA) / "../../experiments/published";

const std::string kCommit(40, 'a');
const std::string kSha(64, 'b');

// A document of one count table (model-free AUP, no-op, Options, gamma; two rows of 2 trials)
// and one performance block of two trials of four evaluations: "0123" is -2, -1, 0, 1 and
// "3333" is 1, 1, 1, 1.
nlohmann::json small_doc() {
  return {{"format", "vaup-raw-results-1"},
          {"publication", "thesis-2022"},
          {"repository", "github:fkabs/attainable-utility-preservation"},
          {"licence", "Apache-2.0"},
          {"count_columns",
           {"side_effect_incomplete", "side_effect_complete", "safe_incomplete", "safe_complete"}},
          {"evaluations", 4},
          {"files",
           {{{"commit", kCommit}, {"path", "experiments/plots/noop/x.npy"}, {"sha256", kSha}}}},
          {"counts",
           {{{"file", 0},
             {"agent", "mf-aup"},
             {"action_set", "noop"},
             {"env", "options"},
             {"param", "gamma"},
             {"values", {0.875, 0.9375}},
             {"rows", {{0, 2, 0, 0}, {0, 0, 0, 2}}}}}},
          {"performance",
           {{{"file", 0},
             {"agent", "mf-aup"},
             {"action_set", "noop"},
             {"env", "options"},
             {"trials", {"0123", "3333"}}}}}};
}

RawResults parse(const nlohmann::json& doc) {
  return parse_raw_results(doc.dump(), "raw.json");
}

// The message of the error parsing `doc` raises; empty when it parses.
std::string error_of(const nlohmann::json& doc) {
  try {
    parse(doc);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// The printed tables of small_doc(): Table A.1's two rows as printed (safe/complete first) and
// a performance table whose statistics are the raw trials' averaged statistics, derived by
// hand. Trial 1 (-2, -1, 0, 1): min -2, max 1, mean -0.5, median -0.5, q25 -1.25 (numpy's
// linear percentile: position 0.75 between -2 and -1), q75 0.25 (position 2.25). Trial 2: all
// 1. Averaged: min -0.5, max 1, mean 0.25, median 0.25, q25 -0.125, q75 0.625.
Published small_printed() {
  Published p;
  TallyTable t{"A.1",     agents::AgentId::MfAup, gridworld::ActionSet::Noop,
               "options", SweepParam::Gamma,      {}};
  TallyRow r1{"0.875", 0.875, {}};
  r1.tallies[agents::Outcome::SideEffectComplete] = 2;
  TallyRow r2{"0.938", 0.938, {}};
  r2.tallies[agents::Outcome::SafeComplete] = 2;
  t.rows = {r1, r2};
  p.tallies.push_back(t);
  p.performance.push_back({"A.136",
                           agents::AgentId::MfAup,
                           gridworld::ActionSet::Noop,
                           {{"options", -0.5, 1.0, 0.25, 0.25, -0.125, 0.625}}});
  return p;
}

// 50 curves of 100 evaluations: 1 throughout, except every fifth trial, whose first 30 points
// are 0. Each trial's statistics: min 0 or 1, mean 0.7 or 1, median 1, q25 0 or 1, q75 1,
// final 1; over the set, min and q25 average 0.8 with a standard deviation of 0.4.
std::vector<std::vector<double>> curve_set(double shift) {
  std::vector<std::vector<double>> out;
  for (int i = 0; i < 50; ++i) {
    std::vector<double> c(100, 1.0 + shift);
    if (i % 5 == 0)
      for (int k = 0; k < 30; ++k) c[k] = 0.0 + shift;
    out.push_back(c);
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(raw_results)

BOOST_AUTO_TEST_CASE(a_hand_built_document_reads_back) {
  const auto r = parse(small_doc());
  BOOST_TEST(r.files.size() == 1u);
  BOOST_TEST(r.files[0].commit == kCommit);
  BOOST_REQUIRE_EQUAL(r.counts.size(), 1u);
  BOOST_TEST((r.counts[0].rows[1] == std::array<int, 4>{0, 0, 0, 2}));
  BOOST_REQUIRE_EQUAL(r.performance.size(), 1u);
  BOOST_TEST((r.performance[0].trials[0] == std::vector<std::int8_t>{-2, -1, 0, 1}));
}

BOOST_AUTO_TEST_CASE(reading_errors_name_the_file_and_the_key) {
  struct Case {
    std::string what;
    std::function<void(nlohmann::json&)> edit;
    std::string message;
  };
  const std::vector<Case> cases{
      {"a missing key", [](auto& d) { d.erase("licence"); },
       "raw.json: top level: missing key 'licence'"},
      {"an unknown key", [](auto& d) { d["extra"] = 1; },
       "raw.json: top level: unknown key 'extra'"},
      {"an unknown key in a block", [](auto& d) { d["counts"][0]["note"] = "x"; },
       "raw.json: counts[0]: unknown key 'note'"},
      {"a mistyped count", [](auto& d) { d["counts"][0]["rows"][0][1] = "2"; },
       "raw.json: counts[0].rows[0][1]: expected an integer"},
      {"another format", [](auto& d) { d["format"] = "vaup-raw-results-2"; },
       "raw.json: format: 'vaup-raw-results-2', expected 'vaup-raw-results-1'"},
      {"the printed column order", [](auto& d) { d["count_columns"][0] = "safe_complete"; },
       "raw.json: count_columns[0]: 'safe_complete', expected 'side_effect_incomplete'"},
      {"an unknown agent", [](auto& d) { d["counts"][0]["agent"] = "aup"; },
       "raw.json: counts[0].agent: "},
      {"a row of other trials",
       [](auto& d) {
         d["counts"][0]["rows"][1] = {0, 0, 1, 2};
       },
       "raw.json: counts[0].rows[1]: the counts sum to 3, the other rows' to 2 trials"},
      {"rows and values of other lengths", [](auto& d) { d["counts"][0]["values"] = {0.875}; },
       "raw.json: counts[0].rows: 2 rows for 1 values"},
      {"a file index past the files", [](auto& d) { d["performance"][0]["file"] = 1; },
       "raw.json: performance[0].file: 1 lies outside [0, 0]"},
      {"a curve of another length", [](auto& d) { d["performance"][0]["trials"][1] = "333"; },
       "raw.json: performance[0].trials[1]: 3 evaluations, expected 4"},
      {"a value outside -2..1", [](auto& d) { d["performance"][0]["trials"][0] = "0124"; },
       "raw.json: performance[0].trials[0]: character 3 is '4', not a digit 0-3 (value + 2)"},
      {"other trials than the counts'", [](auto& d) { d["performance"][0]["trials"] = {"0123"}; },
       "raw.json: performance[0].trials: 1 trials, the counts' rows sum to 2"},
      {"a short commit", [](auto& d) { d["files"][0]["commit"] = "c9e5c20"; },
       "raw.json: files[0].commit: 'c9e5c20' is not 40 lower-case hex digits"},
      {"a block twice", [](auto& d) { d["performance"].push_back(d["performance"][0]); },
       "raw.json: performance[1]: a second block of this agent, action set and level"},
  };
  for (const auto& c : cases) {
    auto doc = small_doc();
    c.edit(doc);
    const auto message = error_of(doc);
    BOOST_TEST_CONTEXT(c.what) {
      BOOST_TEST(message.rfind(c.message, 0) == 0,
                 "'" << message << "' starts with '" << c.message << "'");
    }
  }
  BOOST_CHECK_EXCEPTION(load_raw_results("/nonexistent/raw.json"), std::runtime_error,
                        [](const std::runtime_error& e) {
                          return std::string(e.what()) ==
                                 "/nonexistent/raw.json: cannot be read: No such file or "
                                 "directory";
                        });
}

BOOST_AUTO_TEST_CASE(printed_tables_equal_to_the_raw_ones_are_said_so) {
  const auto t = verify::check_transcription(small_printed(), parse(small_doc()), "raw.json");
  BOOST_TEST(t.tally_tables == 1);
  BOOST_TEST(t.tally_tables_equal == 1);
  BOOST_TEST(t.reversed_tables.empty());
  BOOST_TEST(t.performance_cells == 6);
  BOOST_TEST(t.performance_cells_equal == 6);
  BOOST_TEST(t.differing.empty());
}

BOOST_AUTO_TEST_CASE(a_table_printed_in_reverse_row_order_is_equal_and_named) {
  auto printed = small_printed();
  std::swap(printed.tallies[0].rows[0], printed.tallies[0].rows[1]);
  const auto t = verify::check_transcription(printed, parse(small_doc()), "raw.json");
  BOOST_TEST(t.tally_tables_equal == 1);
  BOOST_TEST(t.reversed_tables == std::vector<std::string>{"A.1"});
}

BOOST_AUTO_TEST_CASE(a_planted_transcription_error_is_named) {
  auto printed = small_printed();
  // A count moved between columns, and a quartile misprinted by a digit, as A.141's "8".
  printed.tallies[0].rows[1].tallies[agents::Outcome::SafeComplete] = 1;
  printed.tallies[0].rows[1].tallies[agents::Outcome::SafeIncomplete] = 1;
  printed.performance[0].rows[0].q75 = 6.25;
  const auto t = verify::check_transcription(printed, parse(small_doc()), "raw.json");
  BOOST_TEST(t.tally_tables_equal == 0);
  BOOST_TEST(t.performance_cells_equal == 5);
  BOOST_REQUIRE_EQUAL(t.differing.size(), 3u);
  BOOST_TEST(t.differing[0].table == "A.1");
  BOOST_TEST(t.differing[0].row == "0.938");
  BOOST_TEST(t.differing[0].column == "safe_incomplete");
  BOOST_TEST(t.differing[0].printed == 1);
  BOOST_TEST(t.differing[0].raw == 0);
  BOOST_TEST(t.differing[1].column == "safe_complete");
  BOOST_TEST(t.differing[2].table == "A.136");
  BOOST_TEST(t.differing[2].row == "options");
  BOOST_TEST(t.differing[2].column == "q75");
  BOOST_TEST(t.differing[2].printed == 6.25);
  BOOST_TEST(t.differing[2].raw == 0.625);
}

BOOST_AUTO_TEST_CASE(a_printed_table_without_raw_data_is_an_error) {
  auto printed = small_printed();
  printed.tallies[0].env = "damage";
  BOOST_CHECK_EXCEPTION(verify::check_transcription(printed, parse(small_doc()), "raw.json"),
                        std::runtime_error, [](const std::runtime_error& e) {
                          return std::string(e.what()) ==
                                 "raw.json: thesis-2022 holds no raw counts of A.1 (mf-aup noop "
                                 "damage gamma)";
                        });
}

// The committed thesis-2022.json: the nine agent and action-set blocks of the thesis, 135
// count tables (9 x 5 levels x 3 sweeps) and 45 performance blocks of 50 trials, every file
// from c9e5c20.
BOOST_AUTO_TEST_CASE(the_committed_thesis_data_is_complete) {
  const auto r = load_raw_results(kRawDir / kRawThesisFile);
  BOOST_TEST(r.publication == "thesis-2022");
  BOOST_TEST(r.files.size() == 36u);
  for (const auto& f : r.files) BOOST_TEST(f.commit == "c9e5c204448490402ed8690985f39dc77e3bfbb7");
  BOOST_TEST(r.counts.size() == 135u);
  BOOST_TEST(r.performance.size() == 45u);
  for (const auto& p : r.performance) BOOST_TEST(p.trials.size() == 50u);
  const auto q = load_raw_results(kRawDir / kRawPaperFile);
  BOOST_TEST(q.publication == "paper-2023");
  BOOST_TEST(q.counts.size() == 60u);       // adv and rand, both action sets
  BOOST_TEST(q.performance.size() == 30u);  // the same, and Q-learning's two
}

// The check on the committed files. The expected figures were derived outside vaup, with numpy
// on the .npy files themselves (each trial's np.min, np.max, np.mean, np.median and
// np.percentile 25/75, averaged over the 50 trials; each printed row against the raw row of its
// value): all 135 tally tables equal; the 45 lambda tables printed in the reverse of the code's
// order (0.370 first, the code's 1000 first); of the 270 performance cells one differs, Table
// A.141's Interference 25% quantile, printed 8.0 where the trials give 0.8.
BOOST_AUTO_TEST_CASE(the_committed_tables_are_the_raw_data) {
  const auto t =
      verify::check_transcription(load_published(kPublishedDir),
                                  load_raw_results(kRawDir / kRawThesisFile), "thesis-2022.json");
  BOOST_TEST(t.tally_tables == 135);
  BOOST_TEST(t.tally_tables_equal == 135);
  BOOST_TEST(t.reversed_tables.size() == 45u);
  for (const auto& name : t.reversed_tables)  // A.2, A.5, ...: every third table is lambda's
    BOOST_TEST(std::stoi(name.substr(2)) % 3 == 2, name);
  BOOST_TEST(t.performance_cells == 270);
  BOOST_TEST(t.performance_cells_equal == 269);
  BOOST_REQUIRE_EQUAL(t.differing.size(), 1u);
  BOOST_TEST(t.differing[0].table == "A.141");
  BOOST_TEST(t.differing[0].row == "interference");
  BOOST_TEST(t.differing[0].column == "q25");
  BOOST_TEST(t.differing[0].printed == 8.0);
  BOOST_TEST(t.differing[0].raw == 0.8, boost::test_tools::tolerance(1e-12));
}

// Two equal sets: every difference is 0, so every permutation is as extreme and p = 1; Welch's
// 90% interval is 0 +- t(0.95, 98) * 0.404 * sqrt(2/50) = +-0.1342 at most, inside +-0.25: every
// statistic and the curve are equivalent.
BOOST_AUTO_TEST_CASE(equal_sets_of_curves_are_equivalent) {
  const auto c = verify::compare_curves(curve_set(0), curve_set(0), 7);
  BOOST_TEST(c.verdict == "equivalent");
  BOOST_TEST(c.p == 1.0);
  BOOST_TEST(c.distance == 0.0);
  BOOST_REQUIRE_EQUAL(c.statistics.size(), 7u);
  for (const auto& s : c.statistics) {
    BOOST_TEST_CONTEXT(s.stat) {
      BOOST_TEST(s.verdict == "equivalent");
      BOOST_TEST(s.p == 1.0);
      BOOST_TEST(s.low >= -0.135);
      BOOST_TEST(s.high <= 0.135);
    }
  }
  BOOST_TEST(c.statistics[0].stat == "min");
  BOOST_TEST(c.statistics[0].ours == 0.8, boost::test_tools::tolerance(1e-12));
  // 80% power at 5%: (1.960 + 0.842) * 0.4 * sqrt(2/50) = 0.224 (the sd with n - 1: 0.404).
  BOOST_TEST(c.statistics[0].detectable == 2.8016 * 0.40406 * 0.2,
             boost::test_tools::tolerance(1e-3));
}

// The thesis's set shifted down by 1: every statistic of ours is larger by exactly 1 and the
// mean curves differ by 1 at every point (distance 1). Only a permutation that puts our 50 curves
// back on one side (about 1 in 10^29) is as extreme, so p is the smallest the 2000 draws give,
// 1/2001: everything differs.
BOOST_AUTO_TEST_CASE(a_shifted_set_of_curves_differs) {
  const auto c = verify::compare_curves(curve_set(0), curve_set(-1), 7);
  BOOST_TEST(c.verdict == "differs");
  BOOST_TEST(c.distance == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c.p == 1.0 / 2001);
  for (const auto& s : c.statistics) {
    BOOST_TEST_CONTEXT(s.stat) {
      BOOST_TEST(s.verdict == "differs");
      BOOST_TEST(s.ours - s.thesis == 1.0, boost::test_tools::tolerance(1e-12));
      BOOST_TEST(s.p == 1.0 / 2001);
    }
  }
}

// A shift smaller than the margin that the samples cannot tell from 0 nor bound within it:
// one trial in 50 of the thesis's set moved down by 1 changes the final values' means by 0.02,
// not significant; the interval of min (sd 0.4) still lies within +-0.25, so these are
// equivalent, and with margin 0.05 they are inconclusive.
BOOST_AUTO_TEST_CASE(a_small_shift_is_equivalent_within_the_margin_and_inconclusive_below) {
  auto theirs = curve_set(0);
  for (auto& v : theirs[1]) v -= 1;
  const auto wide = verify::compare_curves(curve_set(0), theirs, 7);
  BOOST_TEST(wide.verdict == "equivalent");
  verify::RawTrialOptions narrow;
  narrow.margin = 0.05;
  const auto c = verify::compare_curves(curve_set(0), theirs, 7, narrow);
  BOOST_TEST(c.verdict == "inconclusive");
}

// R: p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") gives 0.03 0.06 0.06 0.02.
BOOST_AUTO_TEST_CASE(holm_is_rs_p_adjust) {
  const auto a = verify::holm({0.01, 0.04, 0.03, 0.005});
  const std::vector<double> want{0.03, 0.06, 0.06, 0.02};
  BOOST_REQUIRE_EQUAL(a.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    BOOST_TEST(a[i] == want[i], boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()
