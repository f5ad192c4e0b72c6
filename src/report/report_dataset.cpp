#include "report/report_dataset.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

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

namespace {

// A verification record whose summary and overall counts are not those of its own rows (an
// edited file) would make the report say two things ("28 of 28" in one table, "27/28" in
// another): refused, naming the first count that differs.
void check_verification_counts(const std::filesystem::path& dir, const dataset::Verification& v) {
  const auto file = (dir / dataset::kVerificationFile).string();
  const auto refuse = [&](const std::string& key, const std::string& what) {
    throw dataset::DatasetError(fmt::format(
        "{}: key '{}': {}; the summary does not match the rows it summarises (an edited "
        "file?): run `vaup verify --write` to write it again",
        file, key, what));
  };
  int agreeing = 0;
  for (std::size_t i = 0; i < v.rows.size(); ++i) {
    const auto& r = v.rows[i];
    if (r.differs != (r.p_adjusted < v.q))
      refuse(fmt::format("rows[{}].differs", i),
             fmt::format("{} with an adjusted p of {} at q = {}", r.differs, r.p_adjusted, v.q));
    agreeing += r.differs ? 0 : 1;
  }
  if (v.overall.rows != static_cast<int>(v.rows.size()))
    refuse("overall.rows", fmt::format("{}, but it lists {} rows", v.overall.rows, v.rows.size()));
  if (v.overall.agreeing != agreeing)
    refuse("overall.agreeing",
           fmt::format("{}, but {} of its rows agree", v.overall.agreeing, agreeing));
  const double share = v.rows.empty() ? 0.0 : static_cast<double>(agreeing) / v.rows.size();
  if (std::abs(v.overall.agreement - share) > 1e-9)
    refuse("overall.agreement", fmt::format("{}, but {} of {} rows agree", v.overall.agreement,
                                            agreeing, v.rows.size()));
  for (std::size_t k = 0; k < v.summary.size(); ++k) {
    const auto& s = v.summary[k];
    int rows = 0, agree = 0;
    std::vector<std::string> differing;
    for (const auto& r : v.rows) {
      if (r.agent != s.agent || r.action_set != s.action_set) continue;
      ++rows;
      agree += r.differs ? 0 : 1;
      if (r.differs && std::find(differing.begin(), differing.end(), r.table) == differing.end())
        differing.push_back(r.table);
    }
    if (s.rows != rows)
      refuse(fmt::format("summary[{}].rows", k),
             fmt::format("{}, but it lists {} rows of that agent and action set", s.rows, rows));
    if (s.agreeing != agree)
      refuse(fmt::format("summary[{}].agreeing", k),
             fmt::format("{}, but {} of those rows agree", s.agreeing, agree));
    if (s.differing_tables != differing)
      refuse(fmt::format("summary[{}].differing_tables", k),
             "not the tables of the rows that differ");
  }
}

}  // namespace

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
  if (d.verification) check_verification_counts(dir, *d.verification);
  in.verification = std::move(d.verification);
  in.trial_exact = std::move(d.trial_exact);
  in.shared_streams = std::move(d.shared_streams);
  in.claims = std::move(d.claims);
  in.differences = std::move(d.differences);
  in.extensions = std::move(d.extensions);
  in.replicates = std::move(d.replicates);
  return in;
}

}  // namespace vaup::report
