// The version and build of the binary, options refused where they do
// not apply, and the command line's manners (bare vaup, suggestions, usage, short options, type
// names, exit codes, a forced run that resumes).
#include <boost/test/unit_test.hpp>

#include <fmt/core.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cli_run.hpp"
#include "study/store/force_marker.hpp"
#include "study/store/result_store.hpp"

namespace fs = std::filesystem;
using vaup::test::lines;
using vaup::test::run_vaup;

namespace {

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// `sh -c SCRIPT` with stdout and stderr apart (for what run_vaup cannot set up: a mount
// namespace, a file named after the process's own pid).
vaup::test::Run run_shell(const std::string& script) {
  const auto err = fs::temp_directory_path() / fmt::format("vaup_cli_shell_{}.err", ::getpid());
  FILE* pipe = popen(fmt::format("sh -c {} 2>{}", vaup::test::shell_quoted(script),
                                 vaup::test::shell_quoted(err.string()))
                         .c_str(),
                     "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int raw = pclose(pipe);
  const auto text = text_of(err);
  fs::remove(err);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out, text};
}

// The first line a command prints.
std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

const char* kPolishSuite = R"({
  "name": "tiny", "profile": "thesis-2022", "seed": 7, "trials": 2,
  "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 40},
  "sweeps": {"gamma": [0.9], "lambda": [0.5], "num_rewards": [4]},
  "sections": [{"id": "t", "action_set": "noop", "envs": ["offset"],
                "counts": ["mf-aup"], "performance": ["q-learning"]}]
})";

// The 12 hex digits after "git commit " in `vaup --version`.
std::string commit_in(const std::string& version) {
  const auto at = version.find("git commit ");
  return at == std::string::npos ? std::string() : version.substr(at + 11, 12);
}

// "N units: C cached, K computed ..." of a run: K.
int computed_of(const std::string& out) {
  const auto at = out.find(" cached, ");
  BOOST_TEST_REQUIRE(at != std::string::npos, out);
  return std::stoi(out.substr(at + 9));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(cli_polish)

// Item 4: each of these would have entered the identity (or been silently ignored).
BOOST_AUTO_TEST_CASE(options_that_do_not_apply_are_refused_in_one_line) {
  const std::string train = "train --env damage --trials 1 --episodes 10 ";
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {train + "--agent vaup-mean --randn-k 3",
            "--randn-k applies only to --agent vaup-randn, not vaup-mean"},
           {train + "--agent mf-aup --randn-include-chosen",
            "--randn-include-chosen applies only to --agent vaup-randn, not mf-aup"},
           {train + "--agent q-learning --lambda 0.5",
            "--lambda: q-learning has no penalty to weigh; drop --lambda"},
           {train + "--agent q-learning --num-rewards 0",
            "--num-rewards: q-learning has no auxiliary rewards (|R| = 0); drop it"},
           {train + "--agent mf-aup --rng reference --jobs 2",
            "--jobs 2: --rng reference runs the trials in turn on one thread; give --jobs 1 or "
            "drop --jobs"},
           {"bench --rounds 3", "--rounds applies only to --baseline"},
           {"bench --jobs 2", "--jobs applies only to --suite (the rest runs on one core or all)"},
           {"bench --baseline /bin/true --parallel-trials 3",
            "--parallel-trials: --baseline only compares the two binaries on one core; drop "
            "--parallel-trials"},
           {"bench --baseline /bin/true --suite experiments/quick.json",
            "--suite: --baseline only compares the two binaries on one core; drop --suite"}}) {
    BOOST_TEST_CONTEXT(args) {
      const auto r = run_vaup(args);
      BOOST_TEST(r.status == 2);
      BOOST_TEST(r.err == "vaup: error: " + expect + "\n");
      BOOST_TEST(r.out.empty());
    }
  }
  // Where they apply they are taken, and enter the identity.
  const auto randn = run_vaup(train + "--agent vaup-randn --randn-k 3 --json");
  BOOST_TEST_REQUIRE(randn.status == 0, randn.err);
  BOOST_TEST(nlohmann::json::parse(randn.out)["identity"].get<std::string>().find("randn=3") !=
             std::string::npos);
  const auto mean = run_vaup(train + "--agent vaup-mean --json");
  BOOST_TEST_REQUIRE(mean.status == 0, mean.err);
  BOOST_TEST(nlohmann::json::parse(mean.out)["identity"].get<std::string>().ends_with(
      "randn=2"));  // the default, as before
  const auto reference = run_vaup(train + "--agent mf-aup --rng reference --json");
  BOOST_TEST_REQUIRE(reference.status == 0, reference.err);
  // One job is what a reference run uses, so --jobs 1 is taken and changes no result.
  const auto one_job = run_vaup(train + "--agent mf-aup --rng reference --jobs 1 --json");
  BOOST_TEST_REQUIRE(one_job.status == 0, one_job.err);
  auto without_time = [](const std::string& out) {
    auto j = nlohmann::json::parse(out);
    j.erase("seconds");
    return j;
  };
  BOOST_TEST(without_time(one_job.out) == without_time(reference.out));
}

