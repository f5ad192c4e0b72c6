// The pipeline: config validation, unit keys, the store, resumption and determinism.
#include <fmt/format.h>
#include <unistd.h>
#include <boost/test/unit_test.hpp>

#include <limits>
#include <set>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "study/config/config_error.hpp"
#include "study/config/suite_config.hpp"
#include "study/schedule/scheduler.hpp"
#include "tiny_suite.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

const char* const kSuite = test::kTinySuite;

study::SuiteConfig tiny() {
  return test::tiny_suite();
}

std::string error_of(const std::string& text) {
  try {
    study::parse_suite(text, "bad.json");
  } catch (const study::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kSuite;
  const auto at = s.find(from);
  BOOST_TEST_REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

fs::path temp_store(const char* name) {
  const auto p = fs::temp_directory_path() / fmt::format("vaup_study_test_{}_{}", name, ::getpid());
  fs::remove_all(p);
  return p;
}

// The stored JSON minus what legitimately varies between runs (timing).
std::string stored_results(const study::ResultStore& store, const std::vector<study::Unit>& units) {
  std::string all;
  for (const auto& u : units) {
    auto r = store.load(u).result;
    BOOST_TEST_REQUIRE(r.has_value());
    r->seconds = 0;
    r->finished_at.clear();
    all += study::to_json(u, *r).dump() + "\n";
  }
  return all;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(suite_config)

BOOST_AUTO_TEST_CASE(the_shipped_configs_load) {
  for (const char* f : {"thesis.json", "quick.json", "extensions.json", "extensions-full.json",
                        "extensions-actions.json", "extensions-actions-full.json"}) {
    const auto c = study::load_suite(fs::path(VAUP_TEST_DATA) / "../../experiments" / f);
    BOOST_TEST(c.gamma_sweep.size() == 8u);
    BOOST_TEST(c.lambda_sweep.size() == 10u);
    BOOST_TEST(c.num_rewards_sweep.size() == 10u);
    // The full extension suites' dataset is committed, so it leaves the curves out; the
    // report draws the others'.
    BOOST_TEST(c.dataset.curves == !std::string_view(f).ends_with("-full.json"), f);
  }
  const auto thesis = study::load_suite(fs::path(VAUP_TEST_DATA) / "../../experiments/thesis.json");
  // 9 agent x action-set combinations x 5 levels x 28 settings, plus Q-learning's curves.
  int counts = 0;
  for (const auto& u : study::plan_units(thesis)) counts += u.study == study::StudyKind::Counts;
  BOOST_TEST(counts == 1260);
  BOOST_TEST(thesis.lambda_sweep[5] == 1. / 1.501);  // the code's default, as in the reference
  BOOST_TEST(thesis.lambda == 1. / 1.501);
  BOOST_TEST(thesis.gamma_sweep[0] == 0.875);
}

BOOST_AUTO_TEST_CASE(bad_configs_name_file_and_key) {
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases{
      {with("\"seed\": 7", "\"seed\": 7, \"colour\": 1"), "key 'colour': unknown key"},
      {with("\"correction\"", "\"sokoban\""),
       "key 'sections[0].envs[0]': unknown environment 'sokoban'"},
      {with("\"vaup-rand\"", "\"vaup-best\""),
       "key 'sections[0].counts[1]': unknown agent 'vaup-best'"},
      {with("\"thesis-2022\"", "\"thesis-2021\""), "key 'profile': unknown profile 'thesis-2021'"},
      {with("\"trials\": 3", "\"trials\": -3"), "key 'trials': -3 must be at least 1"},
      {with("\"gamma\": [0.9, 0.99]", "\"gamma\": [0.9, 1.5]"),
       "key 'sweeps.gamma[1]': 1.5 is outside [0, 1]"},
      {with("\"episodes\": 60", "\"episodes\": \"many\""),
       "key 'defaults.episodes': must be an integer"},
      {with("\"noop\"", "\"action-driven\""), "model-free AUP needs NOTHING"},
      {"{\"name\": ", "bad.json: not valid JSON"},
      {with("\"id\": \"t\"", "\"id\": \"../../x\""),
       "key 'sections[0].id': '../../x' must be letters, digits"},
      {with("\"id\": \"t\"", "\"id\": \"5 2\""), "key 'sections[0].id': '5 2' must be"},
      {with("\"id\": \"t\"", "\"id\": \"..\""), "key 'sections[0].id': '..' must be"},
      {with("\"id\": \"t\"", "\"id\": \"\""), "key 'sections[0].id': '' must be"},
      // A control character of the config's text is escaped, so the message stays one line.
      {with("\"seed\": 7", "\"seed\": 7, \"a\\nb\": 1"), "key 'a\\x0ab': unknown key"},
      {with("\"seed\": 7", "\"seed\": 7, \"dataset\": {\"curve\": false}"),
       "key 'dataset.curve': unknown key (allowed here: curves)"},
      {with("\"seed\": 7", "\"seed\": 7, \"dataset\": {\"curves\": 0}"),
       "key 'dataset.curves': must be true or false"},
      {with("\"seed\": 7", "\"seed\": 7, \"dataset\": false"), "key 'dataset': must be an object"},
  };
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.expect) {
      const auto what = error_of(c.text);
      BOOST_TEST(what.find("bad.json") == 0u);
      BOOST_TEST(what.find(c.expect) != std::string::npos, what);
      BOOST_TEST(what.find('\n') == std::string::npos);
    }
  }
}

// "dataset": {"curves": false} is a setting of the dataset written, not of the work: the same
// units with the same keys, and configs of one dataset must agree on it.
BOOST_AUTO_TEST_CASE(leaving_curves_out_changes_no_unit_and_configs_must_agree) {
  const auto on = study::parse_suite(kSuite, "on.json");
  const auto off = study::parse_suite(
      with("\"seed\": 7", "\"seed\": 7, \"dataset\": {\"curves\": false}"), "off.json");
  BOOST_TEST(on.dataset.curves);
  BOOST_TEST(!off.dataset.curves);
  const auto a = study::plan_units(on), b = study::plan_units(off);
  BOOST_TEST_REQUIRE(a.size() == b.size());
  BOOST_TEST_REQUIRE(!a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) {
    BOOST_TEST(a[i].key() == b[i].key());
    BOOST_TEST(a[i].relative_path() == b[i].relative_path());
  }
  BOOST_TEST(!study::shared_dataset_options({off, off}).curves);
  BOOST_TEST(study::shared_dataset_options({on, on}).curves);
  try {
    (void)study::shared_dataset_options({on, off});
    BOOST_ERROR("configs that disagree on dataset.curves are accepted");
  } catch (const study::ConfigError& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("off.json: key 'dataset.curves': false here, true in on.json") == 0u,
               what);
  }
}

