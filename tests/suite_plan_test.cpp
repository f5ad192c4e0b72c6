// A suite planned once (study/plan/suite_plan.hpp): its parts are the units and tables that
// planning with the same filter gives, in the same order.
#include <boost/test/unit_test.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/config/suite_config.hpp"
#include "study/plan/suite_plan.hpp"

using namespace vaup;

namespace {

// Two sections (one with an ablation table, one without), every study kind; `lambda` sets the
// default lambda: 1.0 lies in the sweep (the counts agents' curves come from the sweep), 0.25
// does not (the counts agents get performance units of their own).
study::SuiteConfig two_sections(double lambda) {
  return study::parse_suite(R"({
  "name": "two", "profile": "thesis-2022", "seed": 7, "trials": 2,
  "defaults": {"gamma": 0.996, "lambda": )" +
                                std::to_string(lambda) +
                                R"(, "num_rewards": 4, "episodes": 40},
  "sweeps": {"gamma": [0.9, 0.99], "lambda": [0.5, 1.0], "num_rewards": [0, 4]},
  "sections": [{"id": "a", "action_set": "noop", "envs": ["correction", "offset"],
                "counts": ["mf-aup", "vaup-rand"], "performance": ["q-learning"],
                "ablation": "5.2"},
               {"id": "b", "action_set": "noop", "envs": ["options"],
                "counts": ["mf-aup"], "performance": ["q-learning", "vaup-rand"]}],
  "ablation": {"seeds": 3}
})",
                            "two.json");
}

std::vector<std::string> keys(const std::vector<study::Unit>& units) {
  std::vector<std::string> out;
  for (const auto& u : units) out.push_back(u.key() + " " + u.section);
  return out;
}

std::vector<std::string> keys(const std::vector<study::ablation::AblationUnit>& tables) {
  std::vector<std::string> out;
  for (const auto& t : tables) out.push_back(t.key() + " " + t.section);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(suite_plans)

BOOST_AUTO_TEST_CASE(a_plan_holds_the_suites_units_and_tables_in_order) {
  const auto a = two_sections(1.0), b = two_sections(0.25);
  const auto plans = study::plan_suites({a, b});
  BOOST_REQUIRE_EQUAL(plans.size(), 2u);
  BOOST_TEST(keys(plans[0].units) == keys(study::plan_units(a)), boost::test_tools::per_element());
  BOOST_TEST(keys(plans[1].units) == keys(study::plan_units(b)), boost::test_tools::per_element());
  BOOST_TEST(keys(plans[0].tables) == keys(study::ablation::plan_ablation_units(a)),
             boost::test_tools::per_element());
  BOOST_TEST(plans[1].suite.file == b.file);
  // By hand: section a, 2 levels x 2 counts agents x 6 sweep values + 2 levels x 1 performance
  // agent; section b, 1 x 1 x 6 + 1 x 2. Without the default in the sweep every counts agent
  // has a performance unit more: 4 in a, 1 in b.
  BOOST_TEST(plans[0].units.size() == 24u + 2u + 6u + 2u);
  BOOST_TEST(plans[1].units.size() == 24u + 2u + 6u + 2u + 4u + 1u);
  BOOST_TEST(plans[0].tables.size() == 1u);
}

BOOST_AUTO_TEST_CASE(a_part_is_what_planning_with_its_filter_gives) {
  for (const double lambda : {1.0, 0.25}) {
    const auto suite = two_sections(lambda);
    const auto plan = study::plan_suites({suite}).at(0);
    for (const std::string section : {"", "a", "b"})
      for (const std::string only : {"", "counts", "performance", "ablation"}) {
        BOOST_TEST_CONTEXT("lambda " << lambda << " section '" << section << "' only '" << only
                                     << "'") {
          const auto part = study::select_part(
              plan, section.empty() ? std::vector<std::string>{} : std::vector{section}, only);
          study::UnitFilter filter;
          if (!section.empty()) filter.section = section;
          if (only == "counts") filter.only = study::StudyKind::Counts;
          if (only == "performance") filter.only = study::StudyKind::Performance;
          const auto units =
              only == "ablation" ? std::vector<study::Unit>{} : study::plan_units(suite, filter);
          const auto tables = only.empty() || only == "ablation"
                                  ? study::ablation::plan_ablation_units(suite, filter.section)
                                  : std::vector<study::ablation::AblationUnit>{};
          BOOST_TEST(keys(part.units) == keys(units), boost::test_tools::per_element());
          BOOST_TEST(keys(part.tables) == keys(tables), boost::test_tools::per_element());
          BOOST_TEST(part.suite.sections.size() == (section.empty() ? 2u : 1u));
        }
      }
  }
}

BOOST_AUTO_TEST_CASE(performance_keeps_the_sweep_units_its_curves_come_from) {
  const auto plan = study::plan_suites({two_sections(1.0)}).at(0);
  const auto part = study::select_part(plan, {"a"}, "performance");
  // 2 levels x (1 performance agent + 2 counts agents' lambda = 1.0 sweep unit).
  BOOST_TEST(part.units.size() == 6u);
  int sweep = 0;
  for (const auto& u : part.units) sweep += u.study == study::StudyKind::Counts;
  BOOST_TEST(sweep == 4);
}

BOOST_AUTO_TEST_SUITE_END()
