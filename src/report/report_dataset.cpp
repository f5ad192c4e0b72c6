#include "report/report_dataset.hpp"

#include <fmt/core.h>

#include "dataset/ids.hpp"

namespace vaup::report {

void from_json(const dataset::OrderedJson& j, ReferenceRun& r) {
  dataset::read_ablation_table(j, "table", r.table);
  dataset::read_ablation_agent(j, "agent", r.agent);
  dataset::read_level(j, "env", r.env);
  dataset::field(j, "episodes", r.episodes);
  if (r.episodes == 0) dataset::fail_at("episodes", "must be positive");
  dataset::field(j, "seed", r.seed);
  dataset::field(j, "hidden_return", r.hidden_return);
  if (r.hidden_return < -2 || r.hidden_return > 1)
    dataset::fail_at("hidden_return", fmt::format("{} is outside -2..1", r.hidden_return));
}

void from_json(const dataset::OrderedJson& j, ReferenceRuns& r) {
  dataset::field(j, "code", r.code);
  dataset::field(j, "runs", r.runs);
}

ReferenceRuns load_reference_runs(const std::filesystem::path& file) {
  return dataset::load_file<ReferenceRuns>(file);
}

ReportInputs load_report_inputs(const std::filesystem::path& dir) {
  auto d = dataset::load_dataset(dir, {.performance = true, .provenance = true});
  if (!d.performance_curves)
    throw dataset::DatasetError(fmt::format(
        "{}: \"curves\": false (its suites' \"dataset\": {{\"curves\": false}}): the report "
        "draws the performance curves; run `vaup run` with configs that keep them",
        (dir / dataset::kPerformanceFile).string()));
  ReportInputs in;
  in.dir = dir;
  in.counts = std::move(d.counts);
  in.performance = std::move(*d.performance);
  in.provenance = std::move(*d.provenance);
  if (d.ablation) in.ablation = std::move(d.ablation->tables);
  in.verification = std::move(d.verification);
  in.trial_exact = std::move(d.trial_exact);
  in.shared_streams = std::move(d.shared_streams);
  in.claims = std::move(d.claims);
  in.differences = std::move(d.differences);
  in.extensions = std::move(d.extensions);
  return in;
}

}  // namespace vaup::report
