#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/paths.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/config/suite_config.hpp"
#include "study/config/unit.hpp"
#include "study/plan/suite_plan.hpp"

namespace vaup::cli {

// The suites' shared dataset options (study::shared_dataset_options): configs that disagree,
// written into one dataset, are a UsageError naming both files and the key. Checked before any
// work, so a run does not compute for a dataset it cannot write.
study::DatasetOptions dataset_options(const std::vector<study::SuiteConfig>& suites);

// The suites named on the command line (paths::inputs), each with the `--set key=value` overrides
// applied (study/config/config_override.hpp), validated; a section id defined twice is a
// UsageError.
std::vector<study::SuiteConfig> load_suite_files(const std::vector<paths::Input>& files,
                                                 const std::vector<std::string>& sets = {});

// The overrides the suites were read with, as provenance.json records them ("key=<json>").
std::vector<std::string> override_texts(const std::vector<study::SuiteConfig>& suites);

// The config files the suites were read from, as paths (what --json outputs name).
std::vector<std::string> config_labels(const std::vector<study::SuiteConfig>& suites);

// Adds the repeatable `--set key=value` option to a command that reads suite configs.
void add_set_option(CLI::App* cmd, std::vector<std::string>& sets);

// The selection of work a forced run's marker holds (study::ForceMarker::selection_text): the
// canonical paths of the config files read, the suites' overrides, --only and --section.
std::string force_selection(const std::vector<study::SuiteConfig>& suites, const std::string& only,
                            const std::string& section);

// What `vaup run --only ... --section ...` would run: its units and ablation tables.
struct Selection {
  std::vector<study::Unit> units;
  std::vector<study::ablation::AblationUnit> tables;
};
// `only` is "", "counts", "performance" or "ablation"; `section` "" for all (study::select_part).
// A section of no such id, or without work of that kind, is a UsageError naming the sections.
Selection select_work(const study::SuitePlans& plans, const std::string& only,
                      const std::string& section);

}  // namespace vaup::cli
