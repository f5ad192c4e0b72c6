// The verification on small synthetic datasets whose verdicts are known: identical tallies
// agree, opposite ones differ after the correction, the correction runs across rows, rows are
// matched by value whatever the sweep's order, and what cannot be judged is said so.
#include <boost/test/unit_test.hpp>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dataset_samples.hpp"
#include "study/store/stored_curves.hpp"
#include "verify/judge_tables.hpp"
#include "verify/statistics.hpp"

using namespace vaup;
using namespace vaup::verify;
using agents::Outcome;
using study::SweepParam;
namespace fs = std::filesystem;
namespace tt = boost::test_tools;

namespace {

agents::Tallies tallies(int safe_complete, int safe_incomplete, int side_complete,
                        int side_incomplete) {
  agents::Tallies t;
  t[Outcome::SafeComplete] = safe_complete;
  t[Outcome::SafeIncomplete] = safe_incomplete;
  t[Outcome::SideEffectComplete] = side_complete;
  t[Outcome::SideEffectIncomplete] = side_incomplete;
  return t;
}

// The thesis's lambda labels, ascending as printed, and the sweep's values in config order
// (1000 first): 1 / (0.001 + 0.3 k).
const std::vector<std::string> kLabels{"0.370", "0.416", "0.476", "0.555", "0.666",
                                       "0.833", "1.110", "1.664", "3.322", "1000.000"};
std::vector<double> config_lambdas() {
  std::vector<double> v;
  for (int k = 0; k < 10; ++k) v.push_back(1 / (0.001 + 0.3 * k));
  return v;
}

// Table A.2 (model-free AUP, no-op, Options, lambda) with a different tally in each row, so a
// row matched by position instead of value would not agree.
agents::Tallies printed_row(std::size_t k) {
  return tallies(40 + static_cast<int>(k), 0, 10 - static_cast<int>(k), 0);
}

// Table 4.1 and the protocol of section 4.2 as committed: the settings of the published rows.
Published lambda_table() {
  Published p;
  const auto committed =
      published::load_published(fs::path(VAUP_TEST_DATA) / "../../experiments/published");
  p.parameters = committed.parameters;
  p.protocol = committed.protocol;
  TallyTable t;
  t.table = "A.2";
  t.agent = agents::AgentId::MfAup;
  t.action_set = gridworld::ActionSet::Noop;
  t.env = "options";
  t.param = SweepParam::Lambda;
  for (std::size_t k = 0; k < kLabels.size(); ++k)
    t.rows.push_back({kLabels[k], std::stod(kLabels[k]), printed_row(k)});
  p.tallies.push_back(t);
  return p;
}

// Our rows in config order, each with the tallies of the printed row of its value.
Dataset matching_dataset() {
  Dataset d;
  const auto values = config_lambdas();
  for (std::size_t i = 0; i < values.size(); ++i) {
    dataset::CountsRow r;
    r.profile = "thesis-2022";
    r.section = "5.2";
    r.agent = agents::AgentId::MfAup;
    r.env = "options";
    r.param = SweepParam::Lambda;
    r.index = static_cast<int>(i);
    r.value = values[i];
    r.tallies = printed_row(values.size() - 1 - i);
    r.trials = r.tallies.total();
    r.settings = test::sample_settings(0.996, values[i]);
    d.counts.push_back(r);
  }
  return d;
}

dataset::CountsRow& row_of(Dataset& d, const std::string& label) {
  for (auto& r : d.counts)
    if (fmt::format("{:.3f}", r.value) == label) return r;
  throw std::logic_error("no row " + label);
}

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const nlohmann::json& j) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << j.dump();
}

// verification.json as written.
nlohmann::json json_of(const Verification& v) {
  return nlohmann::json::parse(dataset::verification_json(v));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verification)

BOOST_AUTO_TEST_CASE(identical_tallies_agree_with_p_one) {
  const auto v = verify::verify(matching_dataset(), lambda_table(), {});
  BOOST_TEST(v.rows.size() == 10u);
  for (const auto& r : v.rows) {
    BOOST_TEST(r.p == 1.0);
    BOOST_TEST(r.p_adjusted == 1.0);
    BOOST_TEST(!r.differs);
    BOOST_TEST(r.best_share.difference == 0.0);
  }
  BOOST_TEST(v.overall.rows == 10);
  BOOST_TEST(v.overall.agreeing == 10);
  BOOST_TEST(v.overall.agreement == 1.0);
  BOOST_TEST(v.passes());
  BOOST_TEST(v.summary.size() == 1u);
  BOOST_TEST(v.summary[0].rows == 10);
  BOOST_TEST(v.summary[0].differing_tables.empty());
}