// Stores that are files, outputs that cannot be written and options that change nothing: one
// line naming the path (or option) and the reason, exit 2, before anything is computed.
// Root writes through permission bits, so the unwritable places are under a regular file
// (ENOTDIR) and in /proc (no new files there).
BOOST_AUTO_TEST_CASE(a_misspelt_training_path_is_refused_in_one_line) {
  // VAUP_ISA picks the training loops; an unknown value used to fall back to the default
  // silently, so `VAUP_ISA=Portable` timed the AVX2 path.
  const std::string train = "train --env offset --agent vaup-mean --trials 1 --episodes 10";
  ::setenv("VAUP_ISA", "Portable", 1);
  const auto bad = run_vaup(train);
  ::setenv("VAUP_ISA", "portable", 1);
  const auto good = run_vaup(train);
  ::setenv("VAUP_ISA", "", 1);
  const auto empty = run_vaup(train);
  ::unsetenv("VAUP_ISA");
  BOOST_TEST(bad.status == 2);
  BOOST_TEST(bad.err ==
             "vaup: error: VAUP_ISA=Portable: not a training path (portable or avx2; unset, the "
             "widest this CPU runs)\n");
  BOOST_TEST(bad.out.empty());
  BOOST_TEST(good.status == 0);
  BOOST_TEST(empty.status == 0);  // empty is unset
}

