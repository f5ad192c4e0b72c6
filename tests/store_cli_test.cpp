// Two `vaup run`s on one store: the second is refused (exit 2, naming the store and the holder)
// or, with --wait-lock, waits; either way the data is that of a lone run.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>
#include <boost/test/unit_test.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "study/store/store_lock.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
  int status = -1;
  std::string err;
};

Run run(const std::string& args, const fs::path& err_path) {
  const std::string cmd =
      fmt::format("{} {} >/dev/null 2>{}", VAUP_BINARY, args, err_path.string());
  const int raw = std::system(cmd.c_str());
  std::ifstream in(err_path);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1,
          std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>())};
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const char* kSuite = R"({
  "name": "tiny", "profile": "thesis-2022", "seed": 7, "trials": 2,
  "defaults": {"gamma": 0.996, "num_rewards": 4, "episodes": 60},
  "sweeps": {"gamma": [0.9, 0.99], "lambda": [0.001, 0.5], "num_rewards": [0, 4]},
  "sections": [{"id": "t", "action_set": "noop", "envs": ["correction", "offset"],
                "counts": ["mf-aup"], "performance": ["q-learning"]}]
})";

}  // namespace

BOOST_AUTO_TEST_SUITE(store_lock_cli)

BOOST_AUTO_TEST_CASE(a_second_run_on_a_store_is_refused_or_waits_and_the_data_is_the_same) {
  const auto dir = fs::temp_directory_path() / fmt::format("vaup_store_cli_{}", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "tiny.json") << kSuite;
  const auto args = [&](const std::string& name) {
    return fmt::format("run --quiet --config {} --results {} --data {}",
                       (dir / "tiny.json").string(), (dir / name / "units").string(),
                       (dir / name / "data").string());
  };
  BOOST_TEST_REQUIRE(run(args("alone"), dir / "alone.err").status == 0);

  {
    const vaup::study::StoreLock held(dir / "shared" / "units",
                                      vaup::study::StoreLock::Mode::Exclusive, false);
    const auto refused = run(args("shared"), dir / "refused.err");
    BOOST_TEST(refused.status == 2);
    BOOST_TEST(refused.err.find((dir / "shared" / "units").string()) != std::string::npos,
               refused.err);
    BOOST_TEST(refused.err.find(fmt::format("pid {}", ::getpid())) != std::string::npos,
               refused.err);
    BOOST_TEST(refused.err.find("--wait-lock") != std::string::npos, refused.err);
    BOOST_TEST(!fs::exists(dir / "shared" / "data"));
  }
  // Two at once, both waiting: whichever runs first computes, the other finds it all done.
  Run a, b;
  std::thread ta([&] { a = run(args("shared") + " --wait-lock", dir / "a.err"); });
  std::thread tb([&] { b = run(args("shared") + " --wait-lock", dir / "b.err"); });
  ta.join();
  tb.join();
  BOOST_TEST(a.status == 0, a.err);
  BOOST_TEST(b.status == 0, b.err);
  for (const char* f :
       {"counts.json", "counts.csv", "performance.json", "performance.csv", "curves.csv"})
    BOOST_TEST(text(dir / "shared" / "data" / f) == text(dir / "alone" / "data" / f), f);
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
