// Fuzz target: the readers of a unit file in a store, through their public entry points:
// ResultStore::load (what `vaup run` and `status` use to decide cached or recompute) and
// find_stored_curves (what the report uses for the per-trial curves). The input is the file's
// content, for one fixed unit of a tiny suite. Any content must be loaded or refused with a
// problem; a crash, undefined behaviour or a hang is a bug, and so is a loaded result that does
// not hold the unit's trials.
//
// With VAUP_FUZZ_SEED_DIR set, LLVMFuzzerInitialize first writes a real result of that unit
// there (run by the scheduler, as `vaup run` would), so the seed corpus always matches the
// current unit format.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"
#include "study/schedule/scheduler.hpp"
#include "study/store/result_store.hpp"
#include "study/store/stored_curves.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vaup;

const char* kSuite = R"({
  "name": "fuzz", "profile": "thesis-2022", "seed": 7, "trials": 2,
  "defaults": {"gamma": 0.996, "num_rewards": 2, "episodes": 30},
  "sweeps": {"gamma": [0.9], "lambda": [0.5], "num_rewards": [2]},
  "sections": [{"id": "f", "action_set": "noop", "envs": ["offset"], "counts": ["vaup-mean"]}]
})";

const study::Unit& the_unit() {
  static const study::Unit unit = study::plan_units(study::parse_suite(kSuite, "fuzz.json"))[0];
  return unit;
}

const fs::path& store_root() {
  static const fs::path root = [] {
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    auto p = base / ("vaup-fuzz-unit-" + std::to_string(::getpid()));
    fs::remove_all(p);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(store_root(), ec);
    });
    return p;
  }();
  return root;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  if (const char* dir = std::getenv("VAUP_FUZZ_SEED_DIR")) {
    const study::ResultStore store(store_root() / "seed");
    study::RunOptions options;
    options.jobs = 1;
    options.quiet = true;
    study::run_units({the_unit()}, store, options);
    fs::create_directories(dir);
    fs::copy_file(store.path_of(the_unit()), fs::path(dir) / "generated-unit.json",
                  fs::copy_options::overwrite_existing);
    fs::remove_all(store_root() / "seed");
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& unit = the_unit();
  const study::ResultStore store(store_root());
  const fs::path path = store.path_of(unit);
  fs::create_directories(path.parent_path());
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const auto loaded = store.load(unit);
  if (loaded.result) {
    const auto trials = static_cast<std::size_t>(unit.trials);
    if (loaded.result->final.size() != trials || loaded.result->curves.size() != trials ||
        loaded.result->tallies.total() != unit.trials)
      std::abort();  // a result without the unit's trials was taken
  }
  study::CurveEntry entry;
  entry.source = unit.address();
  entry.profile = std::string(agents::rules_of(unit.spec.profile).name);
  entry.trials = unit.trials;
  // The entry's mean is the file's when it has one, so the deeper checks are reached.
  try {
    const auto j = nlohmann::json::parse(data, data + size);
    if (j.is_object() && j.contains("mean")) entry.mean = j["mean"].get<std::vector<double>>();
  } catch (const std::exception&) {
  }
  const auto found = study::find_stored_curves(store_root(), entry);
  if (!found.curves.empty() && found.curves.size() != static_cast<std::size_t>(unit.trials))
    std::abort();
  return 0;
}
