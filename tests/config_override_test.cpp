// `--set key=value` (study/config/config_override.hpp): the path syntax, JSON values and bare
// words, errors that name the key, and identities exactly those of the edited file.
#include <boost/test/unit_test.hpp>
#include <functional>
#include <string>

#include "study/config/config_error.hpp"
#include "study/config/config_override.hpp"
#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"
#include "tiny_suite.hpp"

namespace study = vaup::study;
using nlohmann::json;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> keys(const study::SuiteConfig& c) {
  std::vector<std::string> out;
  for (const auto& u : study::plan_units(c)) out.push_back(u.key());
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  BOOST_TEST_REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(config_override)

BOOST_AUTO_TEST_CASE(values_are_json_or_a_bare_word) {
  BOOST_TEST(study::parse_override("trials=10").value == json(10));
  BOOST_TEST(study::parse_override("defaults.gamma=0.9").value == json(0.9));
  BOOST_TEST(study::parse_override("sections[0].envs=[\"options\"]").value ==
             json::array({"options"}));
  BOOST_TEST(study::parse_override("profile=paper-2023").value == json("paper-2023"));
  BOOST_TEST(study::parse_override("title=\"a b\"").value == json("a b"));
  BOOST_TEST(study::parse_override("flag=true").value == json(true));
  BOOST_TEST(study::parse_override("name=").value == json(""));
  BOOST_TEST(study::parse_override("profile=paper-2023").text() == "profile=\"paper-2023\"");
  // What provenance records reads back as the same override.
  const auto o = study::parse_override("sections[t].envs=[\"options\", \"offset\"]");
  BOOST_TEST((study::parse_override(o.text()) == o));
}

BOOST_AUTO_TEST_CASE(bad_arguments_name_themselves_and_the_reason) {
  for (const auto& [arg, why] :
       std::vector<std::pair<std::string, std::string>>{{"trials", "expected key=value"},
                                                        {"=3", "the key is empty"},
                                                        {"a..b=1", "empty part"},
                                                        {"a.=1", "the key ends with '.'"},
                                                        {"sections[0=1", "'[' without ']'"},
                                                        {"envs=[\"options\"", "not valid JSON"}}) {
    const auto m = message_of([&] { study::parse_override(arg); });
    BOOST_TEST_INFO(arg);
    BOOST_TEST(m.find("--set " + arg) != std::string::npos, m);
    BOOST_TEST(m.find(why) != std::string::npos, m);
  }
}

BOOST_AUTO_TEST_CASE(paths_follow_keys_indices_and_section_ids) {
  json doc = json::parse(vaup::test::kTinySuite);
  study::apply_overrides(
      doc, study::parse_overrides({"trials=5", "sections.0.envs=[\"options\"]",
                                   "sections[t].title=T", "exploration.exploit_after=0.5"}));
  BOOST_TEST(doc.at("trials") == json(5));
  BOOST_TEST(doc.at("sections").at(0).at("envs") == json::array({"options"}));
  BOOST_TEST(doc.at("sections").at(0).at("title") == json("T"));
  BOOST_TEST(doc.at("exploration").at("exploit_after") == json(0.5));  // created on the way
  for (const auto& [arg, why] : std::vector<std::pair<std::string, std::string>>{
           {"sections[3].envs=[]", "'sections' has 1 element(s), no [3]"},
           {"sections[x].envs=[]", "'sections' has no element with id 'x'"},
           {"sections.envs=[]", "'sections' is an array"},
           {"trials.x=1", "'trials' is a number"},
           {"sweeps[0]=1", "'sweeps' is an object"}}) {
    json d = json::parse(vaup::test::kTinySuite);
    const auto m = message_of([&] { study::apply_overrides(d, {study::parse_override(arg)}); });
    BOOST_TEST_INFO(arg);
    BOOST_TEST(m.find(why) != std::string::npos, m);
  }
}

BOOST_AUTO_TEST_CASE(an_override_gives_the_units_of_the_edited_file) {
  const std::string text = vaup::test::kTinySuite;
  const auto edited = study::parse_suite(replaced(replaced(text, "\"trials\": 3", "\"trials\": 2"),
                                                  "\"episodes\": 60", "\"episodes\": 50"),
                                         "tiny.json");
  const auto set = study::parse_suite(text, "tiny.json",
                                      study::parse_overrides({"trials=2", "defaults.episodes=50"}));
  BOOST_TEST(keys(set) == keys(edited));
  BOOST_TEST((keys(set) != keys(study::parse_suite(text, "tiny.json"))));
  BOOST_TEST(set.overrides.size() == 2u);
  BOOST_TEST(study::parse_suite(text, "tiny.json").overrides.empty());
  const auto one_level = study::parse_suite(
      text, "tiny.json", study::parse_overrides({"sections[t].envs=[\"offset\"]"}));
  BOOST_TEST(study::plan_units(one_level).size() * 2 ==
             study::plan_units(study::parse_suite(text, "tiny.json")).size());
}

BOOST_AUTO_TEST_CASE(a_value_the_config_refuses_names_the_key_and_the_override) {
  const std::string text = vaup::test::kTinySuite;
  const auto m = message_of([&] {
    study::parse_suite(text, "tiny.json", study::parse_overrides({"defaults.trials=10"}));
  });
  BOOST_TEST(m.find("tiny.json: key 'defaults.trials': unknown key") != std::string::npos, m);
  BOOST_TEST(m.find("(with --set defaults.trials=10)") != std::string::npos, m);
  const auto range = message_of(
      [&] { study::parse_suite(text, "tiny.json", study::parse_overrides({"defaults.gamma=2"})); });
  BOOST_TEST(range.find("key 'defaults.gamma': 2 is outside [0, 1]") != std::string::npos, range);
  const auto path = message_of([&] {
    study::parse_suite(text, "tiny.json", study::parse_overrides({"sections[9].envs=[]"}));
  });
  BOOST_TEST(path.find("tiny.json: --set sections[9].envs=[]: 'sections' has 1 element(s)") !=
                 std::string::npos,
             path);
}

BOOST_AUTO_TEST_SUITE_END()
