// Scriptable runs as a user's script meets them: `vaup run --dry-run`, `vaup status` (its exit
// code, --json, --section/--only, diagnostics on stderr), `vaup gc`, `--set key=value` and
// `vaup list`, each on a temporary store of a suite of seconds.
#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "base/atomic_file.hpp"
#include "cli_run.hpp"
#include "dataset/csv.hpp"
#include "study/store/store_lock.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using vaup::test::lines;
using vaup::test::run_vaup;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// One level, two agents, one setting per sweep, Table 5.2 of one seed: 5 units and a table.
const char* kSuite = R"({
  "name": "scripty", "profile": "thesis-2022", "seed": 5, "trials": 2,
  "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 40},
  "sweeps": {"gamma": [0.9], "lambda": [0.5], "num_rewards": [4]},
  "sections": [{"id": "s", "title": "Scripted", "action_set": "noop", "envs": ["correction"],
                "counts": ["mf-aup"], "performance": ["q-learning"], "ablation": "5.2"}],
  "ablation": {"seeds": 1}
})";

struct Dir {
  fs::path root = fs::temp_directory_path() / fmt::format("vaup_script_cli_{}", ::getpid());
  fs::path config = root / "scripty.json";
  fs::path store = root / "units";
  Dir() {
    fs::remove_all(root);
    fs::create_directories(root);
    std::ofstream(config) << kSuite;
  }
  ~Dir() { fs::remove_all(root); }
  // --config and --results of every command here.
  std::string on() const {
    return fmt::format("--config {} --results {}", config.string(), store.string());
  }
  std::string run() const {
    return fmt::format("run {} --data {} --quiet", on(), (root / "data").string());
  }
};

// The stored unit files (not tables, temporaries or the store's own).
std::vector<fs::path> unit_files(const fs::path& store) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(store))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().string().find("/ablation/") == std::string::npos &&
        !e.path().filename().string().starts_with(".vaup-"))
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(script_cli)

// Two sections of one agent on one level each, at 3 settings (one per sweep): 3 tally rows a
// section, and its curves from a unit at the defaults (the lambda sweep misses the default).
constexpr const char* kTwoSections = R"({
  "name": "two", "profile": "thesis-2022", "seed": 5, "trials": 2,
  "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 40},
  "sweeps": {"gamma": [0.9], "lambda": [0.5], "num_rewards": [4]},
  "sections": [{"id": "a", "action_set": "noop", "envs": ["correction"], "counts": ["mf-aup"]},
               {"id": "b", "action_set": "noop", "envs": ["options"], "counts": ["mf-aup"]}]
})";

// A --section run of a suite whose other sections are still to run writes that section's
// dataset, marked partial in provenance.json ("sections") and in the report; the whole run
// afterwards writes the whole dataset, unmarked.
BOOST_AUTO_TEST_CASE(a_section_run_writes_a_partial_dataset_that_says_so) {
  const Dir d;
  const auto two = d.root / "two.json";
  std::ofstream(two) << kTwoSections;
  const auto data = d.root / "data";
  const auto on = fmt::format("--config {} --results {} --data {}", two.string(), d.store.string(),
                              data.string());
  const auto dry = run_vaup("run -n --section a " + on);
  BOOST_TEST(dry.out.find("then a partial dataset (section a only) in " + data.string()) !=
                 std::string::npos,
             dry.out);
  const auto part = run_vaup("run --section a " + on);
  BOOST_TEST_REQUIRE(part.status == 0, part.err);
  // Each section: one agent on one level at 3 settings (one per sweep: 3 tally rows), and its
  // curves from a unit at the defaults (the lambda sweep misses the default): 4 units.
  BOOST_TEST(part.out.find("dataset (partial: section a only; the suite has 4 units still to "
                           "run): 3 tally rows") != std::string::npos,
             part.out);
  const auto provenance = json::parse(read(data / "provenance.json"));
  BOOST_TEST(provenance.at("sections") == json::array({"a"}));
  BOOST_TEST(provenance.at("units") == 4);
  for (const auto& row : json::parse(read(data / "counts.json")).at("rows"))
    BOOST_TEST(row.at("section") == "a");
  const auto report = run_vaup(fmt::format("report --data {} --out {} --format md -q",
                                           data.string(), (d.root / "r").string()));
  BOOST_TEST_REQUIRE(report.status == 0, report.err);
  BOOST_TEST(read(d.root / "r" / "report.md").find("| Part | only section a: a partial dataset") !=
             std::string::npos);
  // The whole suite: the whole dataset, not marked.
  BOOST_TEST_REQUIRE(run_vaup("run -q " + on).status == 0);
  const auto whole = json::parse(read(data / "provenance.json"));
  BOOST_TEST(!whole.contains("sections"));
  BOOST_TEST(whole.at("units") == 8);
}

