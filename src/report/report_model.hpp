#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "published/published_tables.hpp"
#include "report/figure_job.hpp"
#include "report/model_options.hpp"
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

// Top-level keys, one per template partial: provenance, reproduce, text_vs_code, profiles,
// parameters, environments, section_5_1, section_5_2, section_5_3, appendix_counts,
// appendix_performance, appendix_frames, claims, conclusion, rerun; plus title, date and
// rendered (the rendering commit).
ReportModel build_report_model(const ReportInputs& data, const published::Published& published,
                               const ModelOptions& options = {});

}  // namespace vaup::report
