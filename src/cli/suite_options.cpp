#include "cli/suite_options.hpp"

#include "cli/suite_selection.hpp"

namespace vaup::cli {

std::vector<paths::Input> SuiteOptions::config_files() const {
  return paths::inputs(configs, fallback);
}

std::vector<study::SuiteConfig> SuiteOptions::suites() const {
  return load_suite_files(config_files(), sets);
}

std::filesystem::path SuiteOptions::store() const {
  return paths::store(results, data, results_name);
}

std::string SuiteOptions::store_option() const {
  return paths::locate_store(results, data, results_name).placed_by;
}

void add_suite_options(CLI::App* cmd, SuiteOptions& o, const SuiteOptions::Spec& spec) {
  o.fallback = spec.fallback;
  o.results_name = spec.results_name;
  const std::string config_help = spec.config_help.empty()
                                      ? "Suite config(s) " + paths::shipped_default(spec.fallback)
                                      : spec.config_help;
  auto* config = cmd->add_option("-c,--config", o.configs, config_help);
  // One config: given twice is an error, as for an option of one value.
  if (spec.one_config) config->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  cmd->add_option("--data", o.data, spec.data_help);
  cmd->add_option(spec.results_name, o.results, spec.results_help);
  if (spec.sets) add_set_option(cmd, o.sets);
}

}  // namespace vaup::cli