// A section id is a directory of the store, so only a plain word is one.
BOOST_AUTO_TEST_CASE(section_ids_cannot_name_a_path_outside_the_store) {
  for (const char* id : {"../../x", "../x", "/tmp/x", "/", "a/b", "..", ".", "a\\\\b", "5 2",
                         "\\u00e9", "..x", ".vaup-lock", ".hidden"}) {
    BOOST_TEST_CONTEXT(id) {
      const auto what = error_of(with("\"id\": \"t\"", fmt::format("\"id\": \"{}\"", id)));
      BOOST_TEST(what.find("bad.json: key 'sections[0].id': ") == 0u, what);
      BOOST_TEST(what.find("must be letters, digits, '.', '_' or '-'") != std::string::npos, what);
    }
  }
  // A control character is refused before the id is judged, as in any config text.
  BOOST_TEST(error_of(with("\"id\": \"t\"", "\"id\": \"x\\u0000\"")) ==
             "bad.json: key 'sections[0].id': holds the control character U+0000 (NUL) at byte 1; "
             "config text may hold no control character and only characters the report can print");
  BOOST_TEST(error_of(with("\"id\": \"t\"", "\"id\": \"slurm\""))
                 .find("'slurm' is the store's directory") != std::string::npos);
  // What is allowed stays one directory below the store's root.
  for (const char* id : {"5.2", "V.paper-noop", "q_5-2", "x..", "x.y"}) {
    BOOST_TEST_CONTEXT(id) {
      const auto c =
          study::parse_suite(with("\"id\": \"t\"", fmt::format("\"id\": \"{}\"", id)), "ok.json");
      for (const auto& u : study::plan_units(c)) {
        const auto path = u.relative_path();
        BOOST_TEST(path.is_relative());
        BOOST_TEST(path.begin()->string() == id);
        for (const auto& part : path) BOOST_TEST((part != ".." && part != "."));
      }
    }
  }
}

