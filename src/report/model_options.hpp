#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "published/raw_results.hpp"
#include "report/report_dataset.hpp"

namespace vaup::report {

// How the report model is built (build_report_model, report_model.hpp): a header of its own,
// so the parts of the model (report_parts.hpp) read it without including the model they make.
struct ModelOptions {
  // Where a config path of provenance.json is read (Table 4.1's "used" columns): by default as
  // recorded, relative to the current directory; the cli adds its share directory.
  std::function<std::filesystem::path(const std::filesystem::path&)> config_path =
      [](const std::filesystem::path& recorded) { return recorded; };
  // Runs of the reference code shown beside the ablation cells they concern; may be null.
  const ReferenceRuns* reference = nullptr;
  // The commit of the code that renders the report (empty: unknown) and whether its tree had
  // changes outside report/ then; the results' commit is provenance.json's.
  std::string rendered_commit;
  bool rendered_dirty = false;
  // The dataset directory as the report was given it, named with --data in the command that
  // wrote it ("How to reproduce") unless it is the default, report/data.
  std::string data_dir;
  // The thesis code's raw results (experiments/published/raw/), whose trials the performance
  // figures draw beside ours; empty: none.
  std::vector<published::RawResults> raw;
};

}  // namespace vaup::report
