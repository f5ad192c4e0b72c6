#pragma once

#include <string>
#include <vector>

#include "cli/paths.hpp"
#include "study/ablation/ablation_unit.hpp"
#include "study/suite_config.hpp"
#include "study/unit.hpp"

namespace vaup::cli {

// The suites named on the command line (paths::inputs), validated; a section id defined twice
// is a UsageError.
std::vector<study::SuiteConfig> load_suite_files(const std::vector<paths::Input>& files);

// What `vaup run --only ... --section ...` would run: its units and ablation tables.
struct Selection {
  std::vector<study::Unit> units;
  std::vector<study::ablation::AblationUnit> tables;
};
// `only` is "", "counts", "performance" or "ablation"; `section` "" for all.
Selection select_work(const std::vector<study::SuiteConfig>& suites, const std::string& only,
                      const std::string& section);

}  // namespace vaup::cli
