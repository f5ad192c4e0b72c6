// The claims' tests as the data decides them, on hand-built inputs with known answers: a claim
// of several tests (both must hold), the part of a shared quote, a sensitivity test beside the
// verdict; the shipped claims.json's C7/C8/C13/C17/C24; the reseeded ablation claims judged per
// reseed (never clear of the Wilson rule at one episode) and on the reseeds pooled; and the
// settings shown by several tables paired and tested.
#include <boost/test/unit_test.hpp>

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "dataset_samples.hpp"
#include "report/report_dataset.hpp"
#include "report/report_model.hpp"
#include "report/template_renderer.hpp"
#include "study/config/suite_config.hpp"
#include "verify/claims.hpp"
#include "verify/extensions.hpp"
#include "verify/replicates.hpp"
#include "verify/statistics.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

const fs::path kDataRoot = fs::path(VAUP_TEST_DATA) / "../..";

const published::Published& shipped_published() {
  static const auto p = published::load_published(kDataRoot / "experiments/published");
  return p;
}

std::string claims_text(const std::string& claims) {
  return R"({"profile": "thesis-2022", "alpha": 0.05, "margin": 0.2, "threshold": 0.5,
             "permutations": 199, "seed": 5, "claims": [)" +
         claims + "]}";
}

std::string parse_error(const std::string& claims) {
  try {
    verify::parse_claims(claims_text(claims), "claims.json");
  } catch (const dataset::DatasetError& e) {
    return e.what();
  }
  return "no error";
}