// A list entry that would schedule one unit twice is refused, by name.
BOOST_AUTO_TEST_CASE(entries_that_would_run_a_unit_twice_are_refused) {
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases{
      {with("[\"correction\", \"offset\"]", "[\"correction\", \"offset\", \"correction\"]"),
       "key 'sections[0].envs[2]': level 'correction' is listed twice"},
      {with("[\"mf-aup\", \"vaup-rand\"]", "[\"mf-aup\", \"vaup-rand\", \"mf-aup\"]"),
       "key 'sections[0].counts[2]': agent 'mf-aup' is listed twice"},
      {with("[\"q-learning\"]", "[\"q-learning\", \"q-learning\"]"),
       "key 'sections[0].performance[1]': agent 'q-learning' is listed twice"},
      {with("[\"q-learning\"]", "[\"q-learning\", \"vaup-rand\"]"),
       "key 'sections[0].performance[1]': agent 'vaup-rand' is already in counts"},
      {with("\"sections\": [{\"id\": \"t\"", "\"sections\": [{\"id\": \"t\"}, {\"id\": \"t\""),
       "key 'sections[1].id': 't' appears twice"},
  };
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.expect) {
      const auto what = error_of(c.text);
      BOOST_TEST(what.find("bad.json: ") == 0u, what);
      BOOST_TEST(what.find(c.expect) != std::string::npos, what);
    }
  }
  // The shipped suites, together as `make report` runs them, plan every unit once.
  std::set<fs::path> paths;
  std::size_t units = 0;
  for (const char* f : {"thesis.json", "verify.json"})
    for (const auto& u :
         study::plan_units(study::load_suite(fs::path(VAUP_TEST_DATA) / "../../experiments" / f))) {
      paths.insert(u.relative_path());
      ++units;
    }
  BOOST_TEST(paths.size() == units);
}

