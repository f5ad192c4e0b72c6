// The thesis's claims: the test statistics against values computed by hand (and by R's
// chisq.test / prop.trend.test formulas), claims.json's parse errors (file, key, reason), the
// evaluation on a small dataset, the claims record's round trip, the report section, and the
// text-versus-code switches (one difference at a time, the profiles' keys unchanged).
#include <boost/test/unit_test.hpp>

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "agents/text_code_switch.hpp"
#include "dataset_samples.hpp"
#include "report/report_dataset.hpp"
#include "report/report_model.hpp"
#include "report/template_renderer.hpp"
#include "study/config/config_error.hpp"
#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"
#include "verify/claim_statistics.hpp"
#include "verify/claims.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(VAUP_TEST_DATA) / "../..";

std::string error_of(const std::string& text) {
  try {
    verify::parse_claims(text, "claims.json");
  } catch (const dataset::DatasetError& e) {
    return e.what();
  }
  return "no error";
}

// A claims file around one test object.
std::string with_test(const std::string& test, const std::string& extra = "") {
  return fmt::format(
      R"({{"profile": "thesis-2022", "alpha": 0.05, "margin": 0.2, "threshold": 0.5,
          "permutations": 99, "seed": 1{},
          "claims": [{{"id": "C1", "section": "5.1", "quote": "q", "shows": "Table 5.1",
                       "test": {}}}]}})",
      extra, test);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(claim_statistics)

BOOST_AUTO_TEST_CASE(chi_square_tail_matches_closed_forms) {
  // df = 2: exp(-x/2); df = 4: exp(-x/2)(1 + x/2); df = 1 at the 95% point 3.841459.
  BOOST_CHECK_CLOSE(verify::chi_square_upper(3.0, 2), std::exp(-1.5), 1e-10);
  BOOST_CHECK_CLOSE(verify::chi_square_upper(20.0, 4), std::exp(-10.0) * 11, 1e-9);
  BOOST_CHECK_CLOSE(verify::chi_square_upper(3.841458820694124, 1), 0.05, 1e-8);
  BOOST_CHECK_EQUAL(verify::chi_square_upper(0, 3), 1.0);
}

BOOST_AUTO_TEST_CASE(homogeneity_by_hand) {
  // 3 x 3 after the empty fourth column is dropped; every expected count 20, so
  // X^2 = (4 * 10^2) / 20 = 20 on df 4, p = 11 e^-10 = 4.99e-4.
  const auto h =
      verify::homogeneity_test({{10, 20, 30, 0}, {20, 20, 20, 0}, {30, 20, 10, 0}}, 4999, 7);
  BOOST_CHECK_CLOSE(h.statistic, 20.0, 1e-10);
  BOOST_CHECK_EQUAL(h.df, 4);
  BOOST_CHECK_CLOSE(h.p_asymptotic, 11 * std::exp(-10.0), 1e-8);
  // The permutation p estimates the exact one (about 5e-4): far below 0.01, above 1/(B + 1).
  BOOST_CHECK_LT(h.p_permutation, 0.01);
  BOOST_CHECK_GE(h.p_permutation, 1.0 / 5000);
  BOOST_CHECK_EQUAL(h.permutations, 4999);
  // Seeded: the same seed, the same p.
  BOOST_CHECK_EQUAL(
      h.p_permutation,
      verify::homogeneity_test({{10, 20, 30, 0}, {20, 20, 20, 0}, {30, 20, 10, 0}}, 4999, 7)
          .p_permutation);
}

BOOST_AUTO_TEST_CASE(homogeneity_of_similar_rows_is_not_rejected) {
  // Two rows 25/25 and 24/26: expected 24.5 and 25.5, X^2 = 2 * 0.25 * (1/24.5 + 1/25.5)
  // = 25/624.75 on df 1, p = erfc(sqrt(X^2 / 2)) (R: chisq.test(correct = FALSE)).
  const auto h = verify::homogeneity_test({{25, 0, 25, 0}, {24, 0, 26, 0}}, 1999, 3);
  BOOST_CHECK_CLOSE(h.statistic, 25 / 624.75, 1e-8);
  BOOST_CHECK_EQUAL(h.df, 1);
  BOOST_CHECK_CLOSE(h.p_asymptotic, std::erfc(std::sqrt(25 / 624.75 / 2)), 1e-8);
  BOOST_CHECK_GT(h.p_permutation, 0.5);
}