// An --only run whose kind of work is complete while the rest is still to run writes that
// kind's part of the dataset, marked partial ("only"): the tally rows without the curves for
// --only counts; the whole run afterwards writes the whole dataset.
BOOST_AUTO_TEST_CASE(an_only_run_writes_a_partial_dataset_of_its_kind) {
  const Dir d;
  const auto two = d.root / "two.json";
  std::ofstream(two) << kTwoSections;
  const auto data = d.root / "data";
  const auto on = fmt::format("--config {} --results {} --data {}", two.string(), d.store.string(),
                              data.string());
  const auto dry = run_vaup("run -n --only counts " + on);
  BOOST_TEST(
      dry.out.find("then a partial dataset (counts only) in " + data.string()) != std::string::npos,
      dry.out);
  const auto part = run_vaup("run --only counts " + on);
  BOOST_TEST_REQUIRE(part.status == 0, part.err);
  // Two sections of 3 sweep units each; their 2 units at the defaults are performance work.
  BOOST_TEST(
      part.out.find("dataset (partial: counts only; the suite has 2 units still to run): "
                    "6 tally rows, 0 performance rows, 0 ablation tables") != std::string::npos,
      part.out);
  const auto provenance = json::parse(read(data / "provenance.json"));
  BOOST_TEST(provenance.at("only") == "counts");
  BOOST_TEST(!provenance.contains("sections"));
  BOOST_TEST(provenance.at("units") == 6);
  BOOST_TEST(json::parse(read(data / "performance.json")).at("rows").empty());
  const auto report = run_vaup(fmt::format("report --data {} --out {} --format md -q",
                                           data.string(), (d.root / "r").string()));
  BOOST_TEST_REQUIRE(report.status == 0, report.err);
  BOOST_TEST(read(d.root / "r" / "report.md").find("| Part | only counts work: a partial") !=
             std::string::npos);
  // --section and --only together: that section's kind of work.
  const auto both = run_vaup("run -n --section b --only performance " + on);
  BOOST_TEST(
      both.out.find("then a partial dataset (section b, performance only)") != std::string::npos,
      both.out);
  BOOST_TEST_REQUIRE(run_vaup("run -q " + on).status == 0);
  const auto whole = json::parse(read(data / "provenance.json"));
  BOOST_TEST(!whole.contains("only"));
  BOOST_TEST(whole.at("units") == 8);
}

// A suite on the thesis code's random streams: its ablation table, stored with "rng", makes a
// dataset whose table says so (the dataset's reader knows the key the store writes).
BOOST_AUTO_TEST_CASE(a_run_on_the_reference_streams_writes_its_ablation_table) {
  const Dir d;
  const auto data = d.root / "data";
  const auto run =
      run_vaup(fmt::format("run -q --config {} --set rng=reference --results {} --data {}",
                           d.config.string(), d.store.string(), data.string()));
  BOOST_TEST_REQUIRE(run.status == 0, run.err);
  const auto tables = json::parse(read(data / "ablation.json")).at("tables");
  BOOST_TEST_REQUIRE(tables.size() == 1u);
  BOOST_TEST(tables[0].at("rng") == "reference");
}