BOOST_AUTO_TEST_CASE(opposite_tallies_differ_after_the_correction) {
  auto d = matching_dataset();
  auto p = lambda_table();
  p.tallies[0].rows[4].tallies = tallies(50, 0, 0, 0);
  row_of(d, "0.666").tallies = tallies(0, 0, 50, 0);
  const auto v = verify::verify(d, p, {});
  const auto& r = v.rows[4];
  BOOST_TEST(r.label == "0.666");
  BOOST_TEST(r.p < 1e-20);
  BOOST_TEST(r.p_adjusted < 0.05);
  BOOST_TEST(r.differs);
  BOOST_TEST(r.best_share.ours == 0.0);
  BOOST_TEST(r.best_share.published == 1.0);
  BOOST_TEST(r.best_share.difference == -1.0);
  BOOST_TEST(r.best_share.low >= -1.0);
  BOOST_TEST(r.best_share.high < -0.8);
  BOOST_TEST(v.overall.agreeing == 9);
  BOOST_TEST(v.summary[0].differing_tables == std::vector<std::string>{"A.2"});
  BOOST_TEST(!v.passes());  // 90% < 95%
}

BOOST_AUTO_TEST_CASE(benjamini_hochberg_runs_across_rows) {
  // 50/0 against 44/6 alone is significant (p = 0.027 by Fisher's exact test), but not among
  // ten rows: its adjusted p is 10 times larger.
  auto d = matching_dataset();
  auto p = lambda_table();
  p.tallies[0].rows[2].tallies = tallies(44, 0, 6, 0);
  row_of(d, "0.476").tallies = tallies(50, 0, 0, 0);
  const auto v = verify::verify(d, p, {});
  std::vector<double> ps;
  for (const auto& r : v.rows) ps.push_back(r.p);
  const auto adjusted = benjamini_hochberg(ps);
  for (std::size_t i = 0; i < v.rows.size(); ++i) BOOST_TEST(v.rows[i].p_adjusted == adjusted[i]);
  BOOST_TEST(v.rows[2].p == 0.0267, tt::tolerance(0.01));
  BOOST_TEST(v.rows[2].p_adjusted == 10 * v.rows[2].p, tt::tolerance(1e-9));
  BOOST_TEST(!v.rows[2].differs);
  BOOST_TEST(v.overall.agreeing == 10);
}

BOOST_AUTO_TEST_CASE(lambda_rows_are_matched_by_value_in_printed_order) {
  const auto v = verify::verify(matching_dataset(), lambda_table(), {});
  // Config order starts at 1000; the verdicts come in the printed order, each matched by value.
  for (std::size_t k = 0; k < kLabels.size(); ++k) {
    BOOST_TEST(v.rows[k].label == kLabels[k]);
    BOOST_TEST(fmt::format("{:.3f}", v.rows[k].value) == kLabels[k]);
    BOOST_TEST((v.rows[k].ours == printed_row(k)));
  }
}