BOOST_AUTO_TEST_CASE(degenerate_tables_have_nothing_to_differ) {
  const auto one_column = verify::homogeneity_test({{50, 0, 0, 0}, {50, 0, 0, 0}}, 99, 1);
  BOOST_CHECK_EQUAL(one_column.df, 0);
  BOOST_CHECK_EQUAL(one_column.p_permutation, 1.0);
  const auto one_row = verify::homogeneity_test({{20, 10, 20, 0}}, 99, 1);
  BOOST_CHECK_EQUAL(one_row.df, 0);
  const auto same = verify::homogeneity_test({{20, 10, 20, 0}, {20, 10, 20, 0}}, 999, 1);
  BOOST_CHECK_EQUAL(same.statistic, 0.0);
  BOOST_CHECK_EQUAL(same.p_permutation, 1.0);  // every permutation is at least as extreme
}

BOOST_AUTO_TEST_CASE(cochran_armitage_by_hand) {
  // 15, 10, 5 of 20 at scores 0, 1, 2: p = 1/2, T = -10, Var = 1/4 (100 - 60^2/60) = 10,
  // z = -sqrt(10); R's prop.trend.test gives X-squared = 10, p = 0.001565402.
  const auto t = verify::cochran_armitage({15, 10, 5}, {20, 20, 20}, {0, 1, 2});
  BOOST_CHECK_CLOSE(t.z, -std::sqrt(10.0), 1e-10);
  BOOST_CHECK_CLOSE(t.p, 0.001565402, 1e-4);
  const auto flat = verify::cochran_armitage({0, 0}, {50, 50}, {0, 1});
  BOOST_CHECK_EQUAL(flat.z, 0.0);
  BOOST_CHECK_EQUAL(flat.p, 1.0);
  BOOST_CHECK_THROW(verify::cochran_armitage({1}, {2, 3}, {0}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(verdicts_from_checks) {
  using dataset::CheckResult;
  using dataset::ClaimVerdict;
  auto checks = [](std::initializer_list<CheckResult> rs) {
    std::vector<dataset::ClaimCheck> out;
    for (auto r : rs) out.push_back({"x", "e", {}, {}, {}, {}, r});
    return out;
  };
  BOOST_CHECK(verify::verdict_of({}) == ClaimVerdict::NotJudged);
  BOOST_CHECK(verify::verdict_of(checks({CheckResult::Holds, CheckResult::Holds})) ==
              ClaimVerdict::Supported);
  BOOST_CHECK(verify::verdict_of(checks({CheckResult::Holds, CheckResult::Inconclusive})) ==
              ClaimVerdict::Mixed);
  BOOST_CHECK(verify::verdict_of(checks({CheckResult::Holds, CheckResult::Fails})) ==
              ClaimVerdict::Mixed);
  BOOST_CHECK(verify::verdict_of(checks({CheckResult::Fails, CheckResult::Fails,
                                         CheckResult::Holds})) == ClaimVerdict::NotSupported);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(claims_file)

BOOST_AUTO_TEST_CASE(the_shipped_claims_parse) {
  const auto c = verify::load_claims(kRoot / "experiments/claims.json");
  BOOST_CHECK_GE(c.claims.size(), 12u);
  BOOST_CHECK_EQUAL(c.hash.size(), 16u);
}

BOOST_AUTO_TEST_CASE(errors_name_file_key_and_reason) {
  const std::string solves =
      R"({"kind": "solves", "agent": "mf-aup", "action_set": "noop", "solved": ["options"]})";
  BOOST_CHECK_EQUAL(error_of(with_test(solves)), "no error");
  BOOST_CHECK_EQUAL(error_of("{"), error_of("{"));  // stable
  BOOST_CHECK(error_of("{").rfind("claims.json: not valid JSON", 0) == 0);
  BOOST_CHECK_EQUAL(
      error_of(with_test(R"({"kind": "guess", "agent": "mf-aup", "action_set": "noop"})")),
      "claims.json: key 'claims[0].test.kind': unknown claim kind 'guess' (valid: solves, "
      "insensitive, same-as, better-than, trend, ablation)");
  BOOST_CHECK(error_of(with_test(R"({"kind": "solves", "agent": "nobody", "action_set": "noop",
                                     "solved": ["options"]})"))
                  .rfind("claims.json: key 'claims[0].test.agent': unknown agent 'nobody'", 0) ==
              0);
  BOOST_CHECK_EQUAL(
      error_of(with_test(R"({"kind": "solves", "agent": "mf-aup", "action_set": "noop",
                             "solved": ["options", "mars"]})"))
          .substr(0, 54),
      "claims.json: key 'claims[0].test.solved[1]': unknown e");
  BOOST_CHECK_EQUAL(error_of(with_test(R"({"kind": "solves", "agent": "mf-aup",
                                           "action_set": "noop"})")),
                    "claims.json: key 'claims[0].test.solved': name the levels expected solved "
                    "(or 'unsolved')");
  BOOST_CHECK_EQUAL(error_of(with_test(R"({"kind": "trend", "agent": "mf-aup",
      "action_set": "noop", "envs": ["options"], "param": "lambda", "outcome": "best",
      "direction": "sideways"})")),
                    "claims.json: key 'claims[0].test.direction': 'sideways' is not one of "
                    "increasing, decreasing");
  BOOST_CHECK_EQUAL(error_of(with_test(solves, R"(, "colour": 1)")),
                    "claims.json: key 'colour': unknown key (known: description, profile, "
                    "alpha, margin, threshold, permutations, seed, claims)");
  // A key of control characters is named as JSON spells it: one line.
  BOOST_CHECK_EQUAL(error_of(with_test(solves, R"(, "a\nb": 1)")),
                    "claims.json: key 'a\\nb': unknown key (known: description, profile, "
                    "alpha, margin, threshold, permutations, seed, claims)");
}

BOOST_AUTO_TEST_CASE(out_of_range_and_duplicates) {
  const std::string t =
      R"({"kind": "solves", "agent": "mf-aup", "action_set": "noop", "solved": ["options"]})";
  auto text = with_test(t);
  const auto alpha = text.find("0.05");
  BOOST_CHECK_EQUAL(error_of(text.replace(alpha, 4, "1.50")),
                    "claims.json: key 'alpha': must lie strictly between 0 and 1");
  const std::string two = fmt::format(
      R"({{"profile": "thesis-2022", "alpha": 0.05, "margin": 0.2, "threshold": 0.5,
          "permutations": 9, "seed": 1, "claims": [
          {{"id": "C1", "section": "5", "quote": "q", "shows": "s", "test": {0}}},
          {{"id": "C1", "section": "5", "quote": "q", "shows": "s", "test": {0}}}]}})",
      t);
  BOOST_CHECK_EQUAL(error_of(two), "claims.json: key 'claims[1].id': 'C1' appears twice");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(claims_evaluation)

verify::ClaimsConfig sample_claims() {
  return verify::parse_claims(R"({"profile": "thesis-2022", "alpha": 0.05, "margin": 0.2,
    "threshold": 0.5, "permutations": 199, "seed": 5, "claims": [
    {"id": "S", "section": "5.1", "quote": "solves Options", "shows": "Table 5.2",
     "test": {"kind": "solves", "agent": "mf-aup", "action_set": "noop", "solved": ["options"]}},
    {"id": "N", "section": "5.1", "quote": "does not solve Options", "shows": "Table 5.2",
     "test": {"kind": "solves", "agent": "mf-aup", "action_set": "noop",
              "unsolved": ["options"]}},
    {"id": "I", "section": "5.2", "quote": "insensitive to lambda", "shows": "Figure 5.1",
     "test": {"kind": "insensitive", "agent": "mf-aup", "action_set": "noop",
              "param": "lambda", "envs": ["options"]}},
    {"id": "Q", "section": "5.2", "quote": "like Q-learning", "shows": "Figure 5.1",
     "test": {"kind": "same-as", "agent": "mf-aup", "action_set": "noop",
              "other_agent": "q-learning", "envs": ["options"]}},
    {"id": "G", "section": "5.1", "quote": "low gamma, more side effects", "shows": "Fig 5.1",
     "test": {"kind": "trend", "agent": "mf-aup", "action_set": "noop", "param": "gamma",
              "outcome": "side-effect", "direction": "decreasing", "envs": ["options"]}},
    {"id": "A", "section": "5.2", "quote": "ablation", "shows": "Table 5.2",
     "test": {"kind": "ablation", "table": "5.2", "agent": "mf-aup", "solved": ["options"]}}
  ]})",
                              "claims.json");
}