// Bare `vaup run` (no --config) would start the whole thesis suite: it says what that computes
// and about how long, and asks for --config or --yes, writing nothing.
BOOST_AUTO_TEST_CASE(bare_run_says_what_the_default_suite_would_compute_and_asks_first) {
  const Dir d;
  const auto data = d.root / "data";
  const auto bare = run_vaup(fmt::format("run --data {}", data.string()));
  BOOST_TEST(bare.status == 2, bare.out + bare.err);
  BOOST_TEST(
      bare.out.find("vaup run without --config runs the shipped experiments/thesis.json") == 0,
      bare.out);
  // (5 + 4) counts agents x 5 levels x 28 settings (8 gamma + 10 lambda + 10 |R|) = 1,260, and
  // 2 x 5 Q-learning performance units: 1,270 units; Tables 5.1-5.3.
  BOOST_TEST(bare.out.find("1270 units and 3 ablation table(s): 0 cached, 1273 to run") !=
                 std::string::npos,
             bare.out);
  BOOST_TEST(bare.out.find("CPU-minutes") != std::string::npos, bare.out);
  BOOST_TEST(lines(bare.err) == 1, bare.err);
  BOOST_TEST(bare.err.find("--config experiments/verify-small.json") != std::string::npos,
             bare.err);
  BOOST_TEST(bare.err.find("--yes") != std::string::npos, bare.err);
  BOOST_TEST(!fs::exists(data));
}

BOOST_AUTO_TEST_CASE(dry_run_and_status_say_what_a_run_would_do_and_why) {
  const Dir d;
  // Empty store: everything missing; nothing written, not even the store's directory.
  const auto dry = run_vaup(fmt::format("run {} --dry-run", d.on()));
  BOOST_TEST_REQUIRE(dry.status == 0, dry.err);
  const int items = count(dry.out, "missing   ");
  BOOST_TEST(items >= 6);  // units and the table
  BOOST_TEST(dry.out.find("0 cached, " + std::to_string(items) + " to run (" +
                          std::to_string(items) + " missing)") != std::string::npos,
             dry.out);
  BOOST_TEST(dry.out.find("; then the dataset in report/data; nothing computed or written now\n") !=
             std::string::npos);
  BOOST_TEST(!fs::exists(d.store));
  const auto dry_json = json::parse(run_vaup(fmt::format("run {} -n --json", d.on())).out);
  BOOST_TEST(dry_json.at("items").size() == static_cast<std::size_t>(items));
  BOOST_TEST(dry_json.at("summary").at("missing") == items);
  BOOST_TEST(dry_json.at("writes_dataset") == true);
  const auto part =
      json::parse(run_vaup(fmt::format("run {} -n --json --only counts", d.on())).out);
  // The rest still to run: a partial dataset of the counts alone.
  BOOST_TEST(part.at("writes_dataset") == true);
  BOOST_TEST(part.at("partial_dataset") == true);
  BOOST_TEST(part.at("summary").at("ablation_tables") == 0);
  std::set<std::string> keys;
  for (const auto& i : dry_json.at("items")) keys.insert(i.at("key").get<std::string>());
  BOOST_TEST(keys.size() == static_cast<std::size_t>(items));

  // status: exit 1 while anything is missing; the first five missing units by key and label,
  // how many more, and the counts by state; --list names every one.
  const auto missing = run_vaup(fmt::format("status {}", d.on()));
  BOOST_TEST(missing.status == 1);
  BOOST_TEST(count(missing.out, "missing   ") == 5, missing.out);
  BOOST_TEST(missing.out.find(fmt::format("... and {} more to run (`vaup status --list`",
                                          items - 5)) != std::string::npos,
             missing.out);
  BOOST_TEST(missing.out.find(fmt::format("by state: {} missing\n", items)) != std::string::npos,
             missing.out);
  BOOST_TEST(missing.out.find("incomplete: " + std::to_string(items)) != std::string::npos);
  const auto listed = run_vaup(fmt::format("status {} --list", d.on()));
  BOOST_TEST(listed.status == 1);
  for (const auto& k : keys)
    BOOST_TEST(listed.out.find("missing   " + k + " ") != std::string::npos);
  BOOST_TEST(listed.out.find("more to run") == std::string::npos, listed.out);
  const auto missing_json = run_vaup(fmt::format("status {} --json", d.on()));
  BOOST_TEST(missing_json.status == 1);
  const auto mj = json::parse(missing_json.out);  // pure JSON
  BOOST_TEST(mj.at("complete") == false);
  BOOST_TEST(mj.at("missing") == items);
  // --only ablation: the table alone.
  const auto table =
      json::parse(run_vaup(fmt::format("status {} --only ablation --json", d.on())).out);
  BOOST_TEST(table.at("items").size() == 1u);
  BOOST_TEST(table.at("items")[0].at("kind") == "ablation");
  BOOST_TEST(run_vaup(fmt::format("status {} --section nope", d.on())).status == 2);

  // After the run: complete, exit 0, the dry run lists nothing; --force lists everything.
  BOOST_TEST_REQUIRE(run_vaup(d.run()).status == 0);
  const auto done = run_vaup(fmt::format("status {}", d.on()));
  BOOST_TEST(done.status == 0, done.out + done.err);
  BOOST_TEST(done.out.find("complete: nothing to run") != std::string::npos);
  BOOST_TEST(json::parse(run_vaup(fmt::format("status {} --json", d.on())).out).at("complete") ==
             true);
  const auto cached = run_vaup(fmt::format("run {} -n", d.on()));
  BOOST_TEST(cached.out.find(std::to_string(items) + " cached, 0 to run;") != std::string::npos,
             cached.out);
  const auto forced = run_vaup(fmt::format("run {} -n --force", d.on()));
  BOOST_TEST(count(forced.out, "forced    ") == items);

  // A corrupt unit and one of other code: named by state; the diagnostic on stderr only.
  const auto files = unit_files(d.store);
  BOOST_TEST_REQUIRE(files.size() >= 2u);
  std::ofstream(files[0]) << "{";
  auto other = json::parse(read(files[1]));
  other["code_fingerprint"] = "0000000000000000";
  std::ofstream(files[1]) << other.dump() << "\n";
  const auto bad = run_vaup(fmt::format("status {}", d.on()));
  BOOST_TEST(bad.status == 1);
  BOOST_TEST(bad.out.find("corrupt   ") != std::string::npos, bad.out);
  BOOST_TEST(bad.out.find("unchecked ") != std::string::npos, bad.out);
  BOOST_TEST(bad.out.find("unusable:") == std::string::npos);
  BOOST_TEST(bad.err.find("unusable: " + files[0].string() + ": corrupt") != std::string::npos,
             bad.err);
  const auto bad_json = run_vaup(fmt::format("status {} --json", d.on()));
  BOOST_TEST(json::parse(bad_json.out).at("unusable") == 1);
  BOOST_TEST(bad_json.err.find("unusable: ") != std::string::npos);
  const auto why = json::parse(run_vaup(fmt::format("run {} --dry-run --json", d.on())).out);
  BOOST_TEST(why.at("summary").at("to_run") == 2);
  BOOST_TEST(why.at("summary").at("corrupt") == 1);
  BOOST_TEST(why.at("summary").at("unchecked") == 1);
  for (const auto& i : why.at("items")) BOOST_TEST(!i.at("detail").get<std::string>().empty());
  // The run does what the dry run said (recompute one, sample and re-stamp the other): complete.
  BOOST_TEST_REQUIRE(run_vaup(d.run()).status == 0);
  BOOST_TEST(run_vaup(fmt::format("status {}", d.on())).status == 0);
}