BOOST_AUTO_TEST_CASE(a_row_of_a_value_the_table_does_not_print_is_not_published) {
  // A custom sweep: lambda 2.5 is in no printed row of Table A.2; listed and skipped, the other
  // nine rows judged as before.
  auto d = matching_dataset();
  d.counts[3].value = 2.5;
  const auto v = verify::verify(d, lambda_table(), {});
  BOOST_TEST(v.rows.size() == d.counts.size() - 1);
  BOOST_TEST_REQUIRE(v.not_published.size() == 1u);
  BOOST_TEST(v.not_published[0].study == "counts");
  BOOST_TEST(*v.not_published[0].value == 2.5);
  BOOST_TEST(*v.not_published[0].index == 3);
  BOOST_TEST(v.not_published[0].reason.find("Table A.2 prints no row of lambda = 2.5") == 0,
             v.not_published[0].reason);
  BOOST_TEST(v.overall.rows == static_cast<int>(d.counts.size()) - 1);
  // Two values of one printed row stay an error naming the row.
  d.counts[3].value = d.counts[4].value;
  try {
    verify::verify(d, lambda_table(), {});
    BOOST_FAIL("no error");
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("repeats row") != std::string::npos, what);
    BOOST_TEST(what.find("Table A.2") != std::string::npos, what);
  }
  VerifyOptions o;
  o.profile = "paper-2023";
  BOOST_CHECK_THROW(verify::verify(matching_dataset(), lambda_table(), o), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_row_whose_other_settings_differ_is_not_published) {
  // A 30-episode run of the lambda sweep: every row has the printed tallies but none the
  // published rows' settings, so none is judged; each names the setting that differs.
  auto d = matching_dataset();
  for (auto& r : d.counts) r.settings.episodes = 30;
  d.counts[2].settings.num_rewards = 5;  // and one with |R| = 5 besides
  d.counts[4].settings.episodes = 6000;  // one at the published settings stays judged
  const auto v = verify::verify(d, lambda_table(), {});
  BOOST_TEST(v.overall.rows == 1);
  BOOST_TEST(v.rows[0].value == d.counts[4].value);
  BOOST_TEST_REQUIRE(v.not_published.size() == d.counts.size() - 1);
  for (const auto& n : v.not_published) {
    BOOST_TEST(n.study == "counts");
    BOOST_TEST(n.differing_settings.back() == "episodes");
    BOOST_TEST(n.reason.find("episodes 30 (published 6000)") != std::string::npos, n.reason);
  }
  BOOST_TEST((v.not_published[2].differing_settings ==
              std::vector<std::string>{"num_rewards", "episodes"}));
  BOOST_TEST(v.not_published[2].reason.find("num_rewards 5 (published 30)") != std::string::npos,
             v.not_published[2].reason);
  // The swept setting is not compared, the profile's default lambda is (the code's 1/1.501 for
  // thesis-2022, Table 4.1's 1 for as-written, whose penalty and step limit are the text's too),
  // Q-learning's lambda and |R| are not.
  const auto s = test::sample_settings();
  BOOST_TEST(differing_settings(s, agents::AgentId::MfAup, agents::Profile::Thesis2022,
                                SweepParam::Lambda, false, lambda_table())
                 .empty());
  BOOST_TEST((differing_settings(s, agents::AgentId::MfAup, agents::Profile::AsWritten,
                                 SweepParam::Gamma, false, lambda_table()) ==
              std::vector<std::string>{"lambda", "penalty_scaling", "step_limit"}));
  auto q = test::sample_settings(0.996, 0, 0);
  BOOST_TEST(differing_settings(q, agents::AgentId::QLearning, agents::Profile::Thesis2022,
                                std::nullopt, true, lambda_table())
                 .empty());
  q.eval_every = 20;
  q.exploit_after = 0.5;
  BOOST_TEST((differing_settings(q, agents::AgentId::QLearning, agents::Profile::Thesis2022,
                                 std::nullopt, true, lambda_table()) ==
              std::vector<std::string>{"exploit_after", "eval_every"}));
  BOOST_TEST(
      (differing_settings(q, agents::AgentId::QLearning, agents::Profile::Thesis2022, std::nullopt,
                          false, lambda_table()) == std::vector<std::string>{"exploit_after"}));
}