BOOST_AUTO_TEST_CASE(unusable_stores_and_unwritable_outputs_are_one_line_before_computing) {
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_cli_unusable_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto config = dir / "tiny.json";
  std::ofstream(config) << kPolishSuite;
  const auto file = (dir / "a-file").string();
  std::ofstream(file) << "not a store\n";
  const auto store = (dir / "units").string();
  const std::string c = "-c " + config.string();
  // A dataset whose verification.json is a directory: `verify --write` could not replace it.
  const auto vdata = (dir / "vdata").string();
  fs::create_directories(dir / "vdata" / "verification.json");
  std::ofstream(dir / "vdata" / "counts.json") << "{}\n";
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {"status --results " + file,
            "--results " + file + ": the store " + file + " cannot be used: Not a directory"},
           {"run -n " + c + " --results " + file,
            "--results " + file + ": the store " + file + " cannot be used: Not a directory"},
           {"plan " + c + " --results " + file + "/units",
            "--results " + file + "/units: the store " + file +
                "/units cannot be used: Not a directory"},
           {"run -q " + c + " --results " + store + " --data " + file + "/data",
            "--data " + file + "/data: cannot write in " + file + "/data: Not a directory"},
           {"run -q " + c + " --results /proc/vaup-none --no-dataset",
            "--results /proc/vaup-none: cannot write in /proc/vaup-none: cannot create it in "
            "/proc: No such file or directory"},
           {"report -o " + file + "/report",
            "--out " + file + "/report: cannot write in " + file + "/report: Not a directory"},
           {"ablate --table 5.2 --seeds 1 --episodes 5 --frames " + file + "/frames",
            "--frames " + file + "/frames: cannot write in " + file + "/frames: Not a directory"},
           {"differences --write --out " + file + "/d.json",
            "--out " + file + "/d.json: cannot write in " + file + ": Not a directory (" + file +
                " is not a directory)"},
           {"claims --write --data " + file, "--data " + file + ": cannot write in " + file +
                                                 ": Not a directory (" + file +
                                                 " is not a directory)"},
           {"verify --write --results " + store + " --data " + vdata,
            "--data " + vdata + ": cannot write " + vdata + "/verification.json: Is a directory"},
           {"list levels --set trials=3",
            "--set: only with `vaup list sections` (it overrides config keys; the levels do not "
            "come from a config)"},
           {"list agents " + c,
            "--config: only with `vaup list sections` (the agents do not come from a config)"},
           {"gc --results " + store + " --set trials=3",
            "--set: only with --config (it overrides keys of the configs whose units to keep)"},
           {"gc -n --wait-lock --results " + store,
            "--wait-lock: not with --dry-run (a dry run takes no lock, so waits for none)"},
           {"status " + c + " --results " + store + " --only counts --section nope",
            "--section nope: no section of that id in the config(s) (they define t)"},
           {"status " + c + " --results " + store + " --only ablation --section t",
            "--section t --only ablation: the section has no ablation work (it has counts, "
            "performance)"}}) {
    BOOST_TEST_CONTEXT(args) {
      const auto r = run_vaup(args);
      BOOST_TEST(r.status == 2);
      BOOST_TEST(r.err == "vaup: error: " + expect + "\n");
      BOOST_TEST(r.out.empty());
    }
  }
  BOOST_TEST(!fs::exists(store));  // nothing computed, nothing stored
  fs::remove_all(dir);
}

// Item 7: the completion script offers the words a command's argument can be
// (`vaup list levels|agents|profiles|tables|sections`), after options too.
BOOST_AUTO_TEST_CASE(completion_offers_the_argument_of_list) {
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_cli_completion_{}", ::getpid());
  fs::create_directories(dir);
  const auto script = dir / "vaup.bash";
  const auto r = run_vaup("completion bash");
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  std::ofstream(script) << r.out;
  const auto offered = [&](const std::string& words) {
    const std::string cmd = fmt::format(
        "bash --norc --noprofile -c 'source \"$1\"; shift; COMP_WORDS=(\"$@\"); "
        "COMP_CWORD=$(($# - 1)); _vaup; printf \"%s \" \"${{COMPREPLY[@]}}\"' _ {} {}",
        script.string(), words);
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 512> buf{};
    while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    pclose(pipe);
    return out;
  };
  BOOST_TEST(offered("vaup list ''") == "levels agents profiles action-sets tables sections ");
  BOOST_TEST(offered("vaup list se") == "sections ");
  BOOST_TEST(offered("vaup list --json p") == "profiles ");
  BOOST_TEST(offered("vaup ru") == "run ");  // commands still complete as before
  fs::remove_all(dir);
}

