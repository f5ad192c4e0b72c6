#include "report/report_model.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dataset/tallies.hpp"
#include "report/markdown_toc.hpp"
#include "report/report_parts.hpp"

namespace vaup::report {

int best_count(std::string_view env, const agents::Tallies& t) {
  return dataset::best_outcomes(env, t);
}

std::string points(double share_difference) {
  const long p = std::lround(100 * share_difference);
  return p == 0 ? "0" : fmt::format("{:+d}", p);
}

ReportModel build_report_model(const ReportInputs& data, const published::Published& published,
                               const ModelOptions& options) {
  const DataIndex index(data, published, options.reference, options.raw);
  ReportModel m;
  auto& c = m.context;
  c["title"] = "Standing Still Is Not An Option, rebuilt";
  c["subtitle"] =
      "Chapter 5 and Appendix A of the thesis, recomputed by vaup, each result beside the "
      "published one";
  c["profile"] = index.profile();
  c["date"] =
      data.provenance.last_finished.empty() ? std::string(kNone) : data.provenance.last_finished;
  c["provenance"] = provenance_context(index);
  c["reproduce"] = reproduce_context(index, m.figures);
  c["headline"] = headline_context(index);
  c["verdicts"] = verdicts_context(index);
  c["text_vs_code"] = text_vs_code_context(index);
  c["article"] = article_context(index, data.dir);
  if (const auto& d = c["text_vs_code"]["differences"]; d.is_array() && !d.empty())
    c["article"]["text_effect"] = d.front()["effect"];
  c["differences"] = differences_context(index);
  c["profiles"] = profiles_context(index);
  c["parameters"] = parameters_context(index, options);
  c["environments"] = environments_context(m.figures);
  c["section_5_1"] = section_context(index, "5.1", m.figures);
  c["section_5_2"] = section_context(index, "5.2", m.figures);
  c["section_5_3"] = section_context(index, "5.3", m.figures);
  c["raw_data"] = raw_data_context(index);
  // Where the companion shows a section's figures: its heading's anchor on GitHub.
  for (const char* key : {"section_5_1", "section_5_2", "section_5_3"})
    if (auto& sec = c[key]; sec.contains("id") && sec.contains("title"))
      sec["anchor"] =
          github_anchor(sec["id"].get<std::string>() + ". " + sec["title"].get<std::string>());
  c["reference_streams"] = reference_streams_context(index);
  c["claims"] = claims_context(index);
  c["extensions"] = extensions_context(index, m.figures);
  c["conclusion"] = conclusion_context(index);
  c["rerun"] = rerun_context(index, options);
  c["rendered"] = {
      {"commit", options.rendered_commit.empty() ? std::string(kNone) : options.rendered_commit},
      {"dirty", options.rendered_dirty ? "yes" : "no"}};
  c["appendix_counts"] = appendix_counts_context(index);
  c["appendix_performance"] = appendix_performance_context(index);
  c["appendix_frames"] = appendix_frames_context(index, m.figures);
  return m;
}

}  // namespace vaup::report