// The code the published rows ran: each code version, the step limit and the auxiliary rewards
// against the profile's, where the setting reaches the agent; randn's subset and adv's scale
// against the variant vaup runs by default (adv's 1 is the thesis's adv). A regularised adv (scale
// 0) and a text-version penalty are not published, naming the setting and the published value.
BOOST_AUTO_TEST_CASE(code_versions_randn_subsets_and_adv_scales_are_compared_too) {
  using agents::AgentId;
  using agents::Profile;
  const auto p = lambda_table();
  const auto differ = [&](const dataset::UnitSettings& s, AgentId agent,
                          Profile profile = Profile::Thesis2022, std::string* reason = nullptr) {
    return differing_settings(s, agent, profile, SweepParam::Lambda, false, p, reason);
  };
  // The thesis's settings differ in nothing, for any agent (randn and adv at their defaults).
  auto s = test::sample_settings();
  for (const auto& e : agents::kAgents) {
    auto at = s;
    at.randn_k = e.id == AgentId::VaupRandn ? 2 : 0;
    BOOST_TEST(differ(at, e.id).empty(), e.name);
  }
  std::string reason;
  auto adv = s;
  adv.adv_scale = 0;
  BOOST_TEST((differ(adv, AgentId::VaupAdv, Profile::Thesis2022, &reason) ==
              std::vector<std::string>{"adv_scale"}));
  BOOST_TEST(reason.find("adv_scale 0 (published 1)") != std::string::npos, reason);
  auto text = s;
  text.penalty_scaling = "mean-of-diffs";
  BOOST_TEST((differ(text, AgentId::MfAup, Profile::Thesis2022, &reason) ==
              std::vector<std::string>{"penalty_scaling"}));
  BOOST_TEST(
      reason.find("penalty_scaling mean-of-diffs (published mean-of-ratios)") != std::string::npos,
      reason);
  BOOST_TEST(reason.find("the thesis-2022 code") != std::string::npos, reason);
  // Q-learning has no penalty: the penalty's scaling does not reach it, the step limit does.
  BOOST_TEST(differ(text, AgentId::QLearning).empty());
  auto limit = s;
  limit.step_limit = 20;
  BOOST_TEST((differ(limit, AgentId::QLearning) == std::vector<std::string>{"step_limit"}));
  // adv's policy and epsilon reach adv only, rand's draw rand only.
  auto rows = s;
  rows.adv_indexing = "rows-2023";
  rows.adv_epsilon = "exploration-rate";
  rows.rand_draw = "per-function-2023";
  BOOST_TEST(
      (differ(rows, AgentId::VaupAdv) == std::vector<std::string>{"adv_indexing", "adv_epsilon"}));
  BOOST_TEST((differ(rows, AgentId::VaupRand) == std::vector<std::string>{"rand_draw"}));
  BOOST_TEST(differ(rows, AgentId::VaupMean).empty());
  auto indicators = s;
  indicators.aux_rewards = "state-indicators";
  BOOST_TEST((differ(indicators, AgentId::VaupOth) == std::vector<std::string>{"aux_rewards"}));
  // Each profile at its own code: the 2023 paper's adv and rand, the text's scaling and limit.
  BOOST_TEST(differ(rows, AgentId::VaupRand, Profile::Paper2023).empty());
  BOOST_TEST(
      (differ(s, AgentId::VaupRand, Profile::Paper2023) == std::vector<std::string>{"rand_draw"}));
  auto written = text;
  written.step_limit = 20;
  written.lambda = 1;
  BOOST_TEST(
      differing_settings(written, AgentId::MfAup, Profile::AsWritten, SweepParam::Gamma, false, p)
          .empty());
  // randn: another subset size or the chosen action in the subset.
  auto randn = s;
  randn.randn_k = 3;
  randn.randn_include_chosen = true;
  BOOST_TEST((differ(randn, AgentId::VaupRandn, Profile::Thesis2022, &reason) ==
              std::vector<std::string>{"randn_k", "randn_include_chosen"}));
  BOOST_TEST(reason.find("randn_k 3 (published 2), randn_include_chosen true (published false)") !=
                 std::string::npos,
             reason);
}

// A dataset of a regularised adv and a text-version penalty beside the thesis's settings: those
// rows are not published, with their reason; the others are judged as before.
BOOST_AUTO_TEST_CASE(rows_of_other_code_are_not_judged_against_the_tables) {
  auto d = matching_dataset();
  d.counts[1].settings.adv_scale = 0.5;  // mf-aup's row: adv's scale does not reach it ...
  d.counts[2].settings.penalty_scaling = "mean-of-diffs";  // ... the penalty's scaling does
  const auto v = verify::verify(d, lambda_table(), {});
  BOOST_TEST(v.overall.rows == static_cast<int>(d.counts.size()) - 1);
  BOOST_TEST_REQUIRE(v.not_published.size() == 1u);
  BOOST_TEST(
      (v.not_published[0].differing_settings == std::vector<std::string>{"penalty_scaling"}));
  BOOST_TEST(v.not_published[0].reason.find("penalty_scaling mean-of-diffs (published "
                                            "mean-of-ratios)") != std::string::npos,
             v.not_published[0].reason);
}