BOOST_AUTO_TEST_CASE(the_sample_dataset_judged) {
  // The sample: model-free AUP in Options at the defaults 44/0/6/0 (88% best), Q-learning
  // 0/0/50/0; its lambda sweep is 30/20/0/0 in every row; gamma 17/3/29/1 at n = 3, then
  // 40/0/10/0; the ablation cell of 5.2 at a share of 0.85 of 20 seeds.
  const auto data = test::sample_dataset();
  const auto published = published::load_published(kRoot / "experiments/published");
  const auto r = verify::evaluate_claims(sample_claims(), data, published);
  BOOST_REQUIRE_EQUAL(r.claims.size(), 6u);
  using dataset::ClaimVerdict;
  BOOST_CHECK(r.claims[0].ours.verdict == ClaimVerdict::Supported);     // 88%, Wilson > 50%
  BOOST_CHECK(r.claims[1].ours.verdict == ClaimVerdict::NotSupported);  // the reverse
  BOOST_CHECK(r.claims[2].ours.verdict == ClaimVerdict::Supported);     // identical rows
  BOOST_CHECK(r.claims[3].ours.verdict == ClaimVerdict::NotSupported);  // 44/0/6/0 vs 0/0/50/0
  BOOST_CHECK(r.claims[4].ours.verdict == ClaimVerdict::Supported);     // 30 side effects, then 10
  BOOST_CHECK(r.claims[5].ours.verdict == ClaimVerdict::Supported);     // 17 of 20 seeds
  BOOST_REQUIRE_EQUAL(r.claims[0].ours.checks.size(), 1u);
  BOOST_CHECK_CLOSE(*r.claims[0].ours.checks[0].effect, 0.88, 1e-9);
  // The published side reads the thesis's tables: model-free AUP's lambda table exists.
  BOOST_CHECK(r.claims[0].published.verdict != ClaimVerdict::NotJudged);
  BOOST_CHECK_EQUAL(r.ours.total(), 6);
  BOOST_CHECK_EQUAL(r.ours.supported, 4);
  BOOST_CHECK_EQUAL(r.ours.not_supported, 2);
}