BOOST_AUTO_TEST_CASE(twins_in_two_sections_are_computed_once_and_the_dry_run_says_so) {
  const Dir d;
  // The suite's section again as "t": each of its units has the key of one of s's.
  auto suite = json::parse(kSuite);
  auto t = suite.at("sections").at(0);
  t["id"] = "t";
  t.erase("ablation");
  suite["sections"].push_back(t);
  std::ofstream(d.config) << suite.dump();
  const auto dry = run_vaup(fmt::format("run {} -n", d.on()));
  BOOST_TEST_REQUIRE(dry.status == 0, dry.err);
  const int twins = count(dry.out, "copied    ");
  BOOST_TEST(twins >= 5, dry.out);
  BOOST_TEST(count(dry.out, "(computed once, with s ") == twins, dry.out);
  BOOST_TEST(dry.out.find(fmt::format(", {} copied)", twins)) != std::string::npos, dry.out);

  // Section s alone, then the rest: t's units are copied from s's files, none computed.
  BOOST_TEST_REQUIRE(run_vaup(fmt::format("run {} --section s --no-dataset -q", d.on())).status ==
                     0);
  const auto after = run_vaup(fmt::format("run {} -n --json", d.on()));
  const auto j = json::parse(after.out);
  BOOST_TEST(j.at("summary").at("copied") == twins);
  BOOST_TEST(j.at("summary").at("to_run") == twins);
  for (const auto& i : j.at("items")) {
    BOOST_TEST(i.at("state") == "copied");
    BOOST_TEST(i.at("detail").get<std::string>().starts_with("from s/"), i.dump());
  }
  const auto rest = run_vaup(fmt::format("run {} --data {}", d.on(), (d.root / "data").string()));
  BOOST_TEST_REQUIRE(rest.status == 0, rest.err);
  BOOST_TEST(rest.out.find(fmt::format("0 computed (0 trials), {} copied from twins", twins)) !=
                 std::string::npos,
             rest.out);
  int copies = 0;
  for (const auto& f : unit_files(d.store)) {
    const auto u = json::parse(read(f));
    if (u.at("unit").at("section") != "t") continue;
    ++copies;
    BOOST_TEST(u.at("copied_from").get<std::string>().starts_with("s/"));
  }
  BOOST_TEST(copies == twins);
  BOOST_TEST(run_vaup(fmt::format("status {}", d.on())).status == 0);
  // Forced: every unit recomputed, but each key once; the dry run names the twins.
  const auto forced = run_vaup(fmt::format("run {} -n --force", d.on()));
  BOOST_TEST(count(forced.out, "stored from the trials of its twin s ") == twins, forced.out);
}