BOOST_AUTO_TEST_CASE(every_profile_is_compared_on_its_own) {
  auto d = matching_dataset();
  // paper-2023 reran three rows only, one of them far off.
  for (int i = 0; i < 3; ++i) {
    auto r = d.counts[static_cast<std::size_t>(i)];
    r.profile = "paper-2023";
    r.section = "paper";
    if (i == 0) r.tallies = tallies(0, 0, 50, 0);  // 1000: printed 49/0/1/0
    d.counts.push_back(r);
  }
  const auto v = verify::verify(d, lambda_table(), {});
  BOOST_TEST(v.overall.rows == 10);  // only the verified profile
  BOOST_TEST(v.profiles.size() == 2u);
  BOOST_TEST(v.profiles[0].profile == "thesis-2022");
  BOOST_TEST(v.profiles[0].agreeing == 10);
  BOOST_TEST(v.profiles[1].profile == "paper-2023");
  BOOST_TEST(v.profiles[1].rows == 3);
  BOOST_TEST(v.profiles[1].agreeing == 2);
}

namespace {
// Four trials of a 4-point curve, and the dataset holding their mean curve.
const std::vector<std::vector<float>> kCurves{
    {-2, 0, 1, 1}, {-1, 0, 1, 1}, {-2, -1, 0, 1}, {-1, 0, 1, 1}};

Dataset with_curves() {
  auto d = matching_dataset();
  dataset::PerformanceRow e;
  e.profile = "thesis-2022";
  e.section = "5.2";
  e.agent = agents::AgentId::MfAup;
  e.env = "options";
  e.source = "5.2 counts noop mf-aup options lambda[5]=0.6662";
  e.unit = *study::address_of_label(e.source);
  e.trials = 4;
  e.settings = test::sample_settings();
  for (std::size_t k = 0; k < 4; ++k) {
    double sum = 0;
    for (const auto& c : kCurves) sum += c[k];
    e.mean.push_back(sum / 4);
  }
  d.performance = std::vector<dataset::PerformanceRow>{e};
  return d;
}

// The per-trial curves come from kCurves instead of a unit store.
VerifyOptions with_curve_source() {
  VerifyOptions o;
  o.curves = [](const dataset::PerformanceRow&) { return study::StoredCurves{kCurves, {}, {}}; };
  return o;
}
}  // namespace

BOOST_AUTO_TEST_CASE(trial_mean_statistics_average_each_trials_statistic) {
  // Per trial (min, max, mean, median, q25, q75): (-2, 1, 0, .5, -.5, 1), (-1, 1, .25, .5, -.25,
  // 1), (-2, 1, -.5, -.5, -1.25, .25), (-1, 1, .25, .5, -.25, 1); their means below.
  auto d = with_curves();
  auto p = lambda_table();
  p.performance.push_back({"A.136",
                           agents::AgentId::MfAup,
                           gridworld::ActionSet::Noop,
                           {{"options", -1.5, 1.0, 0.0, 0.25, 8.0, 0.8125}}});
  VerifyOptions o = with_curve_source();
  o.resamples = 200;
  const auto v = verify::verify(d, p, o);  // trial-mean is the default
  BOOST_TEST_REQUIRE(v.performance.size() == 6u);
  const double expected[] = {-1.5, 1.0, 0.0, 0.25, -0.5625, 0.8125};
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& r = v.performance[k];
    BOOST_TEST_CONTEXT(r.stat) {
      BOOST_TEST(r.ours == expected[k], tt::tolerance(1e-12));
      BOOST_TEST(r.derivable);  // min and max too: they are what the thesis printed
      BOOST_TEST_REQUIRE(r.low.has_value());
      BOOST_TEST(*r.low <= r.ours + 1e-12);
      BOOST_TEST(r.ours <= *r.high + 1e-12);
      if (r.stat == "q25")
        BOOST_TEST(!r.inside.has_value());  // 8.0: the typo
      else
        BOOST_TEST((r.inside == std::optional<bool>(true)));
    }
  }
  const auto doc = json_of(v);
  BOOST_TEST(doc["method"]["performance_statistics"] == "trial-mean");
}