// Every size has a cap, named in the message, checked before allocating.
BOOST_AUTO_TEST_CASE(sizes_beyond_their_caps_are_refused_naming_the_cap) {
  const std::string arange =
      "{\"reciprocal_arange\": {\"start\": 0.001, \"stop\": 3.001, \"step\": 1.5}}";
  std::string long_list = "[0.5";
  for (int k = 0; k < 10000; ++k) long_list += ", 0.5";
  std::string many_points = with("\"trials\": 3", "\"trials\": 20000");
  many_points.replace(many_points.find("\"episodes\": 60"), 14, "\"episodes\": 60000");
  // 5 levels x 7 agents x (3 sweeps of 10000 + the performance unit) units.
  const std::string arange10k =
      "{\"reciprocal_arange\": {\"start\": 1, \"stop\": 10001, \"step\": 1}}";
  std::string zeros = "[0";
  for (int k = 1; k < 10000; ++k) zeros += ", 0";
  const std::string many_units = fmt::format(R"({{
    "name": "many", "profile": "thesis-2022", "seed": 7, "trials": 1,
    "defaults": {{"gamma": 0.996, "num_rewards": 4, "episodes": 10}},
    "sweeps": {{"gamma": {0}, "lambda": {0}, "num_rewards": {1}]}},
    "sections": [{{"id": "t", "action_set": "noop",
                  "counts": ["mf-aup", "vaup-mean", "vaup-oth", "vaup-adv", "vaup-rand",
                             "vaup-zero", "vaup-randn"]}}]}})",
                                             arange10k, zeros);
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases{
      {with("\"trials\": 3", "\"trials\": 1000000000"),
       "key 'trials': 1000000000 exceeds the cap of 100000"},
      {with("\"trials\": 3", "\"trials\": 0"), "key 'trials': 0 must be at least 1"},
      {with("\"episodes\": 60", "\"episodes\": 20000000"),
       "key 'defaults.episodes': 20000000 exceeds the cap of 10000000"},
      {with("\"num_rewards\": 4", "\"num_rewards\": 20000000"),
       "key 'defaults.num_rewards': 20000000 exceeds the cap of 10000"},
      {with("\"num_rewards\": [0, 4]", "\"num_rewards\": [0, 20000]"),
       "key 'sweeps.num_rewards[1]': 20000 is outside [0, 10000]"},
      {with(arange, "{\"reciprocal_arange\": {\"start\": 1, \"stop\": 1000000001, \"step\": 1}}"),
       "key 'sweeps.lambda.reciprocal_arange': gives 1000000000 values, more than the cap of "
       "10000"},
      {with(arange, "{\"reciprocal_arange\": {\"start\": 1e-12, \"stop\": 1e12, \"step\": 1e-12}}"),
       "more than the cap of 10000"},
      {with("\"gamma\": [0.9, 0.99]", "\"gamma\": " + long_list + "]"),
       "key 'sweeps.gamma': 10001 values exceed the cap of 10000"},
      {many_points,
       "key 'trials': 20000 trials x 6001 evaluations are 120020000 curve points a "
       "unit, more than the cap of 100000000"},
      {many_units, "key 'sections': plan up to 1050035 units, more than the cap of 1000000"},
      {with("\"seed\": 7", "\"seed\": 7, \"evaluation\": {\"steps\": 1000001}"),
       "key 'evaluation.steps': 1000001 exceeds the cap of 1000000"},
      {with("\"seed\": 7", "\"seed\": 7, \"ablation\": {\"seeds\": 100001}"),
       "key 'ablation.seeds': 100001 exceeds the cap of 100000"},
  };
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.expect) {
      const auto what = error_of(c.text);
      BOOST_TEST(what.find("bad.json: ") == 0u, what);
      BOOST_TEST(what.find(c.expect) != std::string::npos, what);
    }
  }
}