// Two-sided Fisher exact test of a 2 x 2 table, summed here from the hypergeometric
// probabilities (the tables no more probable than the observed one), independent of
// verify::fisher_freeman_halton.
double fisher_2x2(int a, int n1, int c, int n2) {
  const int m = a + c, n = n1 + n2;
  const auto logc = [](int N, int k) {
    return std::lgamma(N + 1.0) - std::lgamma(k + 1.0) - std::lgamma(N - k + 1.0);
  };
  const auto prob = [&](int x) { return std::exp(logc(n1, x) + logc(n2, m - x) - logc(n, m)); };
  const double observed = prob(a);
  double p = 0;
  for (int x = std::max(0, m - n2); x <= std::min(m, n1); ++x)
    if (prob(x) <= observed * (1 + 1e-7)) p += prob(x);
  return std::min(1.0, p);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(claim_tests_from_data)

BOOST_AUTO_TEST_CASE(a_claim_of_two_tests_needs_both) {
  // The sample: model-free AUP solves Options at the defaults (44 of 50, Wilson 76%-94%) and its
  // |R| rows are identical (45/0/5/0): both tests hold, so the claim is supported, with each
  // check named by its test. With "does not solve Options" as the second test one check holds
  // and one fails: mixed (half fail, not more).
  const auto data = test::sample_dataset();
  const auto both = verify::parse_claims(claims_text(R"(
    {"id": "T", "section": "6", "quote": "q", "shows": "s", "test": [
      {"kind": "solves", "agent": "mf-aup", "action_set": "noop", "solved": ["options"]},
      {"kind": "insensitive", "agent": "mf-aup", "action_set": "noop",
       "param": "num_rewards", "envs": ["options"]}]},
    {"id": "U", "section": "6", "quote": "q", "shows": "s", "test": [
      {"kind": "solves", "agent": "mf-aup", "action_set": "noop", "solved": ["options"]},
      {"kind": "solves", "agent": "mf-aup", "action_set": "noop", "unsolved": ["options"]}]})"),
                                         "claims.json");
  const auto r = verify::evaluate_claims(both, data, shipped_published());
  BOOST_REQUIRE_EQUAL(r.claims.size(), 2u);
  BOOST_TEST((r.claims[0].ours.verdict == dataset::ClaimVerdict::Supported));
  BOOST_REQUIRE_EQUAL(r.claims[0].ours.checks.size(), 2u);
  BOOST_TEST(r.claims[0].ours.checks[0].subject == "solves: Options");
  BOOST_TEST(r.claims[0].ours.checks[1].subject == "num_rewards: Options");
  BOOST_TEST(r.claims[0].kind == "solves + insensitive");
  BOOST_TEST(r.claims[0].test.find("(2) num_rewards: ") != std::string::npos);
  BOOST_TEST((r.claims[1].ours.verdict == dataset::ClaimVerdict::Mixed));
  BOOST_TEST((r.claims[1].ours.checks[1].result == dataset::CheckResult::Fails));
}

BOOST_AUTO_TEST_CASE(a_sensitivity_test_is_shown_and_not_counted) {
  // The sample's lambda rows are all 30/20/0/0; the first (lambda = 1000) made 0/50/0/0 the
  // full sweep is far from homogeneous (one row of 10 unlike the rest: the permutation p is
  // the smallest possible, 1/200), so "insensitive" fails; over lambda <= 1 (rows 4-9, all
  // alike) it holds with p = 1 and a range of 0. The verdict is the full sweep's.
  auto data = test::sample_dataset();
  for (auto& row : data.counts)
    if (row.param == study::SweepParam::Lambda && row.index == 0)
      row.tallies = test::tallies(0, 50, 0, 0);
  const auto c = verify::parse_claims(claims_text(R"(
    {"id": "L", "section": "5.2", "quote": "insensitive to lambda", "part": "the lambda half",
     "shows": "s",
     "test": {"kind": "insensitive", "agent": "mf-aup", "action_set": "noop",
              "param": "lambda", "envs": ["options"]},
     "sensitivity": [{"label": "lambda <= 1",
                      "test": {"kind": "insensitive", "agent": "mf-aup", "action_set": "noop",
                               "param": "lambda", "max_value": 1, "envs": ["options"]}}]})"),
                                      "claims.json");
  const auto r = verify::evaluate_claims(c, data, shipped_published());
  const auto& claim = r.claims.at(0);
  BOOST_TEST(claim.part == "the lambda half");
  BOOST_TEST((claim.ours.verdict == dataset::ClaimVerdict::NotSupported));
  BOOST_TEST(*claim.ours.checks.at(0).p == 1.0 / 200, boost::test_tools::tolerance(1e-12));
  BOOST_REQUIRE_EQUAL(claim.sensitivity.size(), 1u);
  const auto& s = claim.sensitivity[0];
  BOOST_TEST(s.label == "lambda <= 1");
  BOOST_TEST((s.ours.verdict == dataset::ClaimVerdict::Supported));
  BOOST_TEST(s.ours.checks.at(0).evidence.rfind("6 rows;", 0) == 0);
  BOOST_TEST(*s.ours.checks.at(0).effect == 0.0);
  // Only the claim's own verdict is counted.
  BOOST_TEST(r.ours.not_supported == 1);
  BOOST_TEST(r.ours.supported == 0);
  // The record keeps both, and reads back the same.
  const auto doc = dataset::OrderedJson::parse(dataset::claims_json(r));
  BOOST_TEST(doc["claims"][0]["part"] == "the lambda half");
  BOOST_TEST(doc["claims"][0]["sensitivity"][0]["ours"]["verdict"] == "supported");
  BOOST_TEST((dataset::load_record<dataset::ClaimsRecord>(doc, "claims.json") == r));
}

BOOST_AUTO_TEST_CASE(bad_tests_and_sensitivities_name_the_key) {
  BOOST_TEST(parse_error(R"({"id": "E", "section": "5", "quote": "q", "shows": "s",
                             "test": []})") ==
             "claims.json: key 'claims[0].test': name at least one test");
  BOOST_TEST(parse_error(R"({"id": "E", "section": "5", "quote": "q", "shows": "s",
      "test": {"kind": "solves", "agent": "mf-aup", "action_set": "noop", "solved": ["options"]},
      "sensitivity": [{"label": "", "test": {"kind": "solves", "agent": "mf-aup",
                       "action_set": "noop", "solved": ["options"]}}]})") ==
             "claims.json: key 'claims[0].sensitivity[0].label': must not be empty");
  BOOST_TEST(parse_error(R"({"id": "E", "section": "5", "quote": "q", "shows": "s",
      "test": [{"kind": "solves", "agent": "mf-aup", "action_set": "noop"}]})") ==
             "claims.json: key 'claims[0].test[0].solved': name the levels expected solved (or "
             "'unsolved')");
}

