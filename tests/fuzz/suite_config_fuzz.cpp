// Fuzz target: the suite config parser (study::parse_suite), as `vaup run --config` reads a file.
// Any input must end in a SuiteConfig or a ConfigError; another exception, a crash, undefined
// behaviour or a hang is a bug. A config that parses is also planned, when small enough to be
// quick, so the planner meets whatever the parser lets through.
#include <cstddef>
#include <cstdint>
#include <string>

#include "study/ablation/ablation_unit.hpp"
#include "study/config/config_error.hpp"
#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vaup::study::SuiteConfig c;
  try {
    c = vaup::study::parse_suite(text, "fuzz.json");
  } catch (const vaup::study::ConfigError&) {
    return 0;
  }
  std::size_t settings = c.gamma_sweep.size() + c.lambda_sweep.size() + c.num_rewards_sweep.size();
  std::size_t units = 0;
  for (const auto& sec : c.sections)
    units += sec.envs.size() * (sec.counts.size() * (settings + 1) + sec.performance.size());
  if (units <= 2000) {
    const auto planned = vaup::study::plan_units(c);
    for (const auto& u : planned) (void)u.relative_path();
    (void)vaup::study::ablation::plan_ablation_units(c, {});
  }
  return 0;
}