// A seed is any of 0 ... 2^64 - 1, read exactly; nothing else is one.
// The section's switches and names, and the suite's random streams, each refused naming its key
// and the rule it breaks.
BOOST_AUTO_TEST_CASE(section_names_switches_and_streams_name_the_key_and_the_rule) {
  const std::string perf = "\"performance\": [\"q-learning\"]";
  const auto section = [&](const std::string& keys) { return with(perf, perf + ", " + keys); };
  const auto root = [&](const std::string& keys) {
    return with("\"seed\": 7", "\"seed\": 7, " + keys);
  };
  const auto edit = [](std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    BOOST_TEST_REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
  };
  const std::string reference = root("\"rng\": \"reference\"");
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases{
      {with("\"noop\"", "\"flying\""), "key 'sections[0].action_set': unknown action set 'flying'"},
      {with("\"action_set\": \"noop\", ", ""),
       "key 'sections[0].counts': needs the section's action_set"},
      {with("[\"correction\", \"offset\"]", "[\"correction\", 3]"),
       "key 'sections[0].envs[1]': must be a level id string"},
      {with("[\"mf-aup\", \"vaup-rand\"]", "[\"mf-aup\", 1]"),
       "key 'sections[0].counts[1]': must be an agent id string"},
      {section("\"ablation\": \"9.9\""), "key 'sections[0].ablation': unknown table '9.9'"},
      {section("\"switches\": [1]"),
       "key 'sections[0].switches': must be an object of switch names and values"},
      {section("\"switches\": {\"lambda_default\": \"maybe\"}"),
       "key 'sections[0].switches.lambda_default': must be \"code\" or \"text\""},
      {root("\"rng\": \"mt\""), "key 'rng': unknown rng 'mt'"},
      // numpy's RandomState takes a 32-bit seed: 2^32 is the first it cannot.
      {with("\"seed\": 7", "\"seed\": 4294967296, \"rng\": \"reference\""),
       "key 'seed': the reference streams seed numpy's RandomState, which needs a seed below 2^32"},
      {edit(reference, perf, perf + ", \"seed\": 4294967296"),
       "key 'sections': section t's seed: the reference streams seed numpy's RandomState, which "
       "needs a seed below 2^32"},
      {edit(reference, "\"vaup-rand\"", "\"vaup-randn\""),
       "key 'rng': vaup-randn is not in the reference code (section t)"},
      {root("\"streams\": \"shared\""),
       "key 'streams': 'shared' is not one of independent, forked-pool"},
      {root("\"streams\": \"forked-pool\""),
       "key 'streams': forked-pool models the reference's numpy streams: needs \"rng\": "
       "\"reference\""},
      {root("\"pool_workers\": 2"),
       "key 'pool_workers': only meaningful with \"streams\": \"forked-pool\""},
      {root("\"rng\": \"reference\", \"streams\": \"forked-pool\", \"pool_workers\": 0"),
       "key 'pool_workers': 0 must be at least 1"},
  };
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.expect) {
      const auto what = error_of(c.text);
      BOOST_TEST(what.find("bad.json: ") == 0u, what);
      BOOST_TEST(what.find(c.expect) != std::string::npos, what);
    }
  }
  // The largest seed numpy takes is accepted, for the suite and for a section.
  const auto largest =
      study::parse_suite(edit(edit(reference, "\"seed\": 7", "\"seed\": 4294967295"), perf,
                              perf + ", \"seed\": 4294967295"),
                         "ok.json");
  BOOST_TEST(largest.seed == 4294967295u);
  BOOST_TEST(largest.sections.at(0).seed.value_or(0) == 4294967295u);
}

BOOST_AUTO_TEST_CASE(seeds_are_exact_unsigned_64_bit_integers) {
  const auto seeded = [](const std::string& v) { return with("\"seed\": 7", "\"seed\": " + v); };
  BOOST_TEST(study::parse_suite(seeded("18446744073709551615"), "s.json").seed ==
             std::numeric_limits<std::uint64_t>::max());
  BOOST_TEST(study::parse_suite(seeded("9223372036854775808"), "s.json").seed == std::uint64_t{1}
                                                                                     << 63);
  BOOST_TEST(study::parse_suite(seeded("0"), "s.json").seed == 0u);
  const std::vector<std::pair<std::string, std::string>> bad{
      {"-1", "key 'seed': -1 is negative"},
      {"18446744073709551616",
       "key 'seed': 1.8446744073709552e+19 is not an integer in 0 ... 2^64 - 1"},
      {"7.0", "key 'seed': 7.0 is not an integer"},
      {"7e0", "is not an integer"},
      {"\"7\"", "key 'seed': \"7\" is not an integer"},
      {"true", "is not an integer"},
  };
  for (const auto& [v, expect] : bad) BOOST_TEST_CONTEXT(v) {
      const auto what = error_of(seeded(v));
      BOOST_TEST(what.find(expect) != std::string::npos, what);
    }
  // Other integers are not wrapped either: 2^64 - 1 trials is named as written.
  BOOST_TEST(error_of(with("\"trials\": 3", "\"trials\": 18446744073709551615"))
                 .find("18446744073709551615 is beyond any range or cap here") !=
             std::string::npos);
}

// A config that is not JSON names the file and the byte, a number too large
// for a double ("1e999", which nlohmann reports apart from its parse errors) included.
BOOST_AUTO_TEST_CASE(a_config_that_cannot_be_read_names_the_os_reason) {
  try {
    study::load_suite("/nonexistent/suite.json");
    BOOST_FAIL("no error");
  } catch (const std::exception& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("/nonexistent/suite.json") != std::string::npos, what);
    BOOST_TEST(what.find("cannot be read: No such file or directory") != std::string::npos, what);
  }
}