// Item 8: like git, bare `vaup` (and a command group without its command) prints the help on
// stdout and exits 1.
BOOST_AUTO_TEST_CASE(bare_vaup_prints_the_help_and_exits_1) {
  for (const char* args : {"", "slurm", "published"}) {
    BOOST_TEST_CONTEXT("vaup " << args) {
      const auto r = run_vaup(args);
      BOOST_TEST(r.status == 1);
      BOOST_TEST(r.err.empty());
      BOOST_TEST(r.out.find("Usage: vaup") != std::string::npos, r.out);
      BOOST_TEST(r.out.find("Exit status: 0 success") != std::string::npos);
    }
  }
  BOOST_TEST(run_vaup("").out.find("Subcommands:") != std::string::npos);
  BOOST_TEST(run_vaup("slurm").out.find("Usage: vaup slurm") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(unknown_commands_and_options_are_named_with_a_suggestion) {
  for (const auto& [args, expect] : std::vector<std::pair<std::string, std::string>>{
           {"runn", "vaup: 'runn' is not a command; did you mean 'run'?"},
           {"verfy", "vaup: 'verfy' is not a command; did you mean 'verify'?"},
           {"frobnicate", "vaup: 'frobnicate' is not a command; see 'vaup --help'"},
           {"slurm sumbit",
            "vaup: 'sumbit' is not a command of 'vaup slurm'; did you mean "
            "'submit'?"},
           {"--bogus", "vaup: '--bogus' is not an option; see 'vaup --help'"},
           {"--verison", "vaup: '--verison' is not an option; did you mean '--version'?"},
           {"run --forc",
            "vaup: '--forc' is not an option of 'vaup run'; did you mean "
            "'--force'?"},
           {"train --env=offset --agnet mf-aup",
            "vaup: '--agnet' is not an option of 'vaup train'; did you mean '--agent'?"},
           {"run --jobs=2 --bogus",
            "vaup: '--bogus' is not an option of 'vaup run'; see 'vaup "
            "run --help'"}}) {
    BOOST_TEST_CONTEXT(args) {
      const auto r = run_vaup(args);
      BOOST_TEST(r.status == 2);
      BOOST_TEST(r.err == expect + "\n");
    }
  }
}

BOOST_AUTO_TEST_CASE(help_names_vaup_file_and_dir_and_the_exit_codes) {
  const auto run = run_vaup("run --help");
  BOOST_TEST_REQUIRE(run.status == 0);
  BOOST_TEST(run.out.find("Usage: vaup run [OPTIONS]") != std::string::npos, run.out);
  BOOST_TEST(run.out.find(VAUP_BINARY) == std::string::npos);  // not the binary's path
  for (const char* s : {"-c,--config FILE", "--results DIR", "--data DIR", "--section ID",
                        "--shard K/N", "-j,--jobs", "-f,--force", "-q,--quiet", "130 interrupted"})
    BOOST_TEST(run.out.find(s) != std::string::npos, s);
  BOOST_TEST(run_vaup("report --help").out.find("-o,--out DIR") != std::string::npos);
  BOOST_TEST(run_vaup("render --help").out.find("-o,--out FILE") != std::string::npos);
  BOOST_TEST(run_vaup("slurm submit --help").out.find("-n,--dry-run") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(short_options_are_the_long_ones) {
  const std::string train = "train --env offset --agent vaup-mean --trials 2 --episodes 20 --json";
  const auto a = run_vaup(train + " --jobs 1");
  const auto b = run_vaup(train + " -j 2");
  BOOST_TEST_REQUIRE(a.status == 0, a.err);
  BOOST_TEST_REQUIRE(b.status == 0, b.err);
  BOOST_TEST(nlohmann::json::parse(a.out)["final"] == nlohmann::json::parse(b.out)["final"]);
  BOOST_TEST(run_vaup("run -c /nonexistent.json").err.find("/nonexistent.json") !=
             std::string::npos);
}

// Item 1: the version and the commit come from the build, not from the current directory.
BOOST_AUTO_TEST_CASE(version_names_the_build) {
  for (const char* flag : {"--version", "-V"}) {
    const auto r = run_vaup(flag);
    BOOST_TEST_REQUIRE(r.status == 0);
    BOOST_TEST(first_line(r.out) == "vaup " VAUP_VERSION);
    BOOST_TEST(lines(r.out) == 2);
  }
  const auto r = run_vaup("--version");
  const auto second = r.out.substr(r.out.find('\n') + 1);
  // This source tree's HEAD when it is a git work tree (the binary was built from it).
  FILE* git = popen("git -C " VAUP_SOURCE_DIR " rev-parse --show-toplevel 2>/dev/null", "r");
  std::array<char, 4096> buf{};
  std::string top;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), git)) top.append(buf.data(), n);
  pclose(git);
  if (top.empty() ||
      fs::weakly_canonical(first_line(top)) != fs::weakly_canonical(VAUP_SOURCE_DIR)) {
    BOOST_TEST(second.starts_with("built outside a git work tree"), second);
    return;
  }
  git = popen("git -C " VAUP_SOURCE_DIR " rev-parse --short=12 HEAD", "r");
  std::string head;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), git)) head.append(buf.data(), n);
  pclose(git);
  BOOST_TEST(second.starts_with("git commit " + first_line(head)), second);
}

