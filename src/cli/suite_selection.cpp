#include "cli/suite_selection.hpp"

#include <fmt/format.h>

#include <iterator>
#include <set>

#include "cli/usage_error.hpp"
#include "study/config_error.hpp"

namespace vaup::cli {

std::vector<study::SuiteConfig> load_suite_files(const std::vector<paths::Input>& files,
                                                 const std::vector<std::string>& sets) {
  std::vector<study::ConfigOverride> overrides;
  try {
    overrides = study::parse_overrides(sets);
  } catch (const study::ConfigOverrideError& e) {
    throw UsageError(e.what());
  }
  std::vector<study::SuiteConfig> suites;
  std::set<std::string> sections;
  for (const auto& f : files) {
    try {
      suites.push_back(study::load_suite(f.path, overrides));
    } catch (const study::ConfigError& e) {
      throw UsageError(e.what());
    }
    for (const auto& s : suites.back().sections)
      if (!sections.insert(s.id).second)
        throw UsageError(
            fmt::format("{}: key 'sections': section '{}' is already defined by another config",
                        f.path.string(), s.id));
  }
  return suites;
}

std::vector<std::string> override_texts(const std::vector<study::SuiteConfig>& suites) {
  std::vector<std::string> out;
  if (!suites.empty())
    for (const auto& o : suites.front().overrides) out.push_back(o.text());
  return out;
}

void add_set_option(CLI::App* cmd, std::vector<std::string>& sets) {
  cmd->add_option("--set", sets,
                  "KEY=VALUE: override a config key by dotted path with a JSON value, e.g. "
                  "trials=10, defaults.gamma=0.9, 'sections[5.2].envs=[\"options\"]' "
                  "(repeatable; a bare word is a string)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

Selection select_work(const std::vector<study::SuiteConfig>& suites, const std::string& only,
                      const std::string& section) {
  study::UnitFilter filter;
  if (!only.empty() && only != "ablation")
    filter.only = only == "counts" ? study::StudyKind::Counts : study::StudyKind::Performance;
  if (!section.empty()) filter.section = section;
  Selection out;
  for (const auto& s : suites) {
    if (only != "ablation") {
      auto u = study::plan_units(s, filter);
      out.units.insert(out.units.end(), std::make_move_iterator(u.begin()),
                       std::make_move_iterator(u.end()));
    }
    if (only.empty() || only == "ablation")
      for (auto& t : study::ablation::plan_ablation_units(s, filter.section))
        out.tables.push_back(t);
  }
  if (out.units.empty() && out.tables.empty() && filter.section)
    throw UsageError(
        fmt::format("--section {}: no such section with units in the config(s)", *filter.section));
  return out;
}

}  // namespace vaup::cli