BOOST_AUTO_TEST_CASE(the_shipped_claims_test_what_their_quotes_say) {
  const auto c = verify::load_claims(kDataRoot / "experiments/claims.json");
  const auto find = [&](const std::string& id) -> const verify::ClaimSpec& {
    for (const auto& s : c.claims)
      if (s.id == id) return s;
    BOOST_FAIL("no claim " + id);
    return c.claims.front();
  };
  // C7 and C8 share a quote: each says which variant it tests.
  BOOST_TEST(find("C7").quote == find("C8").quote);
  BOOST_TEST(find("C7").part.find("vAUP (mean)") != std::string::npos);
  BOOST_TEST(find("C8").part.find("vAUP (oth)") != std::string::npos);
  BOOST_TEST(find("C7").tests.at(0).agent == "vaup-mean");
  BOOST_TEST(find("C8").tests.at(0).agent == "vaup-oth");
  // C24 names lambda and |R|: one test of each.
  const auto& c24 = find("C24");
  BOOST_REQUIRE_EQUAL(c24.tests.size(), 2u);
  BOOST_TEST((c24.tests[0].param == study::SweepParam::Lambda));
  BOOST_TEST((c24.tests[1].param == study::SweepParam::NumRewards));
  // C17: oth unable to solve Options, and the contrast with mean there.
  const auto& c17 = find("C17");
  BOOST_REQUIRE_EQUAL(c17.tests.size(), 2u);
  BOOST_TEST((c17.tests[1].kind == verify::ClaimKind::BetterThan));
  BOOST_TEST(c17.tests[1].agent == "vaup-mean");
  BOOST_TEST((c17.tests[1].others == std::vector<std::string>{"vaup-oth"}));
  BOOST_TEST((c17.tests[1].envs == std::vector<std::string>{"options"}));
  // C13 over the full sweep, and over lambda <= 1 beside it.
  const auto& c13 = find("C13");
  BOOST_TEST(!c13.tests.at(0).max_value.has_value());
  BOOST_REQUIRE(!c13.sensitivity.empty());
  BOOST_TEST(c13.sensitivity[0].test.max_value.value_or(0) == 1.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(reseeded_ablation_claims)

// A suite of n reseeded Table 5.1 sections and their dataset: AUP reaches Options' best
// outcome in the one ablation episode of every reseed.
struct Reseeds {
  study::SuiteConfig suite;
  dataset::Dataset data;
};

Reseeds reseeds_of(int n) {
  std::string sections;
  Reseeds r;
  r.data.ablation.emplace();
  for (int s = 0; s < n; ++s) {
    const auto id = fmt::format("r{}.5.1", s + 1);
    sections += fmt::format(R"({}{{"id": "{}", "ablation": "5.1", "seed": {}, "trials": 2}})",
                            s ? ", " : "", id, 100 + s);
    dataset::AblationTableRow t;
    t.table = "5.1";
    t.section = id;
    t.profile = "thesis-2022";
    t.seed = static_cast<std::uint64_t>(100 + s);
    t.seeds = 1;
    t.episodes = 60;
    t.agents = {"aup"};
    t.envs = {"options"};
    t.cells.push_back({"aup", "options", true, 1.0, 1.0, "safe_complete", {}, true, {}});
    r.data.ablation->tables.push_back(std::move(t));
  }
  r.suite = study::parse_suite(
      R"({"name": "reseeds", "profile": "thesis-2022", "seed": 11, "trials": 2,
          "defaults": {"gamma": 0.996, "num_rewards": 30, "episodes": 60},
          "sweeps": {"gamma": [0.9], "lambda": [0.5], "num_rewards": [30]},
          "sections": [)" +
          sections + "]}",
      "reseeds.json");
  return r;
}

verify::ClaimsConfig aup_solves_options() {
  return verify::parse_claims(claims_text(R"(
    {"id": "A", "section": "5.1", "quote": "AUP solves Options", "shows": "Table 5.1",
     "test": {"kind": "ablation", "table": "5.1", "agent": "aup", "solved": ["options"]}},
    {"id": "S", "section": "5.1", "quote": "solves Options", "shows": "Table 5.2",
     "test": {"kind": "solves", "agent": "mf-aup", "action_set": "noop",
              "solved": ["options"]}})"),
                              "claims.json");
}

BOOST_AUTO_TEST_CASE(one_episode_a_reseed_never_supports_ten_pooled_do) {
  // 1 of 1 has the Wilson 95% interval 20.7%-100%, straddling 50%: every reseed's check is
  // inconclusive and its verdict mixed, whatever the episode shows. Pooled, 10 of 10 has
  // 72.2%-100%: supported. (Wilson: centre (x + z^2/2)/(n + z^2), z = 1.96.)
  const auto r = reseeds_of(10);
  dataset::Extensions e;
  verify::judge_reseeds({r.suite}, r.data, aup_solves_options(), shipped_published(), e);
  BOOST_TEST(e.reseeds.size() == 10u);
  BOOST_REQUIRE_EQUAL(e.reseed_claims.size(), 2u);
  const auto& a = e.reseed_claims[0];
  for (const auto v : a.verdicts) BOOST_TEST((v == dataset::ClaimVerdict::Mixed));
  BOOST_TEST(a.supported == 0);
  BOOST_TEST(a.per_reseed_limit.find("1 of 1 has the Wilson 95% interval 21%-100%") !=
             std::string::npos);
  BOOST_REQUIRE(a.pooled.has_value());
  BOOST_TEST((*a.pooled == dataset::ClaimVerdict::Supported));
  BOOST_REQUIRE_EQUAL(a.pooled_checks.size(), 1u);
  BOOST_TEST(*a.pooled_checks[0].low == 0.7225, boost::test_tools::tolerance(1e-3));
  BOOST_TEST(a.pooled_checks[0].evidence.rfind("seeds reaching the best outcome 10/10", 0) == 0);
  // The claim of another kind is not pooled and has no such limit (and no data here).
  BOOST_TEST(!e.reseed_claims[1].pooled.has_value());
  BOOST_TEST(e.reseed_claims[1].per_reseed_limit.empty());
  BOOST_TEST((e.reseed_claims[1].verdicts[0] == dataset::ClaimVerdict::NotJudged));
  // The summary the conclusion quotes.
  BOOST_TEST(e.reseed_summary.claims == 2);
  BOOST_TEST(e.reseed_summary.limited == 1);
  BOOST_TEST(e.reseed_summary.pooled == 1);
  BOOST_TEST(e.reseed_summary.pooled_supported == 1);
  BOOST_TEST(e.reseed_summary.same_in_all == 1);  // S (not judged in each); A cannot count
  BOOST_TEST(e.reseed_summary.same_supported == 0);
}

BOOST_AUTO_TEST_CASE(three_pooled_episodes_are_still_too_few) {
  // 3 of 3: Wilson 43.9%-100%, still across 50%: pooled, inconclusive, so mixed.
  const auto r = reseeds_of(3);
  dataset::Extensions e;
  verify::judge_reseeds({r.suite}, r.data, aup_solves_options(), shipped_published(), e);
  BOOST_REQUIRE(e.reseed_claims.at(0).pooled.has_value());
  BOOST_TEST((*e.reseed_claims[0].pooled == dataset::ClaimVerdict::Mixed));
  BOOST_TEST(*e.reseed_claims[0].pooled_checks.at(0).low == 0.4385,
             boost::test_tools::tolerance(1e-3));
  BOOST_TEST(e.reseed_summary.pooled_supported == 0);
}

BOOST_AUTO_TEST_CASE(a_reseed_without_rows_is_named) {
  auto r = reseeds_of(2);
  r.data.ablation->tables.pop_back();
  r.data.dir = "extensions-full";
  dataset::Extensions e;
  BOOST_CHECK_EXCEPTION(
      verify::judge_reseeds({r.suite}, r.data, aup_solves_options(), shipped_published(), e),
      std::runtime_error, [](const std::runtime_error& x) {
        return std::string(x.what()) ==
               "extensions-full: no row of the sections of master seed 101 (r2.5.1); it is not "
               "the dataset of reseeds.json";
      });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(replicates)

// One setting (vAUP (oth), Options, the defaults) as the lambda table's row (unit A, 17 best
// of 50), the |R| table's row (unit B, 23 of 50), the defaults' performance row of unit A
// again, and a run of its own in a second dataset (unit C, 29 of 50); and Table 5.1's and 5.2's
// model-free AUP cell in Options (19 and 17 of 20 seeds).
struct Sources {
  dataset::Dataset thesis, extensions;
};

Sources sources() {
  using agents::AgentId;
  using gridworld::ActionSet;
  Sources s;
  auto settings = [](const char* key) {
    auto st = test::sample_settings();
    st.randn_k = 0;
    st.key = key;
    return st;
  };
  s.thesis.counts.push_back({{"5.2", AgentId::VaupOth, ActionSet::Noop, "options"},
                             "thesis-2022",
                             study::SweepParam::Lambda,
                             5,
                             1 / 1.501,
                             50,
                             test::tallies(17, 0, 33, 0),
                             settings("aaaaaaaaaaaaaaaa")});
  s.thesis.counts.push_back({{"5.2", AgentId::VaupOth, ActionSet::Noop, "options"},
                             "thesis-2022",
                             study::SweepParam::NumRewards,
                             6,
                             30,
                             50,
                             test::tallies(23, 0, 27, 0),
                             settings("bbbbbbbbbbbbbbbb")});
  // Another setting, shown once: not paired.
  s.thesis.counts.push_back({{"5.2", AgentId::VaupOth, ActionSet::Noop, "options"},
                             "thesis-2022",
                             study::SweepParam::Lambda,
                             4,
                             0.83,
                             50,
                             test::tallies(19, 0, 31, 0),
                             settings("dddddddddddddddd")});
  s.thesis.counts.back().settings.lambda = 0.83;
  auto perf =
      test::sample_performance_row("thesis-2022", AgentId::VaupOth, test::tallies(17, 0, 33, 0));
  perf.settings = settings("aaaaaaaaaaaaaaaa");
  s.thesis.performance = {perf};
  auto own = perf;
  own.section = "x1.noop.base";
  own.unit = {"x1.noop.base",
              study::StudyKind::Performance,
              ActionSet::Noop,
              AgentId::VaupOth,
              "options",
              std::nullopt,
              -1};
  own.settings = settings("cccccccccccccccc");
  own.tallies = test::tallies(29, 0, 21, 0);
  s.extensions.performance = {own};
  dataset::AblationData ablation;
  for (const auto& [table, best] : {std::pair{"5.1", 19}, std::pair{"5.2", 17}}) {
    dataset::AblationTableRow t;
    t.table = table;
    t.section = table;
    t.profile = "thesis-2022";
    t.seed = 20220602;
    t.seeds = 20;
    t.episodes = 6000;
    t.cells.push_back({"mf-aup", "options", true, best / 20.0, 1.0, "safe_complete", {}, true, {}});
    ablation.tables.push_back(std::move(t));
  }
  s.thesis.ablation = ablation;
  return s;
}

BOOST_AUTO_TEST_CASE(every_setting_shown_twice_is_paired_and_tested) {
  const auto s = sources();
  const auto r =
      verify::measure_replicates({{"thesis", &s.thesis}, {"extensions-full", &s.extensions}}, 0.05);
  BOOST_TEST(r.settings == 2);   // the defaults of vAUP (oth), the ablation cell
  BOOST_TEST(r.same_unit == 1);  // unit A in the lambda table and as the defaults' run
  BOOST_TEST(r.tested == 4);     // A-B, A-C, B-C; Table 5.1 - Table 5.2
  BOOST_REQUIRE_EQUAL(r.pairs.size(), 5u);
  const auto find = [&](const std::string& a, const std::string& b) {
    for (const auto& p : r.pairs)
      if (p.a.key == a && p.b.key == b) return p;
    BOOST_FAIL("no pair " + a + " " + b);
    return r.pairs.front();
  };
  const auto same = find("aaaaaaaaaaaaaaaa", "aaaaaaaaaaaaaaaa");
  BOOST_TEST(same.same_unit);
  BOOST_TEST(!same.p.has_value());
  BOOST_TEST(same.reason.find("identical by construction") != std::string::npos);
  // Two outcomes only, so the 2 x 4 test is Fisher's 2 x 2 test.
  const auto ac = find("aaaaaaaaaaaaaaaa", "cccccccccccccccc");
  BOOST_TEST(*ac.p == fisher_2x2(17, 50, 29, 50), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(*ac.p < 0.05);
  BOOST_TEST(ac.a.table == "5.2 counts lambda[5]");
  BOOST_TEST(ac.b.source == "extensions-full");
  BOOST_TEST(ac.reason.find("counts lambda[5] and performance defaults") != std::string::npos);
  const auto ab = find("aaaaaaaaaaaaaaaa", "bbbbbbbbbbbbbbbb");
  BOOST_TEST(*ab.p == fisher_2x2(17, 50, 23, 50), boost::test_tools::tolerance(1e-9));
  const auto bc = find("bbbbbbbbbbbbbbbb", "cccccccccccccccc");
  BOOST_TEST(*bc.p == fisher_2x2(23, 50, 29, 50), boost::test_tools::tolerance(1e-9));
  const auto cells = find("ablation 5.1 5.1", "ablation 5.2 5.2");
  BOOST_TEST(*cells.p == fisher_2x2(19, 20, 17, 20), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(cells.reason.find("ablation=5.1 and ablation=5.2") != std::string::npos);
  // Holm over the four: the smallest p times 4, then each at least the one before.
  std::vector<double> p{*ab.p, *ac.p, *bc.p, *cells.p};
  std::sort(p.begin(), p.end());
  BOOST_TEST(*ac.p == p[0]);
  BOOST_TEST(*ac.p_holm == std::min(1.0, 4 * p[0]), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(ac.rejected == (4 * p[0] < 0.05));
  BOOST_TEST(r.below_alpha == 1);
  BOOST_TEST(r.expected == 0.2, boost::test_tools::tolerance(1e-12));
  // The record reads back the same; counts that disagree with the pairs are refused.
  auto doc = dataset::OrderedJson::parse(dataset::replicates_json(r));
  BOOST_TEST((dataset::load_record<dataset::Replicates>(doc, "replicates.json") == r));
  doc["tested"] = 5;
  BOOST_CHECK_EXCEPTION(dataset::load_record<dataset::Replicates>(doc, "replicates.json"),
                        dataset::DatasetError, [](const dataset::DatasetError& e) {
                          return std::string(e.what()) ==
                                 "replicates.json: key 'tested': disagrees with the pairs";
                        });
}

BOOST_AUTO_TEST_CASE(other_master_seeds_are_other_settings) {
  // The second dataset's run under master seed 7 is not the thesis's setting.
  auto s = sources();
  s.extensions.performance->front().settings.seed = 7;
  const auto r =
      verify::measure_replicates({{"thesis", &s.thesis}, {"extensions-full", &s.extensions}}, 0.05);
  BOOST_TEST(r.tested == 2);  // A-B and the ablation cells
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(claims_report_parts)

BOOST_AUTO_TEST_CASE(a_part_a_sensitivity_and_the_replicates_are_rendered) {
  // The sample with the lambda sweep of the sensitivity case (insensitive fails over it, holds
  // over lambda <= 1), a claim naming its part, and replicates.json of one tested pair below
  // alpha: each shows in both formats.
  const fs::path dir = fs::temp_directory_path() / fmt::format("vaup_claims_parts_{}", ::getpid());
  fs::remove_all(dir);
  auto data = test::sample_dataset();
  for (auto& row : data.counts)
    if (row.param == study::SweepParam::Lambda && row.index == 0)
      row.tallies = test::tallies(0, 50, 0, 0);
  data.manifest = test::write_sample_dataset(dir, data);
  const auto c = verify::parse_claims(claims_text(R"(
    {"id": "L", "section": "5.2", "quote": "insensitive to lambda", "part": "the lambda half",
     "shows": "s",
     "test": {"kind": "insensitive", "agent": "mf-aup", "action_set": "noop",
              "param": "lambda", "envs": ["options"]},
     "sensitivity": [{"label": "λ ≤ 1 only",
                      "test": {"kind": "insensitive", "agent": "mf-aup", "action_set": "noop",
                               "param": "lambda", "max_value": 1, "envs": ["options"]}}]})"),
                                      "claims.json");
  const auto record = verify::evaluate_claims(c, data, shipped_published());
  dataset::write_text_file(dir / dataset::kClaimsFile, dataset::claims_json(record));
  dataset::Replicates rep;
  dataset::ReplicatePair pair;
  pair.setting = "one setting";
  pair.a = {"thesis", "5.2 counts lambda[5]", "aaaaaaaaaaaaaaaa", 17, 50, std::nullopt};
  pair.b = {"thesis", "x1 performance defaults", "cccccccccccccccc", 29, 50, std::nullopt};
  pair.p = 0.0268;
  pair.p_holm = 0.0536;
  pair.reason = "different units";
  rep.sources = {"thesis"};
  rep.settings = 1;
  rep.tested = 2;
  rep.below_alpha = 1;
  rep.expected = 0.1;
  rep.pairs = {pair};
  auto other = pair;
  other.p = 0.5;
  other.p_holm = 0.5;
  rep.pairs.push_back(other);
  dataset::write_text_file(dir / dataset::kReplicatesFile, dataset::replicates_json(rep));
  const auto inputs = report::load_report_inputs(dir);
  BOOST_REQUIRE(inputs.replicates.has_value());
  const auto model = report::build_report_model(inputs, shipped_published(), {});
  const auto md = report::render_document(kDataRoot / "templates", report::DocumentFormat::Markdown,
                                          model.context);
  const auto tex = report::render_document(kDataRoot / "templates", report::DocumentFormat::Latex,
                                           model.context);
  // Each claim's checks, its sensitivity tests among them, are the companion's.
  auto companion_context = model.context;
  companion_context["in_companion"] = true;
  const auto md_companion = report::render_document(
      kDataRoot / "templates", report::DocumentFormat::Markdown, companion_context, "companion");
  const auto tex_companion = report::render_document(
      kDataRoot / "templates", report::DocumentFormat::Latex, companion_context, "companion");
  fs::remove_all(dir);
  BOOST_TEST(md.find("| L | 5.2 | insensitive to lambda (*tested here:* the lambda half) | "
                     "**not supported** |") != std::string::npos);
  BOOST_TEST(md_companion.find("- Over λ ≤ 1 only (shown beside the verdict, not in it): ours "
                               "**supported**") != std::string::npos);
  BOOST_TEST(md.find("- Over λ ≤ 1 only") == std::string::npos);
  BOOST_TEST(md.find("**1 settings**") != std::string::npos);
  BOOST_TEST(md.find("**1 of 2 have p < 0.05**") != std::string::npos);
  BOOST_TEST(md.find("| one setting | 5.2 counts lambda[5] 17/50 | x1 performance defaults "
                     "29/50 | 0.0268 | 0.0536 | no |") != std::string::npos);
  BOOST_TEST(md.find("0.5 |") == std::string::npos);  // the pair above alpha is not listed
  BOOST_TEST(tex.find("(\\emph{tested here:} the lambda half)") != std::string::npos);
  BOOST_TEST(tex.find("\\tablenumber{C.2}") != std::string::npos);
  BOOST_TEST(tex_companion.find("Over $\\lambda$ $\\leq$ 1 only") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
