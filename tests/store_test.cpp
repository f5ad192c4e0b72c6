// The store under change and contention: stale units found by a sample (both ways), units that
// contradict themselves, the lock, temporaries of gone writers, write errors with the OS's reason.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>
#include <boost/test/unit_test.hpp>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "base/atomic_file.hpp"
#include "study/code_fingerprint.hpp"
#include "study/config/suite_config.hpp"
#include "study/schedule/scheduler.hpp"
#include "study/store/staleness.hpp"
#include "study/store/store_lock.hpp"
#include "tiny_suite.hpp"

using namespace vaup;
namespace fs = std::filesystem;

namespace {

std::vector<study::Unit> tiny_units() {
  return study::plan_units(test::tiny_suite());
}

fs::path temp_store_dir(const char* name) {
  const auto p = fs::temp_directory_path() / fmt::format("vaup_store_test_{}_{}", name, ::getpid());
  fs::remove_all(p);
  return p;
}

study::RunOptions options(std::string fingerprint, int jobs = 2) {
  study::RunOptions o;
  o.jobs = jobs;
  o.quiet = true;
  o.code_fingerprint = std::move(fingerprint);
  return o;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

void write_json(const fs::path& p, const nlohmann::json& j) {
  std::ofstream(p) << j.dump() << "\n";
}

// Each unit's stored result: the file minus its stamp (code fingerprint) and its timing.
std::string results(const study::ResultStore& store, const std::vector<study::Unit>& units) {
  std::string all;
  for (const auto& u : units) {
    auto j = read_json(store.path_of(u));
    j.erase("code_fingerprint");
    j.erase("trial_fingerprints");
    j.erase("seconds");
    j.erase("finished_at");
    all += j.dump() + "\n";
  }
  return all;
}

int stamped_with(const study::ResultStore& store, const std::vector<study::Unit>& units,
                 const std::string& fingerprint) {
  int n = 0;
  for (const auto& u : units)
    n += read_json(store.path_of(u)).value("code_fingerprint", "") == fingerprint;
  return n;
}

// Flips the first evaluation of every trial: a change to the code that changes results.
void flip_first_point(agents::TrialResult& t) {
  if (!t.performance.empty()) t.performance.front() = t.performance.front() == 1.f ? 0.f : 1.f;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(stale_units)

BOOST_AUTO_TEST_CASE(the_build_computes_the_code_fingerprint) {
  const auto fp = study::code_fingerprint();
  BOOST_TEST(fp.size() == 16u);
  BOOST_TEST(fp.find_first_not_of("0123456789abcdef") == std::string_view::npos);
  BOOST_TEST(study::code_fingerprint_sources() > 40);
  // What it hashes: the engine, the learners and their penalties, the trial code and the
  // scheduler that picks a unit's runner and streams; not the store or the progress line.
  std::ifstream list(VAUP_CODE_FINGERPRINT_INPUTS);
  const std::string inputs((std::istreambuf_iterator<char>(list)), {});
  for (const char* hashed :
       {"src/gridworld/levels/options.cpp\n", "src/mdp/tabular_model.cpp\n",
        "src/agents/penalty.cpp\n", "src/agents/trainer.cpp\n",
        "src/study/trials/trial_batch.cpp\n", "src/study/schedule/scheduler.cpp\n",
        "src/study/ablation/ablation.cpp\n"})
    BOOST_TEST(inputs.find(hashed) != std::string::npos, hashed);
  for (const char* not_hashed :
       {"src/study/store/result_store.cpp\n", "src/study/schedule/progress.cpp\n"})
    BOOST_TEST(inputs.find(not_hashed) == std::string::npos, not_hashed);
  // A unit computed now is stamped with it.
  const auto units = tiny_units();
  const study::ResultStore store(temp_store_dir("stamp"));
  const std::vector<study::Unit> one{units[0]};
  study::run_units(one, store, options(""));
  BOOST_TEST(read_json(store.path_of(units[0])).at("code_fingerprint") == std::string(fp));
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_CASE(a_refactor_restamps_at_the_cost_of_the_sample_and_a_change_recomputes) {
  const auto units = tiny_units();
  const study::ResultStore store(temp_store_dir("refactor"));
  const auto first = study::run_units(units, store, options("aaaaaaaaaaaaaaaa"));
  BOOST_TEST(first.computed == 26);
  const auto before = results(store, units);

  // A refactor: another fingerprint, the same results. Every unit is sampled (its first of 3
  // trials) and re-stamped; none is recomputed, no result byte changes.
  const auto refactor = study::run_units(units, store, options("bbbbbbbbbbbbbbbb"));
  BOOST_TEST(refactor.sampled == 26);
  BOOST_TEST(refactor.restamped == 26);
  BOOST_TEST(refactor.computed == 0);
  BOOST_TEST(refactor.stale == 0);
  BOOST_TEST(refactor.trials == 0);
  BOOST_TEST(refactor.stale_kinds.empty());
  BOOST_TEST(stamped_with(store, units, "bbbbbbbbbbbbbbbb") == 26);
  BOOST_TEST(results(store, units) == before);
  const auto again = study::run_units(units, store, options("bbbbbbbbbbbbbbbb"));
  BOOST_TEST(again.cached == 26);
  BOOST_TEST(again.sampled == 0);

  // A change to the results of one agent (vaup-rand): its samples differ, so every vaup-rand
  // unit is stale and recomputed; the other kinds are re-stamped. The same on 1 and 2 threads.
  int rand_units = 0;
  for (const auto& u : units) rand_units += u.spec.agent == agents::AgentId::VaupRand;
  BOOST_TEST_REQUIRE(rand_units == 12);
  const study::ResultStore copy(temp_store_dir("refactor_copy"));
  fs::copy(store.root(), copy.root(), fs::copy_options::recursive);
  auto changed = options("cccccccccccccccc");
  changed.test_perturb_unit = [](const study::Unit& u) {
    return u.spec.agent == agents::AgentId::VaupRand;
  };
  changed.test_perturbation = flip_first_point;
  const auto change = study::run_units(units, store, changed);
  BOOST_TEST(change.sampled == 26);
  BOOST_TEST(change.stale == rand_units);
  BOOST_TEST(change.computed == rand_units);
  BOOST_TEST(change.restamped == 26 - rand_units);
  BOOST_TEST(change.trials == 3L * rand_units);
  BOOST_TEST_REQUIRE(change.stale_kinds.size() == 1u);
  BOOST_TEST(change.stale_kinds[0].starts_with("counts vaup-rand: trial 0 of t counts"));
  BOOST_TEST(stamped_with(store, units, "cccccccccccccccc") == 26);
  BOOST_TEST(results(store, units) != before);
  changed.jobs = 1;
  const auto serial = study::run_units(units, copy, changed);
  BOOST_TEST(serial.stale == change.stale);
  BOOST_TEST(serial.restamped == change.restamped);
  BOOST_TEST(results(copy, units) == results(store, units));

  // What was recomputed is what the changed code computes from scratch.
  const study::ResultStore fresh(temp_store_dir("refactor_fresh"));
  study::run_units(units, fresh, changed);
  BOOST_TEST(results(fresh, units) == results(store, units));
  for (const auto& s : {store, copy, fresh}) fs::remove_all(s.root());
}

BOOST_AUTO_TEST_CASE(a_stopped_run_remembers_the_stale_kinds) {
  const auto units = tiny_units();
  const study::ResultStore store(temp_store_dir("record"));
  study::run_units(units, store, options("aaaaaaaaaaaaaaaa"));
  // A changed binary: the 12 samples of vaup-rand differ; the run is stopped (as by SIGINT) as
  // soon as the first stale unit's recomputation begins.
  auto changed = options("dddddddddddddddd");
  changed.test_perturb_unit = [](const study::Unit& u) {
    return u.spec.agent == agents::AgentId::VaupRand;
  };
  std::atomic<bool> stop{false};
  std::atomic<int> trials{0};
  changed.test_perturbation = [&](agents::TrialResult& t) {
    flip_first_point(t);
    if (++trials > 12) stop = true;
  };
  changed.stop = &stop;
  const auto first = study::run_units(units, store, changed);
  BOOST_TEST(first.interrupted);
  BOOST_TEST(first.sampled == 26);
  BOOST_TEST(first.restamped == 14);
  BOOST_TEST(first.computed < 12);
  const auto record = study::load_stale_record(store);
  BOOST_TEST(record.code_fingerprint == "dddddddddddddddd");
  BOOST_TEST(record.kinds.count("counts vaup-rand") == 1u);
  const auto rand_unit = std::find_if(units.begin(), units.end(), [](const study::Unit& u) {
    return u.spec.agent == agents::AgentId::VaupRand;
  });
  const auto stored = store.load(*rand_unit).result;
  BOOST_TEST_REQUIRE(stored.has_value());
  BOOST_TEST((study::freshness_of(*rand_unit, *stored, "eeeeeeeeeeeeeeee", record) ==
              study::Freshness::Differs));
  // Resumed: the kind found stale is recomputed without a second sample.
  changed.stop = nullptr;
  const auto resumed = study::run_units(units, store, changed);
  BOOST_TEST(!resumed.interrupted);
  BOOST_TEST(resumed.sampled == 0);
  BOOST_TEST(resumed.stale == 12 - first.computed);
  BOOST_TEST(resumed.cached == 14 + first.computed);
  BOOST_TEST(stamped_with(store, units, "dddddddddddddddd") == 26);
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_CASE(units_from_before_fingerprints_are_sampled_and_restamped) {
  const auto units = tiny_units();
  const study::ResultStore store(temp_store_dir("old"));
  study::run_units(units, store, options(""));
  const auto before = results(store, units);
  for (const auto& u : units) {
    auto j = read_json(store.path_of(u));
    j.erase("code_fingerprint");
    j.erase("trial_fingerprints");
    write_json(store.path_of(u), j);
  }
  const auto old = store.load(units[0]).result;
  BOOST_TEST_REQUIRE(old.has_value());
  BOOST_TEST((study::freshness_of(units[0], *old, study::code_fingerprint(), {}) ==
              study::Freshness::Unstamped));
  const auto r = study::run_units(units, store, options(""));
  BOOST_TEST(r.sampled == 26);
  BOOST_TEST(r.restamped == 26);
  BOOST_TEST(r.computed == 0);
  BOOST_TEST(results(store, units) == before);
  BOOST_TEST(stamped_with(store, units, std::string(study::code_fingerprint())) == 26);
  BOOST_TEST(read_json(store.path_of(units[0])).at("trial_fingerprints").size() == 3u);
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(inconsistent_units)

BOOST_AUTO_TEST_CASE(units_that_contradict_themselves_are_named_and_recomputed) {
  const auto units = tiny_units();
  const study::ResultStore store(temp_store_dir("inconsistent"));
  study::run_units(units, store, options(""));
  const auto before = results(store, units);
  // Tallies that sum to the trials but do not count the finals (one trial moved to "unknown"
  // outcome keys: whichever key it is not).
  auto j = read_json(store.path_of(units[1]));
  auto& tallies = j.at("tallies");
  std::string from, to;
  for (auto& [k, v] : tallies.items())
    if (v.get<int>() > 0 && from.empty()) from = k;
  for (auto& [k, v] : tallies.items())
    if (k != from && to.empty()) to = k;
  tallies[from] = tallies[from].get<int>() - 1;
  tallies[to] = tallies[to].get<int>() + 1;
  write_json(store.path_of(units[1]), j);
  // Tallies that do not sum to the trials.
  j = read_json(store.path_of(units[2]));
  j["tallies"][from] = 1049;
  write_json(store.path_of(units[2]), j);
  // A final edited with its curve's last point: the trial's fingerprint gives it away.
  j = read_json(store.path_of(units[3]));
  const double f = j["final"][0].get<double>();
  const double g = f == 1.0 ? 0.0 : 1.0;
  j["final"][0] = g;
  auto curve = j["curves"][0].get<std::string>();
  curve.back() = static_cast<char>('0' + static_cast<int>(g) + 2);
  j["curves"][0] = curve;
  write_json(store.path_of(units[3]), j);

  BOOST_TEST(store.load(units[1]).problem.find("inconsistent: its tallies do not count") !=
             std::string::npos);
  BOOST_TEST(store.load(units[2]).problem.find("does not hold 3 trials") != std::string::npos);
  const auto p3 = store.load(units[3]).problem;
  BOOST_TEST((p3.find("inconsistent") != std::string::npos), p3);
  const auto r = study::run_units(units, store, options(""));
  BOOST_TEST(r.computed == 3);
  BOOST_TEST(r.problems.size() == 3u);
  BOOST_TEST(results(store, units) == before);
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(safe_store)

BOOST_AUTO_TEST_CASE(a_second_exclusive_lock_is_refused_naming_the_holder_and_shards_share) {
  const auto root = temp_store_dir("lock");
  {
    study::StoreLock held(root, study::StoreLock::Mode::Exclusive, false);
    std::string message;
    try {
      study::StoreLock second(root, study::StoreLock::Mode::Exclusive, false);
    } catch (const study::StoreBusy& e) {
      message = e.what();
    }
    BOOST_TEST(message.find(root.string()) != std::string::npos, message);
    BOOST_TEST(message.find(fmt::format("pid {}", ::getpid())) != std::string::npos, message);
    BOOST_TEST(message.find("--wait-lock") != std::string::npos, message);
    BOOST_CHECK_THROW(study::StoreLock(root, study::StoreLock::Mode::Shared, false),
                      study::StoreBusy);
  }
  {
    // Shards share the store; a whole-store run waits for them (here: is refused).
    study::StoreLock a(root, study::StoreLock::Mode::Shared, false);
    study::StoreLock b(root, study::StoreLock::Mode::Shared, false);
    BOOST_CHECK_THROW(study::StoreLock(root, study::StoreLock::Mode::Exclusive, false),
                      study::StoreBusy);
  }
  // Waiting: the second gets the lock once the first lets go.
  auto first = std::make_unique<study::StoreLock>(root, study::StoreLock::Mode::Exclusive, false);
  std::atomic<bool> got{false};
  std::thread waiter([&] {
    study::StoreLock second(root, study::StoreLock::Mode::Exclusive, true, true);
    got = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  BOOST_TEST(!got.load());
  first.reset();
  waiter.join();
  BOOST_TEST(got.load());
  fs::remove_all(root);
}

BOOST_AUTO_TEST_CASE(only_temporaries_of_gone_writers_are_swept) {
  const study::ResultStore store(temp_store_dir("sweep"));
  const auto dir = store.root() / "t" / "counts";
  fs::create_directories(dir);
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);  // a pid no process has now
  const auto name = [&](const std::string& owner) { return dir / ("x-00.json.tmp." + owner); };
  const auto dead_new = name(fmt::format("{}.{}-3", host, dead));
  const auto dead_old = name(fmt::format("{}.{}", host, dead));  // named before the counter
  const auto live = name(fmt::format("{}.{}-0", host, ::getppid()));
  const auto mine = name(fmt::format("{}.{}-7", host, ::getpid()));
  const auto foreign_new = name("elsewhere.example.12-0");
  const auto foreign_old = name("elsewhere.example.13-0");
  for (const auto& p : {dead_new, dead_old, live, mine, foreign_new, foreign_old})
    std::ofstream(p) << "{";
  fs::last_write_time(foreign_old, fs::file_time_type::clock::now() - std::chrono::hours(48));
  BOOST_TEST(store.remove_temporaries() == 3);
  BOOST_TEST(!fs::exists(dead_new));
  BOOST_TEST(!fs::exists(dead_old));
  BOOST_TEST(!fs::exists(foreign_old));
  BOOST_TEST(fs::exists(live));
  BOOST_TEST(fs::exists(mine));
  BOOST_TEST(fs::exists(foreign_new));
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_CASE(every_write_has_its_own_temporary) {
  BOOST_TEST(base::temp_suffix() != base::temp_suffix());
  // Eight threads writing one file at once: no collision, and the file is one whole write.
  const auto root = temp_store_dir("threads");
  const auto path = root / "u.json";
  std::vector<std::thread> writers;
  std::atomic<int> failed{0};
  for (int i = 0; i < 8; ++i)
    writers.emplace_back([&, i] {
      for (int k = 0; k < 50; ++k) try {
          base::write_file_atomically(path, std::string(1000, static_cast<char>('a' + i)),
                                      base::Dirs::Create);
        } catch (const std::exception&) {
          ++failed;
        }
    });
  for (auto& w : writers) w.join();
  BOOST_TEST(failed.load() == 0);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BOOST_TEST(text.size() == 1000u);
  BOOST_TEST(text.find_first_not_of(text[0]) == std::string::npos);
  BOOST_TEST(std::distance(fs::directory_iterator(root), fs::directory_iterator{}) == 1);
  fs::remove_all(root);
}

BOOST_AUTO_TEST_CASE(write_errors_carry_the_os_reason) {
  const auto root = temp_store_dir("errors");
  fs::create_directories(root);
  std::ofstream(root / "file") << "x";
  std::string message;
  try {
    // The directory "file/" cannot be made: the error names it and says why.
    base::write_file_atomically(root / "file" / "u.json", "{}", base::Dirs::Create);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  BOOST_TEST(message.find((root / "file").string()) != std::string::npos, message);
  BOOST_TEST((message.find(std::strerror(ENOTDIR)) != std::string::npos ||
              message.find(std::strerror(EEXIST)) != std::string::npos),
             message);
  fs::remove_all(root);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(twin_units)

// The tiny suite's section under each id ("a" and "b" by default): every unit of one has a twin
// (the same key) in each other.
study::SuiteConfig twin_suite(const std::vector<std::string>& ids = {"a", "b"}) {
  auto j = nlohmann::json::parse(test::kTinySuite);
  const auto section = j.at("sections").at(0);
  j["sections"] = nlohmann::json::array();
  for (const auto& id : ids) {
    auto s = section;
    s["id"] = id;
    j["sections"].push_back(s);
  }
  return study::parse_suite(j.dump(), "twins.json");
}

std::vector<study::Unit> of_section(const std::vector<study::Unit>& units, const char* section) {
  std::vector<study::Unit> out;
  for (const auto& u : units)
    if (u.section == section) out.push_back(u);
  return out;
}

// A stored unit's file without what differs between twins: section, timing, copied_from.
std::string twin_results(const study::ResultStore& store, const std::vector<study::Unit>& units) {
  std::string all;
  for (const auto& u : units) {
    auto j = read_json(store.path_of(u));
    for (const char* k : {"seconds", "finished_at", "copied_from"}) j.erase(k);
    j["unit"].erase("section");
    all += j.dump() + "\n";
  }
  return all;
}

BOOST_AUTO_TEST_CASE(a_run_computes_each_key_once_and_stores_every_twin) {
  const auto units = study::plan_units(twin_suite());
  const auto a = of_section(units, "a"), b = of_section(units, "b");
  BOOST_TEST_REQUIRE(a.size() == 26u);
  BOOST_TEST_REQUIRE(b.size() == 26u);
  for (std::size_t i = 0; i < a.size(); ++i) BOOST_TEST_REQUIRE(a[i].key() == b[i].key());
  const study::ResultStore store(temp_store_dir("twins_one_run"));
  const auto run = study::run_units(units, store, options("aaaaaaaaaaaaaaaa"));
  BOOST_TEST(run.computed == 26);
  BOOST_TEST(run.copied == 26);
  BOOST_TEST(run.trials == 26L * 3);
  for (const auto& u : b) BOOST_TEST(read_json(store.path_of(u)).at("unit").at("section") == "b");
  BOOST_TEST(twin_results(store, a) == twin_results(store, b));
  // Each section alone, from scratch, stores the same results.
  const study::ResultStore alone(temp_store_dir("twins_alone"));
  BOOST_TEST(study::run_units(b, alone, options("aaaaaaaaaaaaaaaa")).computed == 26);
  BOOST_TEST(twin_results(alone, b) == twin_results(store, b));
  const auto again = study::run_units(units, store, options("aaaaaaaaaaaaaaaa"));
  BOOST_TEST(again.cached == 52);
  BOOST_TEST(again.copied == 0);
  for (const auto& s : {store, alone}) fs::remove_all(s.root());
}

BOOST_AUTO_TEST_CASE(a_twin_of_this_code_is_copied_one_of_other_code_or_forced_is_not) {
  const auto units = study::plan_units(twin_suite());
  const auto a = of_section(units, "a"), b = of_section(units, "b");
  const study::ResultStore store(temp_store_dir("twins_copied"));
  BOOST_TEST(study::run_units(a, store, options("aaaaaaaaaaaaaaaa")).computed == 26);
  // b later, by the same code: copied from a's files, nothing computed.
  const auto later = study::run_units(b, store, options("aaaaaaaaaaaaaaaa"));
  BOOST_TEST(later.copied == 26);
  BOOST_TEST(later.computed == 0);
  BOOST_TEST(later.trials == 0);
  BOOST_TEST(twin_results(store, a) == twin_results(store, b));
  const auto copy = read_json(store.path_of(b[0]));
  BOOST_TEST(copy.at("copied_from") ==
             store.path_of(a[0]).lexically_relative(store.root()).string());
  BOOST_TEST(copy.at("unit").at("section") == "b");
  BOOST_TEST(study::run_units(b, store, options("aaaaaaaaaaaaaaaa")).cached == 26);

  // A twin of other code is not copied (it is its section's to sample): b is computed.
  for (const auto& u : b) fs::remove(store.path_of(u));
  const auto other = study::run_units(b, store, options("bbbbbbbbbbbbbbbb"));
  BOOST_TEST(other.copied == 0);
  BOOST_TEST(other.computed == 26);
  // Nor a corrupt twin; and --force recomputes whatever twins are stored.
  for (const auto& u : b) fs::remove(store.path_of(u));
  write_json(store.path_of(a[0]), {{"format", "nonsense"}});
  const auto corrupt = study::run_units(b, store, options("aaaaaaaaaaaaaaaa"));
  BOOST_TEST(corrupt.copied == 25);
  BOOST_TEST(corrupt.computed == 1);
  for (const auto& u : b) fs::remove(store.path_of(u));
  auto force = options("aaaaaaaaaaaaaaaa");
  force.force = true;
  const auto forced = study::run_units(b, store, force);
  BOOST_TEST(forced.copied == 0);
  BOOST_TEST(forced.computed == 26);
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_CASE(the_twin_copied_is_the_first_of_this_code) {
  const auto units = study::plan_units(twin_suite({"a", "b", "c"}));
  const auto a = of_section(units, "a"), b = of_section(units, "b"), c = of_section(units, "c");
  const study::ResultStore store(temp_store_dir("twins_first_current"));
  BOOST_TEST(study::run_units(a, store, options("aaaaaaaaaaaaaaaa")).computed == 26);
  BOOST_TEST(study::run_units(c, store, options("cccccccccccccccc")).computed == 26);
  // a's files are of other code: b's units are copied from c's, not computed.
  const auto run = study::run_units(b, store, options("cccccccccccccccc"));
  BOOST_TEST(run.copied == 26);
  BOOST_TEST(run.computed == 0);
  BOOST_TEST(read_json(store.path_of(b[3])).at("copied_from") ==
             store.path_of(c[3]).lexically_relative(store.root()).string());
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_CASE(a_perturbed_unit_lends_its_trials_to_no_twin) {
  const auto units = study::plan_units(twin_suite());
  const study::ResultStore store(temp_store_dir("twins_perturbed"));
  auto perturbed = options("aaaaaaaaaaaaaaaa");
  perturbed.test_perturb_unit = [](const study::Unit& u) { return u.section == "a"; };
  perturbed.test_perturbation = flip_first_point;
  const auto run = study::run_units(units, store, perturbed);
  BOOST_TEST(run.computed == 52);
  BOOST_TEST(run.copied == 0);
  BOOST_TEST(twin_results(store, of_section(units, "a")) !=
             twin_results(store, of_section(units, "b")));
  // Nor takes a stored twin's.
  for (const auto& u : of_section(units, "a")) fs::remove(store.path_of(u));
  const auto again = study::run_units(units, store, perturbed);
  BOOST_TEST(again.computed == 26);
  BOOST_TEST(again.copied == 0);
  fs::remove_all(store.root());
}

BOOST_AUTO_TEST_SUITE_END()