// Items 1 and 8: a run's unit files and provenance carry the build; an interrupted forced run
// resumes (it keeps what it redid) and a completed one clears its marker.
BOOST_AUTO_TEST_CASE(units_carry_the_build_and_an_interrupted_force_resumes) {
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_cli_force_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto config = dir / "tiny.json";
  std::ofstream(config) << kPolishSuite;
  const auto units = dir / "units";
  const std::string run = fmt::format("run -c {} --results {} --data {}", config.string(),
                                      units.string(), (dir / "data").string());
  const auto version = run_vaup("--version").out;
  const bool outside_git = version.find("outside a git") != std::string::npos;

  // A forced run that had started (its marker), then redid every unit before it was stopped.
  const vaup::study::ResultStore store(units);
  const auto marker = vaup::study::ForceMarker::begin(
      store,
      vaup::study::ForceMarker::selection_text({fs::canonical(config).string()}, {}, "", ""));
  BOOST_TEST_REQUIRE(fs::exists(marker.path()));
  // File times lag the clock by up to a tick: what is written within it counts as not redone.
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const auto first = run_vaup(run);
  BOOST_TEST_REQUIRE(first.status == 0, first.err);
  const int all = computed_of(first.out);
  BOOST_TEST(all > 0);

  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(units)) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    const auto j = nlohmann::json::parse(text_of(e.path()));
    if (!j.contains("identity")) continue;  // not a unit
    ++files;
    BOOST_TEST(j.at("build").at("version") == VAUP_VERSION);
    BOOST_TEST(j.at("build").at("git_commit").is_null() == outside_git);
    if (!outside_git)
      BOOST_TEST(version.find(j.at("build").at("git_commit").get<std::string>()) !=
                 std::string::npos);
  }
  BOOST_TEST(files == all);
  const auto provenance = nlohmann::json::parse(text_of(dir / "data" / "provenance.json"));
  BOOST_TEST(provenance.at("vaup_version") == VAUP_VERSION);
  BOOST_TEST(provenance.at("git_commit") ==
             (outside_git ? std::string("unknown") : commit_in(version)));

  // Run again with --force: it resumes, recomputes nothing and clears the marker.
  const auto resumed = run_vaup(run + " --force");
  BOOST_TEST_REQUIRE(resumed.status == 0, resumed.err);
  BOOST_TEST(
      resumed.err.find("resuming the forced run started " + marker.since()) != std::string::npos,
      resumed.err);
  BOOST_TEST(computed_of(resumed.out) == 0);
  BOOST_TEST(!fs::exists(marker.path()));
  // A new forced run recomputes every unit.
  const auto again = run_vaup(run + " --force");
  BOOST_TEST(computed_of(again.out) == all);
  BOOST_TEST(again.err.find("resuming") == std::string::npos);
  fs::remove_all(dir);
}

