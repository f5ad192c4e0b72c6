// Stored ablation tables and the code fingerprint: a table of other code is recomputed.
#include <fmt/format.h>
#include <unistd.h>
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>

#include "study/ablation/ablation_unit.hpp"
#include "study/code_fingerprint.hpp"

using namespace vaup;
namespace fs = std::filesystem;

BOOST_AUTO_TEST_SUITE(ablation_store)

BOOST_AUTO_TEST_CASE(a_table_of_other_code_or_of_none_is_stale) {
  const auto root = fs::temp_directory_path() / fmt::format("vaup_ablation_store_{}", ::getpid());
  fs::remove_all(root);
  const study::ResultStore store(root);
  const study::ablation::AblationUnit unit{"s", "5.2", agents::Profile::Thesis2022, 7, 1, 60};
  const nlohmann::json table{{"agents", {"a"}}, {"envs", {"e"}}, {"cells", {{{"x", 1}}}}};
  study::ablation::save_ablation(store, unit, table);
  const auto path = root / unit.relative_path();
  std::string problem;
  BOOST_TEST(study::ablation::load_ablation(store, unit, problem).has_value());
  BOOST_TEST(problem.empty());
  auto edit = [&](auto change) {
    std::ifstream in(path);
    auto j = nlohmann::json::parse(in);
    change(j);
    std::ofstream(path) << j.dump();
  };
  edit([](nlohmann::json& j) { j["code_fingerprint"] = "0123456789abcdef"; });
  BOOST_TEST(!study::ablation::load_ablation(store, unit, problem).has_value());
  BOOST_TEST(problem.find("stale: computed by other code (code fingerprint 0123456789abcdef") !=
                 std::string::npos,
             problem);
  edit([](nlohmann::json& j) { j.erase("code_fingerprint"); });
  problem.clear();
  BOOST_TEST(!study::ablation::load_ablation(store, unit, problem).has_value());
  BOOST_TEST(problem.find("code fingerprint none") != std::string::npos, problem);
  fs::remove_all(root);
}

BOOST_AUTO_TEST_SUITE_END()