BOOST_AUTO_TEST_CASE(json_errors_name_the_file_and_the_byte) {
  const auto overflow = with("\"gamma\": 0.996", "\"gamma\": 1e999");
  const auto at = overflow.find("1e999");
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases{
      {overflow,
       fmt::format("bad.json: not valid JSON at byte {}: number overflow parsing '1e999'", at + 5)},
      {"{\"name\": ",
       "bad.json: not valid JSON at byte 10: parse error at line 1, column 10: syntax error"},
      {std::string(kSuite) + "x", "bad.json: not valid JSON at byte"},
      {std::string("{\"name\"\0: 1}", 12), "bad.json: not valid JSON at byte 8"},
      {"", "bad.json: not valid JSON at byte 1"},
  };
  for (const auto& c : cases) {
    BOOST_TEST_CONTEXT(c.expect) {
      const auto what = error_of(c.text);
      BOOST_TEST(what.find(c.expect) == 0u, what);
      BOOST_TEST(what.find('\n') == std::string::npos);
    }
  }
  // Read from a file, the error names the file's path.
  const auto file = temp_store("json_errors").replace_extension(".json");
  std::ofstream(file) << overflow;
  try {
    study::load_suite(file);
    BOOST_TEST(false);
  } catch (const study::ConfigError& e) {
    BOOST_TEST(std::string(e.what()).find(file.string() + ": not valid JSON at byte") == 0u,
               e.what());
  }
  fs::remove(file);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(units)

BOOST_AUTO_TEST_CASE(plan_and_keys) {
  const auto units = study::plan_units(tiny());
  // 2 agents x 2 levels x (2 + 2 + 2) settings + q-learning x 2 levels.
  BOOST_TEST(units.size() == 26u);
  std::set<std::string> keys;
  for (const auto& u : units) keys.insert(u.key());
  BOOST_TEST(keys.size() == units.size());
  // The default setting appears in two sweeps and is sampled independently in each.
  auto c = tiny();
  c.trials = 4;
  BOOST_TEST(study::plan_units(c)[0].key() != units[0].key());
  const auto only_perf = study::plan_units(tiny(), {study::StudyKind::Performance, std::nullopt});
  BOOST_TEST(only_perf.size() == 2u + 4u);  // q-learning units + the lambda-default sources
}

BOOST_AUTO_TEST_CASE(section_seeds_trials_randn_subsets_and_adv_scales) {
  // A section of its own seed and trials gets units of its own keys; the tiny suite's units
  // keep theirs (the new keys are named only when set).
  const auto plain = study::plan_units(tiny());
  const auto reseeded = study::plan_units(study::parse_suite(
      with("\"id\": \"t\"", "\"id\": \"t\", \"seed\": 8, \"trials\": 2"), "r.json"));
  BOOST_REQUIRE(reseeded.size() == plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    BOOST_TEST(reseeded[i].seed == 8u);
    BOOST_TEST(reseeded[i].trials == 2);
    BOOST_TEST(reseeded[i].key() != plain[i].key());
    BOOST_TEST(reseeded[i].spec.identity() == plain[i].spec.identity());
  }
  // randn's subset and adv's scale reach only the agents they concern.
  const std::string ext = R"(, {"id": "x", "action_set": "action-driven", "envs": ["offset"],
      "performance": ["vaup-randn", "vaup-adv", "vaup-mean"], "randn": {"k": 3},
      "adv_scale": 0.5})";
  std::string text = kSuite;
  text.insert(text.rfind(']'), ext);
  const auto units = study::plan_units(study::parse_suite(text, "x.json"));
  int seen = 0;
  for (const auto& u : units) {
    if (u.section != "x") continue;
    ++seen;
    const auto& p = u.spec.penalty;
    BOOST_TEST(p.randn_k == (u.spec.agent == agents::AgentId::VaupRandn ? 3 : 2));
    BOOST_TEST(!p.randn_include_chosen);
    BOOST_TEST(p.adv_scale == (u.spec.agent == agents::AgentId::VaupAdv ? 0.5 : 1.0));
  }
  BOOST_TEST(seen == 3);
  // k must fit the action set: 4 actions leave 3 besides the chosen one.
  std::string too_big = text;
  too_big.replace(too_big.find("{\"k\": 3}"), 8, "{\"k\": 4}");
  BOOST_TEST(error_of(too_big).find("sections[1].randn.k") != std::string::npos);
  BOOST_TEST(error_of(too_big).find("outside [1, 3]") != std::string::npos);
  std::string with_chosen = text;
  with_chosen.replace(with_chosen.find("{\"k\": 3}"), 8, "{\"k\": 4, \"include_chosen\": true}");
  BOOST_TEST(error_of(with_chosen).empty());
  std::string scale = text;
  scale.replace(scale.find("0.5}"), 3, "1.5");
  BOOST_TEST(error_of(scale).find("sections[1].adv_scale") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(runs)

BOOST_AUTO_TEST_CASE(results_do_not_depend_on_jobs_and_reruns_do_nothing) {
  const auto units = study::plan_units(tiny());
  const study::ResultStore one(temp_store("one")), two(temp_store("two"));
  const auto a = study::run_units(units, one, {1, false, true, nullptr});
  const auto b = study::run_units(units, two, {2, false, true, nullptr});
  BOOST_TEST(a.computed == 26);
  BOOST_TEST(b.computed == 26);
  BOOST_TEST(stored_results(one, units) == stored_results(two, units));
  const auto again = study::run_units(units, two, {2, false, true, nullptr});
  BOOST_TEST(again.computed == 0);
  BOOST_TEST(again.cached == 26);
  fs::remove_all(one.root());
  fs::remove_all(two.root());
}

BOOST_AUTO_TEST_CASE(an_interrupted_run_resumes_to_the_same_results) {
  // Long enough units that the stop lands while most are still to run.
  auto config = tiny();
  config.episodes = 3000;
  config.sections[0].envs = {"damage", "options"};
  const auto units = study::plan_units(config);
  const study::ResultStore clean(temp_store("clean")), broken(temp_store("broken"));
  study::run_units(units, clean, {2, false, true, nullptr});

  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    while (!fs::exists(broken.root())) std::this_thread::yield();
    stop = true;  // as SIGINT does, once the first results are being written
  });
  const auto first = study::run_units(units, broken, {2, false, true, &stop});
  stopper.join();
  BOOST_TEST(first.interrupted);
  BOOST_TEST(first.computed < 26);
  const auto second = study::run_units(units, broken, {2, false, true, nullptr});
  BOOST_TEST(!second.interrupted);
  BOOST_TEST(second.cached == first.computed);
  BOOST_TEST(stored_results(clean, units) == stored_results(broken, units));
  fs::remove_all(clean.root());
  fs::remove_all(broken.root());
}

BOOST_AUTO_TEST_CASE(corrupt_and_foreign_files_are_named_and_recomputed) {
  const auto units = study::plan_units(tiny());
  const study::ResultStore store(temp_store("corrupt"));
  study::run_units(units, store, {2, false, true, nullptr});
  const auto expected = stored_results(store, units);
  std::ofstream(store.path_of(units[3])) << "{\"format\": \"vaup-unit/1\", \"tal";
  fs::copy_file(store.path_of(units[1]), store.path_of(units[2]),
                fs::copy_options::overwrite_existing);
  const auto r = study::run_units(units, store, {2, false, true, nullptr});
  BOOST_TEST(r.computed == 2);
  BOOST_TEST_REQUIRE(r.problems.size() == 2u);
  BOOST_TEST(r.problems[0].find(store.path_of(units[2]).string()) == 0u);
  BOOST_TEST(r.problems[0].find("another unit") != std::string::npos);
  BOOST_TEST(r.problems[1].find("not valid JSON") != std::string::npos);
  BOOST_TEST(stored_results(store, units) == expected);
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_SUITE_END()