// The forced-run marker, exactly: a unit redone after the marker's start, in the same second,
// is kept; one finished before it (the same second too) is "forced" in status and the dry run;
// the marker holds the --set overrides, and one of another selection is ignored (saying so)
// and replaced by a forced run of this one.
BOOST_AUTO_TEST_CASE(the_force_marker_is_read_by_status_and_the_dry_run_and_compared_exactly) {
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_cli_marker_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto config = dir / "tiny.json";
  std::ofstream(config) << kPolishSuite;
  const auto units = dir / "units";
  const std::string on = fmt::format("-c {} --results {} --data {} --set trials=3", config.string(),
                                     units.string(), (dir / "data").string());
  const auto first = run_vaup("run " + on);
  BOOST_TEST_REQUIRE(first.status == 0, first.err);
  const int all = computed_of(first.out);
  BOOST_TEST_REQUIRE(all >= 2);

  // A forced run of this selection starts (within the second the units finished, mostly), and
  // redoes one unit: its file rewritten after the start, finished_at the start's second.
  const vaup::study::ResultStore store(units);
  const auto marker = vaup::study::ForceMarker::begin(
      store, vaup::study::ForceMarker::selection_text({fs::canonical(config).string()},
                                                      {"trials=3"}, "", ""));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  fs::path redone;
  for (const auto& e : fs::recursive_directory_iterator(units))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        !e.path().filename().string().starts_with(".")) {
      redone = e.path();
      break;
    }
  auto unit = nlohmann::json::parse(text_of(redone));
  unit["finished_at"] = marker.since();
  std::ofstream(redone) << unit.dump();
  BOOST_TEST(marker.redone(redone, marker.since()));

  const auto status = run_vaup("status " + on);
  BOOST_TEST(status.status == 1);
  BOOST_TEST(status.out.find("forced") != std::string::npos, status.out);
  BOOST_TEST(
      status.err.find(fmt::format("{} item(s) it has not redone", all - 1)) != std::string::npos,
      status.err);
  const auto dry = run_vaup("run -n --force " + on);
  BOOST_TEST(dry.out.find(fmt::format("1 cached, {} to run ({} forced)", all - 1, all - 1)) !=
                 std::string::npos,
             dry.out);
  // Another selection (without the override): the marker is not its, so nothing is forced.
  const std::string plain = fmt::format("-c {} --results {} --data {}", config.string(),
                                        units.string(), (dir / "data").string());
  const auto other = run_vaup("status " + plain + " --set trials=3 --only counts");
  BOOST_TEST(other.err.find("of another selection") != std::string::npos, other.err);
  BOOST_TEST(other.out.find("forced") == std::string::npos, other.out);

  // The forced run resumes: it redoes all but the unit redone already, and the marker goes.
  const auto resumed = run_vaup("run --force " + on);
  BOOST_TEST_REQUIRE(resumed.status == 0, resumed.err);
  BOOST_TEST(computed_of(resumed.out) == all - 1);
  BOOST_TEST(!fs::exists(marker.path()));

  // A marker of another selection is replaced by a forced run, saying so; it resumes nothing.
  vaup::study::ForceMarker::begin(store, "config=elsewhere;only=;section=");
  const auto replaced = run_vaup("run --force " + on);
  BOOST_TEST(replaced.err.find("replaced the marker of an interrupted forced run of another "
                               "selection (config=elsewhere;") != std::string::npos,
             replaced.err);
  BOOST_TEST(computed_of(replaced.out) == all);
  BOOST_TEST(!fs::exists(marker.path()));
  fs::remove_all(dir);
}