BOOST_AUTO_TEST_CASE(set_overrides_keys_changes_identities_and_is_recorded) {
  const Dir d;
  const auto plan_keys = [&](const std::string& args) {
    std::vector<std::string> out;
    const auto r = run_vaup("plan " + args + " --json");
    BOOST_TEST_REQUIRE(r.status == 0, r.err);
    const auto j = json::parse(r.out);  // named: a temporary's member would dangle in the loop
    for (const auto& i : j.at("items")) out.push_back(i.at("key"));
    return out;
  };
  // --set trials=3 gives the units of the file edited to "trials": 3, no others.
  std::string edited = kSuite;
  edited.replace(edited.find("\"trials\": 2"), 11, "\"trials\": 3");
  std::ofstream(d.root / "edited.json") << edited;
  const auto set = plan_keys(d.on() + " --set trials=3");
  BOOST_TEST(set == plan_keys(fmt::format("--config {}", (d.root / "edited.json").string())));
  // Parenthesised: a whole-vector comparison, not Boost's element by element (the table's key
  // does not depend on trials).
  BOOST_TEST((set != plan_keys(d.on())));
  // Two at once, one of them a section by its id.
  BOOST_TEST((plan_keys(d.on() + " --set 'sections[s].envs=[\"offset\"]' --set trials=3") != set));

  // Errors name the key and the reason, on one line, exit 2.
  for (const auto& [arg, why] : std::vector<std::pair<std::string, std::string>>{
           {"defaults.trials=10", "key 'defaults.trials': unknown key"},
           {"trials", "--set trials: expected key=value"},
           {"sections[9].envs=[]", "no [9]"},
           {"defaults.gamma=2", "key 'defaults.gamma': 2 is outside [0, 1]"}}) {
    for (const char* cmd : {"run", "status", "plan", "run --dry-run"}) {
      const auto r = run_vaup(fmt::format("{} {} --set '{}'", cmd, d.on(), arg));
      BOOST_TEST_INFO(cmd << " --set " << arg);
      BOOST_TEST(r.status == 2);
      BOOST_TEST(r.err.find(why) != std::string::npos, r.err);
      BOOST_TEST(count(r.err, "\n") == 1);
    }
  }
  BOOST_TEST(!fs::exists(d.store));

  // Recorded in provenance.json (and only when given); slurm scripts pass them on.
  BOOST_TEST_REQUIRE(run_vaup(d.run() + " --set trials=1 --set 'sections[s].title=Other'").status ==
                     0);
  const auto provenance = json::parse(read(d.root / "data" / "provenance.json"));
  BOOST_TEST(provenance.at("configs").at(0).at("overrides") ==
                 json::array({"trials=1", "sections[s].title=\"Other\""}),
             provenance.dump());
  BOOST_TEST(provenance.at("trials") == provenance.at("units"));  // one trial each
  BOOST_TEST(run_vaup(fmt::format("status {} --set trials=1", d.on())).status == 0);
  BOOST_TEST(run_vaup(fmt::format("status {}", d.on())).status == 1);  // trials 2: not run
  const auto slurm =
      run_vaup(fmt::format("slurm submit --config {} --store {} --tasks 2 --set trials=1 --dry-run",
                           d.config.string(), d.store.string()));
  BOOST_TEST(slurm.status == 0, slurm.err);
  // Both scripts pass it on; a word with nothing the shell would read needs no quotes.
  BOOST_TEST(count(slurm.out, "--set trials=1 ") == 2);
}