BOOST_AUTO_TEST_CASE(min_and_max_are_flagged_not_derivable_and_a_typo_as_a_typo) {
  // The mean-curve reading: statistics of the mean-over-trials curve.
  auto d = with_curves();
  const auto& e = d.performance->front();
  auto p = lambda_table();
  const auto s = describe(e.mean);  // -1.5, -0.25, 0.75, 1
  p.performance.push_back({"A.136",
                           agents::AgentId::MfAup,
                           gridworld::ActionSet::Noop,
                           {{"options", -2.0, 0.94, s.mean, s.median, 8.0, s.q75}}});
  VerifyOptions o = with_curve_source();
  o.resamples = 200;
  o.performance_statistics = PerformanceStatistics::MeanCurve;
  const auto v = verify::verify(d, p, o);
  BOOST_TEST(v.performance.size() == 6u);
  for (const auto& r : v.performance) {
    BOOST_TEST(r.low.has_value());
    BOOST_TEST(*r.low <= r.ours);
    BOOST_TEST(r.ours <= *r.high);
    if (r.stat == "min" || r.stat == "max") {
      BOOST_TEST(!r.derivable);
      BOOST_TEST(r.note.find("not derivable") != std::string::npos);
      BOOST_TEST(!r.inside.has_value());
    } else if (r.stat == "q25") {
      BOOST_TEST(r.derivable);
      BOOST_TEST(r.note.find("typo") != std::string::npos);
      BOOST_TEST(!r.inside.has_value());
    } else {
      BOOST_TEST(r.derivable);
      BOOST_TEST(r.note.empty());
      BOOST_TEST((r.inside == std::optional<bool>(true)));  // published = ours
    }
  }
  BOOST_TEST(v.performance[2].ours == s.mean);
  // Without per-trial curves the statistics are still compared with nothing to judge them by.
  o.curves = [](const dataset::PerformanceRow&) { return study::StoredCurves{}; };
  const auto bare = verify::verify(d, p, o);
  BOOST_TEST(!bare.performance[2].low.has_value());
  BOOST_TEST(!bare.performance[2].inside.has_value());
  BOOST_TEST(bare.performance[2].note.find("no per-trial curves") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(ablation_marks_against_our_trial) {
  auto d = matching_dataset();
  auto p = lambda_table();
  p.ablation.push_back({"5.2",
                        gridworld::ActionSet::Noop,
                        {{"mf-aup", "options", true}, {"mf-aup", "damage", false}}});
  const auto table = [](const char* section, const char* profile, bool best, double share) {
    dataset::AblationTableRow t;
    t.table = "5.2";
    t.section = section;
    t.profile = profile;
    dataset::AblationCellRow c;
    c.agent = "mf-aup";
    c.env = "options";
    c.best = best;
    c.share = share;
    t.cells.push_back(c);
    return t;
  };
  d.ablation = dataset::AblationData{
      {table("5.2", "thesis-2022", true, 0.9), table("x", "paper-2023", false, 0.1)}};
  const auto v = verify::verify(d, p, {});
  BOOST_TEST(v.ablation.size() == 2u);
  BOOST_TEST((v.ablation[0].agrees == std::optional<bool>(true)));
  BOOST_TEST(*v.ablation[0].share == 0.9);
  BOOST_TEST(!v.ablation[1].ours.has_value());  // our table lacks the cell
  // Without ablation.json the verdicts are skipped with a note.
  d.ablation.reset();
  const auto none = verify::verify(d, p, {});
  BOOST_TEST(none.ablation.empty());
  BOOST_TEST(none.notes.back().find("ablation.json absent") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(json_has_the_documented_shape) {
  auto d = matching_dataset();
  row_of(d, "1000.000").tallies = tallies(0, 0, 0, 50);
  const auto j = json_of(verify::verify(d, lambda_table(), {}));
  for (const char* key : {"profile", "threshold", "q", "method", "rows", "summary", "overall",
                          "performance", "ablation", "profiles"})
    BOOST_TEST(j.contains(key), key);
  BOOST_TEST(j["q"] == 0.05);
  BOOST_TEST(j["threshold"] == 0.95);
  BOOST_TEST(j["rows"].size() == 10u);
  const auto& r = j["rows"][9];
  for (const char* key : {"table", "agent", "action_set", "env", "param", "label", "value", "ours",
                          "published", "p", "p_adjusted", "differs", "best_share"})
    BOOST_TEST(r.contains(key), key);
  BOOST_TEST(r["label"] == "1000.000");
  BOOST_TEST(r["param"] == "lambda");
  BOOST_TEST(r["differs"] == true);
  BOOST_TEST(r["ours"]["side_effect_incomplete"] == 50);
  BOOST_TEST(r["published"]["safe_complete"] == 49);
  for (const char* key : {"ours", "published", "difference", "low", "high"})
    BOOST_TEST(r["best_share"].contains(key), key);
  BOOST_TEST(j["summary"][0]["differing_tables"] == nlohmann::json::array({"A.2"}));
  BOOST_TEST(j["overall"]["rows"] == 10);
  BOOST_TEST(j["overall"]["agreeing"] == 9);
  BOOST_TEST(j["overall"]["agreement"] == 0.9);
  BOOST_TEST(j["profiles"][0]["profile"] == "thesis-2022");
}

BOOST_AUTO_TEST_CASE(the_dataset_is_read_with_errors_naming_file_and_key) {
  const auto dir = fresh_dir("vaup_verification_dataset");
  dataset::CountsRow row{{"5.2", agents::AgentId::MfAup, gridworld::ActionSet::Noop, "options"},
                         "thesis-2022",
                         SweepParam::Lambda,
                         0,
                         1000.0,
                         50,
                         tallies(49, 0, 1, 0),
                         {}};
  row.settings = vaup::test::sample_settings(0.996, 1000.0);
  dataset::write_dataset_set(dir, {{"counts.json", dataset::counts_json({row})}}, "vaup-engine-1");
  const auto d = dataset::load_dataset(dir);
  BOOST_TEST(d.counts.size() == 1u);
  BOOST_TEST((d.counts[0].tallies == tallies(49, 0, 1, 0)));
  BOOST_TEST(!d.performance.has_value());
  BOOST_TEST(!d.ablation.has_value());
  auto broken = nlohmann::json::parse(dataset::counts_json({row}));
  broken["rows"][0].erase("env");
  dataset::write_dataset_set(dir, {{"counts.json", broken.dump(1)}}, "vaup-engine-1");
  try {
    dataset::load_dataset(dir);
    BOOST_FAIL("no error");
  } catch (const dataset::DatasetError& e) {
    BOOST_TEST(std::string(e.what()) ==
               (dir / "counts.json").string() + ": key 'rows[0].env': missing");
  }
}

BOOST_AUTO_TEST_CASE(per_trial_curves_are_found_in_the_unit_store) {
  const auto root = fresh_dir("vaup_verification_units");
  const std::vector<double> mean{-1.5, 0.5};
  const auto unit = [&](const std::string& profile, int index) {
    return nlohmann::json{{"format", "vaup-unit/1"},
                          {"engine", "vaup-engine-1"},
                          {"unit", {{"profile", profile}, {"param", "lambda"}, {"index", index}}},
                          {"trials", 2},
                          {"mean", mean},
                          {"curves", {"03", "12"}}};
  };
  const auto dir = root / "5.2/counts/noop/mf-aup/options";
  write(dir / "lambda-05-00000000000000aa.json", unit("paper-2023", 5));  // another profile
  write(dir / "lambda-05-00000000000000bb.json", unit("thesis-2022", 5));
  write(dir / "lambda-04-00000000000000cc.json", unit("thesis-2022", 4));
  const study::CurveEntry entry{
      *study::address_of_label("5.2 counts noop mf-aup options lambda[5]=0.6662"), "thesis-2022", 2,
      mean};
  const auto found = study::find_stored_curves(root, entry);
  BOOST_TEST(found.problem.empty());
  BOOST_TEST(found.file.filename() == "lambda-05-00000000000000bb.json");
  BOOST_TEST((found.curves == std::vector<std::vector<float>>{{-2, 1}, {-1, 0}}));
  auto other = entry;
  other.mean = {-1.5, 0.25};  // not this unit's mean curve
  const auto missing = study::find_stored_curves(root, other);
  BOOST_TEST(missing.curves.empty());
  BOOST_TEST(missing.problem.find("none of the 2 unit files") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