// A run checks only what it will write, and the dry run checks the same: an unwritable --data
// is the same refusal in both; a complete store that cannot be written serves a run with
// nothing to compute (a read-only bind mount, where the machine allows one); a probe file
// left by a killed process of the same pid is not in the way; the forced-run marker names the
// configs by canonical path; --force with --shard is refused with the reason.
BOOST_AUTO_TEST_CASE(a_run_checks_only_what_it_writes_and_the_dry_run_checks_the_same) {
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_cli_writes_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto config = dir / "tiny.json";
  std::ofstream(config) << kPolishSuite;
  const auto units = dir / "units";
  const std::string on = fmt::format("-c {} --results {}", config.string(), units.string());
  const auto first = run_vaup("run -q " + on + " --data " + (dir / "data").string());
  BOOST_TEST_REQUIRE(first.status == 0, first.err);

  // An unwritable --data: the dry run refuses it as the run does, with the same line.
  const std::string proc = " --data /proc/vaup-none";
  const auto real = run_vaup("run -q " + on + " --set trials=3" + proc);
  const auto dry = run_vaup("run -n " + on + " --set trials=3" + proc);
  BOOST_TEST(real.status == 2);
  BOOST_TEST(real.err ==
             "vaup: error: --data /proc/vaup-none: cannot write in /proc/vaup-none: cannot "
             "create it in /proc: No such file or directory\n");
  BOOST_TEST(dry.status == 2);
  BOOST_TEST(dry.err == real.err);
  BOOST_TEST(dry.out.empty());

  // A stale probe of this very pid (a killed vaup's, the pid come round again).
  const auto probed = run_shell(fmt::format(
      ": > {0}/.vaup-write-check-$$ && : > {1}/.vaup-write-check-$$ && exec {2} run -q {3} "
      "--data {1}",
      units.string(), (dir / "data").string(), VAUP_BINARY, on));
  BOOST_TEST(probed.status == 0, probed.err);
  int probes = 0;
  for (const auto& e : fs::directory_iterator(units))
    probes += e.path().filename().string().starts_with(".vaup-write-check-") ? 1 : 0;
  BOOST_TEST(probes == 1);  // the stale one only: the run's own probe is gone

  // The marker of `dir/tiny.json` is the marker of `dir/./tiny.json`.
  const vaup::study::ResultStore store(units);
  const auto marker = vaup::study::ForceMarker::begin(
      store,
      vaup::study::ForceMarker::selection_text({fs::canonical(config).string()}, {}, "", ""));
  const auto dotted =
      run_vaup(fmt::format("status -c {}/./tiny.json --results {}", dir.string(), units.string()));
  BOOST_TEST(dotted.status == 1);
  BOOST_TEST(dotted.out.find("forced") != std::string::npos, dotted.out);
  BOOST_TEST(dotted.err.find("of another selection") == std::string::npos, dotted.err);
  marker.complete();

  const auto sharded = run_vaup("run -q --shard 0/2 --force " + on);
  BOOST_TEST(sharded.status == 2);
  BOOST_TEST(sharded.err.find("--force with --shard: a forced run's marker can only be completed "
                              "by a run of the whole selection") != std::string::npos,
             sharded.err);
  BOOST_TEST(!fs::exists(marker.path()));

  // The store read-only: nothing to compute, so `run --no-dataset` (and a run writing its
  // dataset elsewhere) succeeds; a run that would compute is refused, its dry run too.
  const std::string mount = fmt::format("mount --bind -o ro {0} {0}", units.string());
  if (run_shell("unshare -m sh -c " + vaup::test::shell_quoted(mount + " && true")).status != 0) {
    BOOST_TEST_MESSAGE("no read-only bind mount here (unshare -m): that part is skipped");
  } else {
    const auto read_only = [&](const std::string& args) {
      return run_shell("unshare -m sh -c " + vaup::test::shell_quoted(fmt::format(
                                                 "{} && exec {} {}", mount, VAUP_BINARY, args)));
    };
    const auto cached = read_only("run " + on + " --no-dataset");
    BOOST_TEST(cached.status == 0, cached.err);
    BOOST_TEST(cached.out.find(" 0 computed") != std::string::npos, cached.out);
    const auto elsewhere = read_only("run -q " + on + " --data " + (dir / "data2").string());
    BOOST_TEST(elsewhere.status == 0, elsewhere.err);
    BOOST_TEST(fs::exists(dir / "data2" / "counts.json"));
    const std::string refusal = fmt::format(
        "vaup: error: --results {0}: cannot write in {0}: Read-only file system\n", units.string());
    const auto more = read_only("run -q " + on + " --set trials=3 --no-dataset");
    BOOST_TEST(more.status == 2);
    BOOST_TEST(more.err == refusal);
    const auto more_dry = read_only("run -n " + on + " --set trials=3 --no-dataset");
    BOOST_TEST(more_dry.status == 2);
    BOOST_TEST(more_dry.err == refusal);
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