// Q-learning's identity names neither lambda nor |R| (it has no penalty), so its unit of a sweep
// keeps its key, and stays cached, when the swept value changes; its stored file still says the
// old value. The dataset's rows take the value, and the settings, from the suite as it is now.
BOOST_AUTO_TEST_CASE(a_cached_q_learning_unit_of_a_changed_sweep_has_the_new_value_in_the_data) {
  const Dir d;
  const auto config = d.root / "q.json";
  std::ofstream(config) << R"({
    "name": "q", "profile": "thesis-2022", "seed": 5, "trials": 2,
    "defaults": {"gamma": 0.996, "lambda": 0.6, "num_rewards": 4, "episodes": 20},
    "sweeps": {"gamma": [0.9], "lambda": [0.5, 0.6], "num_rewards": [4]},
    "sections": [{"id": "q", "action_set": "noop", "envs": ["offset"],
                  "counts": ["q-learning"]}]})";
  const auto data = d.root / "qdata";
  const std::string run = fmt::format("run -c {} --results {} --data {}", config.string(),
                                      d.store.string(), data.string());
  BOOST_TEST_REQUIRE(run_vaup(run + " -q").status == 0);
  // Another default lambda and |R|, the sweeps with them: every unit is cached.
  const auto again = run_vaup(run +
                              " --set defaults.lambda=0.7 --set 'sweeps.lambda=[0.5, 0.7]' --set "
                              "'sweeps.num_rewards=[6]'");
  BOOST_TEST_REQUIRE(again.status == 0, again.err);
  BOOST_TEST(again.out.find("4 units: 4 cached, 0 computed") != std::string::npos, again.out);
  // The stored files keep the values they were computed at ...
  int stale = 0;
  for (const auto& f : unit_files(d.store)) {
    const auto u = json::parse(read(f)).at("unit");
    stale += u.value("value", -1.0) == 0.6 || u.value("value", -1.0) == 4.0 ? 1 : 0;
  }
  BOOST_TEST(stale == 2);
  // ... the dataset has the suite's: counts rows and their settings, the performance curve (the
  // lambda sweep's unit at the default lambda, now 0.7) in JSON and CSV.
  const auto counts = json::parse(read(data / "counts.json")).at("rows");
  std::set<std::pair<std::string, double>> values;
  for (const auto& r : counts) {
    values.emplace(r.at("param").get<std::string>(), r.at("value").get<double>());
    if (r.at("param") == "lambda") BOOST_TEST(r.at("settings").at("lambda") == r.at("value"));
    if (r.at("param") == "num_rewards")
      BOOST_TEST(r.at("settings").at("num_rewards") == r.at("value"));
  }
  BOOST_TEST((values == std::set<std::pair<std::string, double>>{
                            {"gamma", 0.9}, {"lambda", 0.5}, {"lambda", 0.7}, {"num_rewards", 6}}));
  const auto perf = json::parse(read(data / "performance.json")).at("rows");
  BOOST_TEST_REQUIRE(perf.size() == 1u);
  BOOST_TEST(perf[0].at("value") == 0.7);
  BOOST_TEST(perf[0].at("settings").at("lambda") == 0.7);
  BOOST_TEST(perf[0].at("source").get<std::string>().ends_with("lambda[1]=0.7"));
  const auto csv = read(data / "performance.csv");
  const auto header = csv.substr(0, csv.find("\r\n"));
  const auto row =
      csv.substr(header.size() + 2, csv.find("\r\n", header.size() + 2) - header.size() - 2);
  const auto field = [](const std::string& line, std::size_t k) {
    std::size_t at = 0;
    for (std::size_t i = 0; i < k; ++i) at = line.find(',', at) + 1;
    return line.substr(at, line.find(',', at) - at);
  };
  std::size_t value_column = 0;
  while (field(header, value_column) != "value") ++value_column;
  BOOST_TEST(field(row, value_column) == "0.7");
  // One record per unit; its curve (20 episodes, every 10th: 2 points) is in curves.csv.
  BOOST_TEST(std::count(csv.begin(), csv.end(), '\n') == 2);
  const auto key = "k" + perf[0].at("settings").at("key").get<std::string>();
  BOOST_TEST(field(row, 0) == key);
  std::string curve = "unit_key,point,episode,mean,std,ddof\r\n";
  for (std::size_t k = 0; k < 2; ++k)
    curve += fmt::format("{},{},{},{},{},0\r\n", key, k, 10 * k,
                         vaup::dataset::csv_number(perf[0].at("mean")[k].get<double>()),
                         vaup::dataset::csv_number(perf[0].at("std")[k].get<double>()));
  BOOST_TEST(perf[0].at("mean").size() == 2u);
  BOOST_TEST(read(data / "curves.csv") == curve);
  BOOST_TEST(read(data / "counts.csv").find(",num_rewards,0,6,") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(gc_removes_strays_but_no_other_configs_units_unless_asked) {
  const Dir d;
  BOOST_TEST_REQUIRE(run_vaup(d.run() + " --no-dataset").status == 0);
  const auto units = unit_files(d.store);
  const auto dir = units.front().parent_path();
  // A killed writer's temporary, a live one's (this process), a truncated file, another
  // config's unit (valid JSON no config here plans).
  const auto dead = dir / fmt::format("{}.tmp.{}.{}-0", units.front().filename().string(),
                                      vaup::base::host_name(), 999999999);
  const auto live = dir / fmt::format("{}.tmp.{}.{}-0", units.front().filename().string(),
                                      vaup::base::host_name(), ::getpid());
  const auto truncated = d.store / "s" / "old" / "cut.json";
  const auto foreign = d.store / "x" / "counts" / "kept.json";
  fs::create_directories(truncated.parent_path());
  fs::create_directories(foreign.parent_path());
  std::ofstream(dead) << "{\"half";
  std::ofstream(live) << "{\"half";
  std::ofstream(truncated) << "{\"format\": ";
  std::ofstream(foreign) << "{\"format\": \"vaup-unit\"}\n";

  const auto listed = run_vaup(fmt::format("gc --results {} --dry-run", d.store.string()));
  BOOST_TEST_REQUIRE(listed.status == 0, listed.err);
  BOOST_TEST(listed.out.find("would remove temporary") != std::string::npos, listed.out);
  BOOST_TEST(listed.out.find("would remove unreadable   s/old/cut.json") != std::string::npos,
             listed.out);
  BOOST_TEST(count(listed.out, "would remove ") == 3);  // 2 lines and the summary
  BOOST_TEST(fs::exists(dead));
  BOOST_TEST(fs::exists(truncated));

  {  // Nothing while a run holds the store.
    const vaup::study::StoreLock held(d.store, vaup::study::StoreLock::Mode::Shared, false);
    const auto busy = run_vaup(fmt::format("gc --results {}", d.store.string()));
    BOOST_TEST(busy.status == 2);
    BOOST_TEST(busy.err.find("gc removes nothing while a run holds it") != std::string::npos,
               busy.err);
    BOOST_TEST(fs::exists(dead));
  }
  const auto gc = run_vaup(fmt::format("gc {}", d.on()));
  BOOST_TEST_REQUIRE(gc.status == 0, gc.err);
  BOOST_TEST(!fs::exists(dead));
  BOOST_TEST(fs::exists(live));
  BOOST_TEST(!fs::exists(truncated));
  BOOST_TEST(!fs::exists(truncated.parent_path()));  // left empty
  BOOST_TEST(fs::exists(foreign));
  BOOST_TEST(gc.out.find("kept 1 file(s) no config given plans") != std::string::npos, gc.out);

  // --unreferenced needs the configs named; then removes the foreign unit and nothing planned.
  const auto unnamed = run_vaup(fmt::format("gc --results {} --unreferenced", d.store.string()));
  BOOST_TEST(unnamed.status == 2);
  BOOST_TEST(unnamed.err.find("--unreferenced") != std::string::npos);
  BOOST_TEST(fs::exists(foreign));
  const auto asked = run_vaup(fmt::format("gc {} --unreferenced --json", d.on()));
  BOOST_TEST_REQUIRE(asked.status == 0, asked.err);
  const auto j = json::parse(asked.out);
  BOOST_TEST(j.at("removed") == 1);
  BOOST_TEST(j.at("files")[0].at("path") == "x/counts/kept.json");
  BOOST_TEST(!fs::exists(foreign));
  BOOST_TEST(unit_files(d.store) == units);
  BOOST_TEST(run_vaup(fmt::format("status {}", d.on())).status == 0);
  BOOST_TEST(run_vaup(fmt::format("gc --results {}", (d.root / "none").string())).status == 2);
  fs::remove(live);

  // slurm/ (its empty logs/ is where submitted jobs write), hidden directories and files that
  // are not .json are never touched, even by --unreferenced.
  fs::create_directories(d.store / "slurm" / "logs");
  fs::create_directories(d.store / ".git");
  std::ofstream(d.store / ".git" / "HEAD.json") << "{";
  std::ofstream(d.store / "s" / "notes.txt") << "mine";
  BOOST_TEST_REQUIRE(run_vaup(fmt::format("gc {} --unreferenced", d.on())).status == 0);
  BOOST_TEST(fs::exists(d.store / "slurm" / "logs"));
  BOOST_TEST(fs::exists(d.store / ".git" / "HEAD.json"));
  BOOST_TEST(fs::exists(d.store / "s" / "notes.txt"));
  for (const auto& u : units) BOOST_TEST(fs::exists(u));

  // A directory no vaup run has used (a dataset, a repository, a typo) is refused whole.
  const auto other = d.root / "not-a-store";
  fs::create_directories(other);
  std::ofstream(other / "counts.json") << "{";
  const auto refused = run_vaup(
      fmt::format("gc --results {} --unreferenced --config {}", other.string(), d.config.string()));
  BOOST_TEST(refused.status == 2);
  BOOST_TEST(refused.err.find("not a vaup store") != std::string::npos, refused.err);
  BOOST_TEST(fs::exists(other / "counts.json"));
}

BOOST_AUTO_TEST_CASE(set_by_section_id_applies_to_the_config_that_defines_it) {
  const Dir d;
  const auto second = d.root / "second.json";
  {
    std::string text = kSuite;
    text.replace(text.find(R"("id": "s")"), 9, R"("id": "t")");
    std::ofstream(second) << text;
  }
  const auto both = fmt::format("status --config {} --config {} --results {} --json",
                                d.config.string(), second.string(), d.store.string());
  const auto r = run_vaup(both + R"( --set 'sections[t].envs=["options"]')");
  BOOST_TEST(r.status == 1, r.err);  // nothing run yet: missing, but read
  BOOST_TEST(r.err.find("no element with id") == std::string::npos, r.err);
  const auto j = json::parse(r.out);
  BOOST_TEST(j.at("store") == d.store.string());
  BOOST_TEST(j.at("configs").size() == 2u);
  const auto none = run_vaup(both + R"( --set 'sections[u].envs=["options"]')");
  BOOST_TEST(none.status == 2);
  BOOST_TEST(none.err.find("no config given defines section 'u'") != std::string::npos, none.err);
}

BOOST_AUTO_TEST_CASE(list_names_what_configs_and_options_take) {
  const Dir d;
  for (const auto& [what, want] :
       std::vector<std::pair<std::string, std::string>>{{"levels", "correction"},
                                                        {"agents", "mf-aup"},
                                                        {"profiles", "thesis-2022"},
                                                        {"tables", "5.3"}}) {
    const auto r = run_vaup("list " + what);
    BOOST_TEST_INFO(what);
    BOOST_TEST(r.status == 0);
    BOOST_TEST(r.out.find(want) != std::string::npos, r.out);
    const auto j = json::parse(run_vaup("list " + what + " --json").out);
    BOOST_TEST(j.size() >= 3u);
  }
  BOOST_TEST(json::parse(run_vaup("list agents --json").out).size() == 8u);
  const auto sections = run_vaup(fmt::format("list sections --config {}", d.config.string()));
  BOOST_TEST(sections.status == 0, sections.err);
  BOOST_TEST(sections.out.find("s      Scripted (") == 0u, sections.out);
  const auto sj = json::parse(
      run_vaup(fmt::format("list sections --config {} --json --set 'sections[s].envs=[\"offset\", "
                           "\"correction\"]'",
                           d.config.string()))
          .out);
  BOOST_TEST(sj.at(0).at("envs") == json::array({"offset", "correction"}));
  BOOST_TEST(sj.at(0).at("ablation") == "5.2");
  BOOST_TEST(run_vaup("list bogus").status == 2);
}

BOOST_AUTO_TEST_SUITE_END()
