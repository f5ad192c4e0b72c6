#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "published/published_tables.hpp"
#include "published/raw_results.hpp"
#include "report/figure_job.hpp"
#include "report/report_dataset.hpp"

namespace vaup::report {

using published::Published;

// The report as data: the mustache context both templates render (plain UTF-8 text, every
// number already formatted, so Markdown and LaTeX show the same digits) and the figures it
// names. Built from the dataset and the published tables alone, so the same inputs give the
// same report byte for byte.
struct ReportModel {
  nlohmann::ordered_json context;
  std::vector<FigureJob> figures;
};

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

// Top-level keys, one per template partial: provenance, reproduce, text_vs_code, profiles,
// parameters, environments, section_5_1, section_5_2, section_5_3, appendix_counts,
// appendix_performance, appendix_frames, claims, conclusion, rerun; plus title, date and
// rendered (the rendering commit).
ReportModel build_report_model(const ReportInputs& data, const Published& published,
                               const ModelOptions& options = {});

}  // namespace vaup::report