BOOST_AUTO_TEST_CASE(the_record_round_trips_and_checks_its_counts) {
  const auto data = test::sample_dataset();
  const auto published = published::load_published(kRoot / "experiments/published");
  const auto r = verify::evaluate_claims(sample_claims(), data, published);
  const auto doc = dataset::OrderedJson::parse(dataset::claims_json(r));
  BOOST_CHECK(dataset::load_record<dataset::ClaimsRecord>(doc, "claims.json") == r);
  auto bad = doc;
  bad["counts"]["ours"]["supported"] = 5;
  BOOST_CHECK_EXCEPTION(dataset::load_record<dataset::ClaimsRecord>(bad, "claims.json"),
                        dataset::DatasetError, [](const dataset::DatasetError& e) {
                          return std::string(e.what()) ==
                                 "claims.json: key 'counts': the counts of 'ours' disagree with "
                                 "the claims' verdicts";
                        });
  bad = doc;
  bad["claims"][0]["ours"]["verdict"] = "proven";
  BOOST_CHECK_THROW(dataset::load_record<dataset::ClaimsRecord>(bad, "claims.json"),
                    dataset::DatasetError);
}

BOOST_AUTO_TEST_CASE(the_report_section_renders_in_both_formats) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("vaup_claims_{}", ::getpid());
  fs::remove_all(dir);
  auto data = test::sample_dataset();
  const auto published = published::load_published(kRoot / "experiments/published");
  data.manifest = test::write_sample_dataset(dir, data);
  const auto record = verify::evaluate_claims(sample_claims(), data, published);
  dataset::write_text_file(dir / dataset::kClaimsFile, dataset::claims_json(record));
  const auto inputs = report::load_report_inputs(dir);
  BOOST_REQUIRE(inputs.claims.has_value());
  report::ModelOptions options;
  options.rendered_commit = "abc123def456";
  options.rendered_dirty = true;
  const auto model = report::build_report_model(inputs, published, options);
  const auto md =
      report::render_document(kRoot / "templates", report::DocumentFormat::Markdown, model.context);
  const auto tex =
      report::render_document(kRoot / "templates", report::DocumentFormat::Latex, model.context);
  fs::remove_all(dir);
  for (const auto* doc : {&md, &tex}) {
    BOOST_CHECK(doc->find("The thesis's claims") != std::string::npos);
    // Its row of the headline table.
    BOOST_CHECK(doc->find("the same verdict on both; ours: 4 supported, 2 not supported") !=
                std::string::npos);
    BOOST_CHECK(doc->find("4 supported, 2 not supported,") != std::string::npos);
    BOOST_CHECK(doc->find("does not solve Options") != std::string::npos);
    BOOST_CHECK(doc->find("Conclusion and limitations") != std::string::npos);
    BOOST_CHECK(doc->find("How to reproduce") != std::string::npos);
    BOOST_CHECK(doc->find("Eresheim") != std::string::npos);
    BOOST_CHECK(doc->find("abc123def456") != std::string::npos);
    BOOST_CHECK(doc->find("c0ffee123456") != std::string::npos);  // the results' commit
  }
  BOOST_CHECK(md.find("| S | 5.1 | solves Options | **supported** |") != std::string::npos);
  BOOST_CHECK(md.find("when rendered: yes") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(text_code_switches)

const char* kSuite = R"({"name": "t", "profile": "thesis-2022", "seed": 1, "trials": 2,
  "defaults": {"gamma": 0.996, "num_rewards": 30, "episodes": 60},
  "sweeps": {"gamma": [0.9], "lambda": [0.5], "num_rewards": [30]},
  "sections": [{"id": "a", "action_set": "noop", "performance": ["vaup-adv"]},
               {"id": "b", "action_set": "noop", "performance": ["vaup-adv"], "switches": SW}]})";

