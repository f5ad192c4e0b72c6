#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"
#include "study/build_info.hpp"
#include "study/config/suite_config.hpp"
#include "study/plan/suite_plan.hpp"
#include "study/store/result_store.hpp"
#include "study/store/store_snapshot.hpp"

namespace vaup::dataset {

// The dataset collected from the store: every row comes from a stored unit or ablation table of
// the plans (study/plan/suite_plan.hpp); a unit missing from the store is an error naming it. The
// units are read from `stored`, which must hold every unit the plans hold (stored_units makes
// one).
std::vector<CountsRow> collect_counts(const study::SuitePlans& plans,
                                      const study::StoreSnapshot& stored);
// Every counts agent (its lambda-sweep unit at the default) and every performance agent (its
// defaults unit), per section and level.
std::vector<PerformanceRow> collect_performance(const study::SuitePlans& plans,
                                                const study::StoreSnapshot& stored);
AblationData collect_ablation(const study::SuitePlans& plans, const study::ResultStore& store);
// `config_files` as given on the command line, one per suite (each read from its suite's
// file, which may lie elsewhere, e.g. a shipped default); `build` the build to
// record (the previous provenance's is kept by the caller when nothing was computed);
// `only` ("counts", "performance") counts the units --only selects, "ablation" none
// (DatasetPart).
Provenance collect_provenance(const study::SuitePlans& plans,
                              const std::vector<std::string>& config_files,
                              const study::StoreSnapshot& stored, const study::BuildInfo& build,
                              const std::string& only = {});
// Every unit the plans hold, read from `store` on `jobs` threads (study::StoreSnapshot).
study::StoreSnapshot stored_units(const study::SuitePlans& plans, const study::ResultStore& store,
                                  int jobs = 0);

struct WrittenDataset {
  int counts_rows = 0;
  int performance_rows = 0;
  int ablation_tables = 0;
  bool curves = true;  // curves.csv and performance.json's curves written
};

// What a partial dataset holds (`vaup run --section S`, `--only K`, both): those sections, and
// of them one kind of work: "counts" (the tally rows), "performance" (the curves' rows) or
// "ablation" (the tables), as `vaup run --only` selects its units (study::plan_units). Empty:
// everything; the whole dataset.
struct DatasetPart {
  std::vector<std::string> sections;
  std::string only;
  bool whole() const { return sections.empty() && only.empty(); }
};

// Writes counts.json/.csv, performance.json/.csv, curves.csv (unless the suites' "dataset":
// {"curves": false}), ablation.json and provenance.json into `data_dir` as one set (manifest.hpp).
// Suites that disagree on their dataset options throw study::ConfigError before anything is
// written. `computed_now`: units ran in this process, so the commit is the
// current one; otherwise the previous provenance's commit is kept (a cached rerun writes the
// same bytes).
WrittenDataset write_dataset(const study::SuitePlans& plans,
                             const std::vector<std::string>& config_files,
                             const study::StoreSnapshot& stored,
                             const std::filesystem::path& data_dir, bool computed_now,
                             const DatasetPart& part = {});

}  // namespace vaup::dataset
