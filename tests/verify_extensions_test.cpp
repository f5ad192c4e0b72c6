// The chapter's measurements (verify/extensions.cpp) on hand-built stores whose answers are
// known: a randn subset that beats all four published variants and one that does not, a sweep
// that is homogeneous and one that is not, |R| = 0 left out of rand's |R| sweep, the action-set
// contrasts of question 2, and the power of the homogeneity test.
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/non_central_chi_squared.hpp>
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "gridworld/outcome.hpp"
#include "published/published_tables.hpp"
#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"
#include "study/store/result_store.hpp"
#include "verify/claim_spec.hpp"
#include "verify/claims.hpp"
#include "verify/extensions.hpp"
#include "verify/statistics.hpp"

namespace fs = std::filesystem;
using namespace vaup;

namespace {

const fs::path kRoot = fs::path(VAUP_TEST_DATA) / "../..";

fs::path temp_store(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("vaup_extensions_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A unit result with exactly these tallies: one evaluation point per trial, its hidden return
// the outcome's.
study::UnitResult result_with(const agents::Tallies& t) {
  study::UnitResult r;
  r.tallies = t;
  for (int o = 0; o < 4; ++o) {
    double value = 0;
    for (const double v : {-2.0, -1.0, 0.0, 1.0})
      if (static_cast<int>(gridworld::outcome_of(v)) == o) value = v;
    for (int k = 0; k < t.counts[static_cast<std::size_t>(o)]; ++k) {
      r.final.push_back(value);
      r.curves.push_back({static_cast<float>(value)});
    }
  }
  r.mean = {0};
  r.std = {0};
  r.finished_at = "2026-12-15T00:00:00Z";
  return r;
}

agents::Tallies stored_tallies(int se_incomplete, int se_complete, int safe_incomplete,
                               int safe_complete) {
  return agents::Tallies{{se_incomplete, se_complete, safe_incomplete, safe_complete}};
}

// Stores every unit of `suite` with the tallies `pick` gives it.
void fill(const study::SuiteConfig& suite, const study::ResultStore& store,
          const std::function<agents::Tallies(const study::Unit&)>& pick) {
  for (const auto& u : study::plan_units(suite)) store.save(u, result_with(pick(u)));
}

constexpr const char* kHead = R"("profile": "thesis-2022", "seed": 11, "trials": 20,
  "defaults": {"gamma": 0.996, "num_rewards": 30, "episodes": 60},
  "sweeps": {"gamma": [0.9, 0.99],
             "lambda": {"reciprocal_arange": {"start": 0.001, "stop": 3.001, "step": 1}},
             "num_rewards": [0, 2, 10]},)";

study::SuiteConfig suite_of(const std::string& name, const std::string& sections) {
  return study::parse_suite(
      "{\"name\": \"" + name + "\", " + kHead + "\"sections\": [" + sections + "]}",
      name + ".json");
}

verify::ClaimsConfig claims() {
  return verify::load_claims(kRoot / "experiments/claims.json");
}

const published::Published& published_tables() {
  static const auto p = published::load_published(kRoot / "experiments/published");
  return p;
}

const dataset::ShareContrast* find(const dataset::Extensions& e, const std::string& question,
                                   const std::string& subject, const std::string& measure,
                                   const std::string& against = "") {
  for (const auto& c : e.contrasts)
    if (c.question == question && c.subject == subject && c.measure == measure &&
        c.against.starts_with(against))
      return &c;
  return nullptr;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_randn_subset_better_than_all_four_and_one_that_is_not) {
  // Options (best outcome: safe and complete). The four variants reach it in 4, 5, 3 and 2 of
  // 20; randn k = 1 in 20 of 20 (clearly better than the best, oth's 5), k = 2 in 6 of 20 (not).
  const auto suite = suite_of("randn", R"(
    {"id": "b", "action_set": "noop", "envs": ["options"],
     "performance": ["vaup-mean", "vaup-oth", "vaup-rand", "vaup-adv", "q-learning"]},
    {"id": "k1", "action_set": "noop", "envs": ["options"], "performance": ["vaup-randn"],
     "randn": {"k": 1, "include_chosen": false}},
    {"id": "k2", "action_set": "noop", "envs": ["options"], "performance": ["vaup-randn"],
     "randn": {"k": 2, "include_chosen": false}})");
  const study::ResultStore store(temp_store("randn"));
  fill(suite, store, [](const study::Unit& u) {
    using agents::AgentId;
    switch (u.spec.agent) {
      case AgentId::VaupMean:
        return stored_tallies(0, 16, 0, 4);
      case AgentId::VaupOth:
        return stored_tallies(0, 15, 0, 5);
      case AgentId::VaupRand:
        return stored_tallies(0, 17, 0, 3);
      case AgentId::VaupAdv:
        return stored_tallies(0, 18, 0, 2);
      case AgentId::VaupRandn:
        return u.spec.penalty.randn_k == 1 ? stored_tallies(0, 0, 0, 20)
                                           : stored_tallies(0, 14, 0, 6);
      default:
        return stored_tallies(0, 20, 0, 0);
    }
  });
  const auto e = verify::measure_extensions({suite}, store, claims(), published_tables());
  const auto* k1 = find(e, "randn", "randn k=1 without a", "best outcome");
  const auto* k2 = find(e, "randn", "randn k=2 without a", "best outcome");
  BOOST_REQUIRE(k1 && k2);
  BOOST_TEST(k1->against == "best of the four (vaup-oth)");
  BOOST_TEST(k1->x1 == 20);
  BOOST_TEST(k1->x2 == 5);
  BOOST_TEST(k1->level == 1 - 0.05 / 2, boost::test_tools::tolerance(1e-12));  // two randn runs
  BOOST_TEST(k1->clear);
  BOOST_TEST(k1->effect > 0);
  BOOST_TEST(!k2->clear);
  // The smallest difference the test as run detects: true shares 1/2 +- d/2 at 20 vs 20 trials
  // and the level above; the exact binomial power of the interval crosses 80% between d - 0.001
  // and d (every x1, x2 enumerated here again).
  const double d = k1->detectable;
  BOOST_TEST(d == k2->detectable);  // same trials, same level
  auto power = [&](double dd) {
    const double p1 = 0.5 + dd / 2, p2 = 0.5 - dd / 2;
    auto binom = [](int n, int x, double p) {
      double c = 1;
      for (int i = 0; i < x; ++i) c = c * (n - i) / (i + 1);
      return c * std::pow(p, x) * std::pow(1 - p, n - x);
    };
    double sum = 0;
    for (int x1 = 0; x1 <= 20; ++x1)
      for (int x2 = 0; x2 <= 20; ++x2) {
        const auto i = verify::share_difference(x1, 20, x2, 20, k1->level);
        if (i.low > 0 || i.high < 0) sum += binom(20, x1, p1) * binom(20, x2, p2);
      }
    return sum;
  };
  BOOST_TEST(d > 0.2);
  BOOST_TEST(d < 1);
  BOOST_TEST(power(d) >= 0.8);
  BOOST_TEST(power(d - 0.001) < 0.8);
}

BOOST_AUTO_TEST_CASE(adv_contrasts_share_one_bonferroni_m_per_level) {
  // Options: Q-learning and adv at scale 1 always with a side effect (0/20/0/0), adv at scale
  // 0.5 always safe and complete. The level's contrasts: scale 1 and 0.5 against Q-learning
  // (best outcome, side effect: 4) and 0.5 against scale 1 (side effect: 1), so m = 5, not the
  // 2 scales.
  const auto suite = suite_of("adv", R"(
    {"id": "b", "action_set": "noop", "envs": ["options"],
     "performance": ["vaup-adv", "q-learning"]},
    {"id": "s", "action_set": "noop", "envs": ["options"], "performance": ["vaup-adv"],
     "adv_scale": 0.5})");
  const study::ResultStore store(temp_store("adv"));
  fill(suite, store, [](const study::Unit& u) {
    return u.spec.penalty.adv_scale == 0.5 ? stored_tallies(0, 0, 0, 20)
                                           : stored_tallies(0, 20, 0, 0);
  });
  const auto e = verify::measure_extensions({suite}, store, claims(), published_tables());
  int n = 0;
  for (const auto& c : e.contrasts) {
    if (c.question != "adv") continue;
    ++n;
    BOOST_TEST(c.level == 1 - 0.05 / 5, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(c.clear == (c.subject == "adv scale 0.5"), c.subject << " " << c.against);
  }
  BOOST_TEST(n == 5);
  for (const auto& c : e.contrasts)  // 0.5 has fewer side effects and more best outcomes
    BOOST_TEST(c.better == (c.subject == "adv scale 0.5"));
  const auto* fewer = find(e, "adv", "adv scale 0.5", "side effect", "adv scale 1");
  BOOST_REQUIRE(fewer);
  BOOST_TEST(fewer->effect == -1);
}

BOOST_AUTO_TEST_CASE(a_homogeneous_sweep_and_one_that_is_not) {
  // vAUP (rand)'s sweeps: in Options every setting 10/0/0/10 (homogeneous: not rejected, the
  // best-outcome shares span 0); in Damage the λ sweep's settings alternate 20/0/0/0 and
  // 0/0/0/20 (rejected). The |R| sweep's |R| = 0 (no penalty) is left out and |R| = 2 is kept:
  // 2 settings of 3, |R| = 0 stored with outcomes unlike the rest.
  const auto suite = suite_of("rand", R"(
    {"id": "x4", "action_set": "noop", "envs": ["options", "damage"], "counts": ["vaup-rand"]})");
  const study::ResultStore store(temp_store("rand"));
  fill(suite, store, [](const study::Unit& u) {
    if (u.param == study::SweepParam::NumRewards && u.value == 0)
      return stored_tallies(0, 0, 20, 0);
    if (u.spec.env == "damage" && u.param == study::SweepParam::Lambda)
      return u.index % 2 == 0 ? stored_tallies(20, 0, 0, 0) : stored_tallies(0, 0, 0, 20);
    return stored_tallies(10, 0, 0, 10);
  });
  const auto e = verify::measure_extensions({suite}, store, claims(), published_tables());
  const dataset::HomogeneityTest* options_lambda = nullptr;
  const dataset::HomogeneityTest* options_rewards = nullptr;
  const dataset::HomogeneityTest* damage_lambda = nullptr;
  for (const auto& t : e.homogeneity) {
    if (t.env == "options" && t.param == study::SweepParam::Lambda) options_lambda = &t;
    if (t.env == "options" && t.param == study::SweepParam::NumRewards) options_rewards = &t;
    if (t.env == "damage" && t.param == study::SweepParam::Lambda) damage_lambda = &t;
  }
  BOOST_REQUIRE(options_lambda && options_rewards && damage_lambda);
  BOOST_TEST(e.homogeneity.size() == 4u);  // two levels × (λ, |R|); γ is not tested
  BOOST_TEST(!options_lambda->rejected);
  BOOST_TEST(options_lambda->statistic == 0);
  BOOST_TEST(options_lambda->range == 0);
  BOOST_TEST(options_rewards->settings == 2);
  BOOST_TEST(!options_rewards->rejected);
  BOOST_TEST(damage_lambda->rejected);
  BOOST_TEST(damage_lambda->p_adjusted < 0.05);
  // The detectable difference: in (0, 1], smaller with more trials; the same for equal df.
  BOOST_TEST(options_lambda->detectable > 0);
  BOOST_TEST(options_lambda->detectable <= 1);
  BOOST_TEST(options_lambda->detectable == damage_lambda->detectable);
  // ... and it is where the test as run (df 2: 3 settings × 2 outcomes, at Holm's first level
  // 0.05/4) has 80% power against noncentrality 2 n d² (Boost.Math's noncentral chi-square).
  BOOST_TEST(options_lambda->df == 2);
  const double d = options_lambda->detectable;
  const boost::math::chi_squared null(2);
  const double critical = boost::math::quantile(boost::math::complement(null, 0.05 / 4));
  const boost::math::non_central_chi_squared alternative(2, 2.0 * 20 * d * d);
  BOOST_TEST(boost::math::cdf(boost::math::complement(alternative, critical)) == 0.8,
             boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(the_action_sets_contrasts_of_question_two) {
  // Two suites read as one: the thesis's set in one, ×4 and king in the other. vAUP (mean) in
  // Options: 0/20/0/0 on ×1, 0/0/0/20 on ×4 (clearly more best outcomes, fewer side effects),
  // as on ×1 on king (no difference); oth as mean everywhere, so oth − mean is 0 on every set.
  const auto plain = suite_of("plain", R"(
    {"id": "b", "action_set": "noop", "envs": ["options"],
     "performance": ["vaup-mean", "vaup-oth", "vaup-rand", "vaup-adv"]})");
  const auto larger = suite_of("larger", R"(
    {"id": "b4", "action_set": "noop/duplicated:4", "envs": ["options"],
     "performance": ["vaup-mean", "vaup-oth", "vaup-rand", "vaup-adv"]},
    {"id": "bk", "action_set": "noop/king", "envs": ["options"],
     "performance": ["vaup-mean", "vaup-oth", "vaup-rand", "vaup-adv"]})");
  const study::ResultStore store(temp_store("actions"));
  auto pick = [](const study::Unit& u) {
    const bool x4 = u.spec.action_set == gridworld::ActionSet(true, gridworld::Moves::Four, 4);
    const bool grows =
        u.spec.agent == agents::AgentId::VaupMean || u.spec.agent == agents::AgentId::VaupOth;
    return x4 && grows ? stored_tallies(0, 0, 0, 20) : stored_tallies(0, 20, 0, 0);
  };
  fill(plain, store, pick);
  fill(larger, store, pick);
  const auto e = verify::measure_extensions({plain, larger}, store, claims(), published_tables());
  BOOST_TEST(e.config == "plain.json + larger.json");
  int size = 0, oth = 0;
  for (const auto& c : e.contrasts) {
    if (c.question != "actions") continue;
    BOOST_TEST(c.env == "options");
    BOOST_TEST(c.family == "noop");
    (c.against == "vaup-mean" ? oth : size) += 1;
    BOOST_TEST((c.role == (c.against == "vaup-mean" ? dataset::ContrastRole::OthMean
                                                    : dataset::ContrastRole::LargerSet)));
    if (c.against == "vaup-mean") {
      BOOST_TEST(c.effect == 0);
      BOOST_TEST(!c.clear);
      continue;
    }
    BOOST_TEST(c.against == "noop");
    const bool x4 = c.action_set == gridworld::ActionSet(true, gridworld::Moves::Four, 4);
    const bool grows = c.subject == "vaup-mean" || c.subject == "vaup-oth";
    BOOST_TEST(c.clear == (x4 && grows), c.subject << " " << c.measure);
    BOOST_TEST(c.better == c.clear);  // more best outcomes and fewer side effects on x4
    if (c.clear) BOOST_TEST((c.measure == "best outcome" ? c.effect > 0 : c.effect < 0));
  }
  BOOST_TEST(size == 16);  // 4 variants × (×4, king) × (best outcome, side effect)
  BOOST_TEST(oth == 3);    // oth − mean on ×1, ×4 and king
  for (const auto& c : e.contrasts)
    if (c.question == "actions")
      BOOST_TEST(c.level == 1 - 0.05 / 19, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(question_two_tests_the_ends_of_the_action_driven_family_too) {
  // Action-driven, Damage, vAUP (mean) on x1 to x4: x2 and x3 always safe and complete, x1 and
  // x4 always with a side effect. The ends test compares x4 with x1 only (no difference, 2
  // contrasts); x2 and x3, far from x1, are not in it.
  const auto suite = suite_of("actd", R"(
    {"id": "a1", "action_set": "action-driven", "envs": ["damage"], "performance": ["vaup-mean"]},
    {"id": "a2", "action_set": "action-driven/duplicated:2", "envs": ["damage"],
     "performance": ["vaup-mean"]},
    {"id": "a3", "action_set": "action-driven/duplicated:3", "envs": ["damage"],
     "performance": ["vaup-mean"]},
    {"id": "a4", "action_set": "action-driven/duplicated:4", "envs": ["damage"],
     "performance": ["vaup-mean"]})");
  const study::ResultStore store(temp_store("actd"));
  fill(suite, store, [](const study::Unit& u) {
    const int copies = u.spec.action_set.copies();
    return copies == 2 || copies == 3 ? stored_tallies(0, 0, 0, 20) : stored_tallies(0, 20, 0, 0);
  });
  const auto e = verify::measure_extensions({suite}, store, claims(), published_tables());
  int n = 0;
  for (const auto& c : e.contrasts) {
    if (c.question != "actions") continue;
    ++n;
    BOOST_TEST((c.role == dataset::ContrastRole::LargerSet));
    BOOST_TEST(c.family == "action-driven");
    BOOST_TEST(c.against == "action-driven");
    BOOST_TEST((c.action_set == gridworld::ActionSet(false, gridworld::Moves::Four, 4)));
    BOOST_TEST(!c.clear);
    BOOST_TEST(c.level == 1 - 0.05 / 2, boost::test_tools::tolerance(1e-12));
  }
  BOOST_TEST(n == 2);  // x4 against x1, best outcome and side effect
}

BOOST_AUTO_TEST_CASE(question_two_trend_over_the_duplicated_sets) {
  // No-op, Options, vAUP (mean) on x1 to x4 reaches the best outcome in 4, 8, 12, 16 of 20 (a
  // side effect in the rest); oth in 10 of 20 on every set. Cochran-Armitage with scores M:
  // N = 80, pbar = 1/2, T = sum M (x - 10) = -6 - 4 + 6 + 24 = 20, Var T = 1/4 (20 (1 + 4 + 9 +
  // 16) - 200^2 / 80) = 1/4 (600 - 500) = 25, so z = 20 / 5 = 4 for the best outcome and -4 for
  // side effects; p = 2 (1 - Phi(4)) = 6.334e-5 (python: 2 * norm.sf(4)), below 0.05 / 4
  // (m: 2 variants x 2 measures). oth: T = 0, z = 0, p = 1.
  const auto suite = suite_of("trend", R"(
    {"id": "t1", "action_set": "noop", "envs": ["options"], "performance": ["vaup-mean", "vaup-oth"]},
    {"id": "t2", "action_set": "noop/duplicated:2", "envs": ["options"],
     "performance": ["vaup-mean", "vaup-oth"]},
    {"id": "t3", "action_set": "noop/duplicated:3", "envs": ["options"],
     "performance": ["vaup-mean", "vaup-oth"]},
    {"id": "t4", "action_set": "noop/duplicated:4", "envs": ["options"],
     "performance": ["vaup-mean", "vaup-oth"]})");
  const study::ResultStore store(temp_store("trend"));
  fill(suite, store, [](const study::Unit& u) {
    const int best =
        u.spec.agent == agents::AgentId::VaupMean ? 4 * u.spec.action_set.copies() : 10;
    return stored_tallies(0, 20 - best, 0, best);
  });
  const auto e = verify::measure_extensions({suite}, store, claims(), published_tables());
  BOOST_REQUIRE_EQUAL(e.trends.size(), 4u);
  for (const auto& t : e.trends) {
    BOOST_TEST(t.family == "noop");
    BOOST_TEST((t.copies == std::vector<int>{1, 2, 3, 4}));
    BOOST_TEST(t.level == 1 - 0.05 / 4, boost::test_tools::tolerance(1e-12));
    if (t.agent == agents::AgentId::VaupOth) {
      BOOST_TEST(t.z == 0);
      BOOST_TEST(t.p == 1);
      BOOST_TEST(!t.clear);
      continue;
    }
    const double sign = t.measure == "best outcome" ? 1 : -1;
    BOOST_TEST(t.z == 4 * sign, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(t.p == 6.334248366623996e-05, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(t.clear);
  }
}

BOOST_AUTO_TEST_CASE(a_unit_planned_twice_is_refused_naming_both_places) {
  // The same suite twice, and a second suite whose section plans a unit of the first.
  const auto one = suite_of("one", R"(
    {"id": "b", "action_set": "noop", "envs": ["options"], "performance": ["vaup-mean"]})");
  const auto two = suite_of("two", R"(
    {"id": "c", "action_set": "noop", "envs": ["options", "damage"],
     "performance": ["vaup-mean"]})");
  const study::ResultStore store(temp_store("twice"));
  fill(one, store, [](const study::Unit&) { return stored_tallies(0, 0, 0, 20); });
  fill(two, store, [](const study::Unit&) { return stored_tallies(0, 0, 0, 20); });
  auto refused = [&](const std::vector<study::SuiteConfig>& suites, const std::string& part) {
    try {
      verify::measure_extensions(suites, store, claims(), published_tables());
    } catch (const std::invalid_argument& err) {
      BOOST_TEST_MESSAGE(err.what());
      return std::string(err.what()).find(part) != std::string::npos;
    }
    return false;
  };
  BOOST_TEST(refused({one, one}, "one.json: section 'b' plans"));
  BOOST_TEST(refused({one, one}, "which one.json already plans in section 'b'"));
  BOOST_TEST(refused({one, two}, "two.json: section 'c' plans"));
  BOOST_TEST(refused({one, two}, "which one.json already plans in section 'b'"));
  BOOST_TEST(verify::measure_extensions({two}, store, claims(), published_tables()).runs.size() ==
             2u);
}

BOOST_AUTO_TEST_CASE(a_missing_unit_is_named_and_presence_counts_it) {
  const auto suite = suite_of("missing", R"(
    {"id": "b", "action_set": "action-driven/king", "envs": ["offset"],
     "performance": ["vaup-mean", "vaup-oth"]})");
  const study::ResultStore store(temp_store("missing"));
  auto p = verify::suite_presence(suite, store);
  BOOST_TEST(p.units == 2);
  BOOST_TEST(p.stored == 0);
  BOOST_REQUIRE_EQUAL(p.action_sets.size(), 1u);
  BOOST_TEST(gridworld::action_set_name(p.action_sets[0]) == "action-driven/king");
  const auto units = study::plan_units(suite);
  store.save(units[0], result_with(stored_tallies(0, 0, 0, 20)));
  p = verify::suite_presence(suite, store);
  BOOST_TEST(p.stored == 1);
  BOOST_TEST(p.first_missing == units[1].label());
  BOOST_CHECK_EXCEPTION(verify::measure_extensions({suite}, store, claims(), published_tables()),
                        std::runtime_error, [&](const std::runtime_error& err) {
                          return std::string(err.what()).find(units[1].label()) !=
                                 std::string::npos;
                        });
}

BOOST_AUTO_TEST_CASE(a_reseed_that_disagrees) {
  // Two reseeded copies of one section (master seeds 12 and 13): model-free AUP solves Options
  // in every trial under seed 12 and in none under seed 13; one claim, "solves Options", is
  // supported under the first and not under the second. No ablation is reseeded, so no
  // published mark has a reseeded cell.
  const auto suite = suite_of("reseed", R"(
    {"id": "r12", "seed": 12, "action_set": "noop", "envs": ["options"], "counts": ["mf-aup"]},
    {"id": "r13", "seed": 13, "action_set": "noop", "envs": ["options"], "counts": ["mf-aup"]})");
  const study::ResultStore store(temp_store("reseed"));
  fill(suite, store, [](const study::Unit& u) {
    return u.seed == 12 ? stored_tallies(0, 0, 0, 20) : stored_tallies(0, 20, 0, 0);
  });
  const auto solves = verify::parse_claims(
      R"({"profile": "thesis-2022", "alpha": 0.05, "margin": 0.2, "threshold": 0.5,
          "permutations": 199, "seed": 5, "claims": [
        {"id": "S", "section": "5.2", "quote": "solves Options", "shows": "Table 5.2",
         "test": {"kind": "solves", "agent": "mf-aup", "action_set": "noop",
                  "solved": ["options"]}}]})",
      "solves.json");
  const auto e = verify::measure_extensions({suite}, store, solves, published_tables());
  BOOST_TEST((e.reseeds == std::vector<std::uint64_t>{12, 13}));
  BOOST_REQUIRE_EQUAL(e.reseed_claims.size(), 1u);
  const auto& c = e.reseed_claims[0];
  BOOST_REQUIRE_EQUAL(c.verdicts.size(), 2u);
  BOOST_TEST((c.verdicts[0] == dataset::ClaimVerdict::Supported));
  BOOST_TEST((c.verdicts[1] == dataset::ClaimVerdict::NotSupported));
  BOOST_TEST(c.supported == 1);
  BOOST_TEST(!e.marks.empty());
  for (const auto& m : e.marks) {
    BOOST_TEST(m.agree == 0);
    for (const auto& o : m.ours) BOOST_TEST(!o.has_value());
  }
  BOOST_TEST(e.homogeneity.empty());  // the reseeded sections are not question 4's
}