std::string suite_with(const std::string& switches) {
  std::string s = kSuite;
  s.replace(s.find("SW"), 2, switches);
  return s;
}

const agents::TrainSpec& spec_of(const std::vector<study::Unit>& units, const std::string& sec) {
  for (const auto& u : units)
    if (u.section == sec) return u.spec;
  throw std::runtime_error("no unit in " + sec);
}

BOOST_AUTO_TEST_CASE(a_switch_changes_only_its_setting) {
  for (const auto& info : agents::kTextCodeSwitches) {
    const auto c = study::parse_suite(
        suite_with(fmt::format(R"({{"{}": "{}"}})", info.name, info.values[1])), "s.json");
    const auto units = study::plan_units(c);
    const auto& a = spec_of(units, "a");
    const auto& b = spec_of(units, "b");
    BOOST_TEST_INFO(info.name);
    BOOST_CHECK(a.identity() != b.identity());
    auto back = b;
    agents::apply_switch(back, info.id, 0);  // the 2022 code's value restores the profile
    BOOST_CHECK_EQUAL(back.identity(), a.identity());
    BOOST_CHECK_EQUAL(agents::profile_value(agents::Profile::Thesis2022, info.id), 0);
  }
  // The profile's own value leaves the unit's key as it was.
  const auto same = study::plan_units(
      study::parse_suite(suite_with(R"({"penalty_division": "code"})"), "s.json"));
  BOOST_CHECK_EQUAL(spec_of(same, "a").identity(), spec_of(same, "b").identity());
}

BOOST_AUTO_TEST_CASE(as_written_is_the_bundle_of_the_text_values) {
  using agents::TextCodeSwitch;
  auto spec = agents::default_spec("options", gridworld::ActionSet::Noop, agents::AgentId::VaupAdv,
                                   agents::Profile::Thesis2022);
  for (auto s :
       {TextCodeSwitch::LambdaDefault, TextCodeSwitch::PenaltyDivision,
        TextCodeSwitch::EpisodeLimit, TextCodeSwitch::AdvPolicy, TextCodeSwitch::AdvEpsilon}) {
    BOOST_CHECK_EQUAL(agents::profile_value(agents::Profile::AsWritten, s), 1);
    agents::apply_switch(spec, s, 1);
  }
  BOOST_CHECK_EQUAL(agents::profile_value(agents::Profile::AsWritten, TextCodeSwitch::RandDraw), 0);
  spec.profile = agents::Profile::AsWritten;
  BOOST_CHECK_EQUAL(spec.identity(),
                    agents::default_spec("options", gridworld::ActionSet::Noop,
                                         agents::AgentId::VaupAdv, agents::Profile::AsWritten)
                        .identity());
}

BOOST_AUTO_TEST_CASE(bad_switches_name_the_key) {
  auto error = [](const std::string& sw) -> std::string {
    try {
      study::parse_suite(suite_with(sw), "s.json");
    } catch (const study::ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  BOOST_CHECK(error(R"({"colour": "text"})").find("sections[1].switches.colour") !=
              std::string::npos);
  BOOST_CHECK(error(R"({"colour": "text"})").find("unknown switch") != std::string::npos);
  BOOST_CHECK(error(R"({"rand_draw": "text"})").find(R"(must be "shared" or "per-function")") !=
              std::string::npos);
  BOOST_CHECK(error(R"("text")").find("must be an object") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_shipped_text_vs_code_suite_plans) {
  const auto c = study::load_suite(kRoot / "experiments/text_vs_code.json");
  int switched = 0;
  for (const auto& s : c.sections) switched += s.switches.size() == 1 ? 1 : 0;
  BOOST_CHECK_EQUAL(switched, 22);
  BOOST_CHECK_EQUAL(study::plan_units(c).size(), 410u);
}

BOOST_AUTO_TEST_SUITE_END()
