#pragma once

#include <filesystem>
#include <vector>

#include "study/result_store.hpp"
#include "study/suite_config.hpp"
#include "study/unit.hpp"

namespace vaup::study {

struct DatasetSummary {
  int counts_rows = 0;
  int performance_rows = 0;
};

// Collects the suites' results from the store into `data_dir`: counts.json, performance.json and
// their CSV twins (schema in the README). Every file is written atomically; a unit missing from
// the store is an error naming it.
DatasetSummary write_dataset(const std::vector<SuiteConfig>& suites, const ResultStore& store,
                             const std::filesystem::path& data_dir);

}  // namespace vaup::study
