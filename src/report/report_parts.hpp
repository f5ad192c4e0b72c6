#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "report/figure_job.hpp"
#include "report/model_options.hpp"
#include "report/report_index.hpp"

// The parts of the report model, one function per template partial; each appends the figures
// it names to `figures`. Internal to build_report_model.
namespace vaup::report {

// report_front.cpp: the chapters before the thesis's results.
Json provenance_context(const DataIndex& index);
Json reproduce_context(const DataIndex& index, std::vector<FigureJob>& figures);
Json text_vs_code_context(const DataIndex& index);
Json profiles_context(const DataIndex& index);
Json parameters_context(const DataIndex& index, const ModelOptions& options);
Json environments_context(std::vector<FigureJob>& figures);

// report_results.cpp: Sections 5.1-5.3 (table "5.1", "5.2", "5.3").
Json section_context(const DataIndex& index, std::string_view table,
                     std::vector<FigureJob>& figures);

// report_appendix.cpp: Tables A.1-A.144.
Json appendix_counts_context(const DataIndex& index);
Json appendix_performance_context(const DataIndex& index);
// report_frames.cpp: Figures A.1-A.15, the ablation's episodes (filmstrips and GIFs).
Json appendix_frames_context(const DataIndex& index, std::vector<FigureJob>& figures);

// report_verdicts.cpp: the headline over every kind of evidence and the verdicts under it.
// A headline row: what was compared, how, and how many agree, differ or cannot be judged.
struct HeadlineRow {
  std::string kind;
  std::string compared;
  std::string how;
  long agree = 0, differ = 0, cannot = 0;
  std::string means;  // what "agree" means for this kind
};
// The rows of the evidence in the dataset (engine, tallies, performance, ablation), in order.
std::vector<HeadlineRow> evidence_rows(const DataIndex& index);
Json headline_context(const DataIndex& index);
Json verdicts_context(const DataIndex& index);

// report_raw_data.cpp: the printed tables and our trials against the thesis code's raw results.
void raw_data_rows(const DataIndex& index, std::vector<HeadlineRow>& rows);
Json raw_data_context(const DataIndex& index);

// report_streams.cpp: --rng reference (trial-exact runs) and the shared-stream finding.
Json reference_streams_context(const DataIndex& index);

// report_claims.cpp: the thesis's claims judged, the conclusion and limitations, how to rerun.
Json claims_context(const DataIndex& index);
Json conclusion_context(const DataIndex& index);
Json rerun_context(const DataIndex& index, const ModelOptions& options);
// report_differences.cpp: each text-versus-code difference on its own.
Json differences_context(const DataIndex& index);
// report_extensions.cpp: the chapter "Beyond the thesis" (Figures X.1-X.5).
Json extensions_context(const DataIndex& index, std::vector<FigureJob>& figures);

// report_article.cpp: the article's authors, repository, abstract figures, weighed headline and
// the provenance of the extension dataset (data_dir/extensions-full).
Json article_context(const DataIndex& index, const std::filesystem::path& data_dir);

// How often a tally reached the outcome the thesis calls best on the level (LevelType::best).
int best_count(std::string_view env, const agents::Tallies& t);
// A difference of two shares in signed percentage points ("+12", "-3"; "0" for none).
std::string points(double share_difference);

}  // namespace vaup::report
