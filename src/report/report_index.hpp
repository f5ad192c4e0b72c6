#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "agents/agent_id.hpp"
#include "published/published_tables.hpp"
#include "published/raw_results.hpp"
#include "report/report_dataset.hpp"

// Shared by the parts of the report model (report_front.cpp, report_results.cpp,
// report_appendix.cpp): lookups over the dataset keyed as the report needs them, titles and
// number formats. Keys are profile, action set, agent, level, parameter and sweep index, never
// section ids, which differ between configs.
namespace vaup::report {

using study::param_name;
using study::SweepParam;

using Json = nlohmann::ordered_json;

std::string agent_title(std::string_view id);  // learners and Table 5.1's planners
std::string level_title(std::string_view env);
std::string set_title(
    gridworld::ActionSet set);  // "no-op", "action-driven", "no-op, ×3", "action-driven, king"
std::string set_caption(gridworld::ActionSet set);  // "no-op action", "action-driven"
std::string param_symbol(SweepParam p);             // "γ", "λ", "|ℛ|"
std::string format_fixed(double v, int decimals);
std::string format_percent(int part, int whole);
std::string signed_fixed(double v, int decimals);  // "+0.12", "-0.05", "0.00"
// An equivalence verdict (equivalent, inconclusive, different) as the tables print it.
std::string verdict_mark(std::string_view verdict);  // "97.3%"; "—" for an empty whole
// {"sc", "si", "sec", "sei", "text": "46/0/4/0"}, in the thesis's column order.
Json tallies_context(const agents::Tallies& t);
std::string tallies_text(const agents::Tallies& t);
// A tally row's verdict as the tables of differing rows print it: table, agent, set, level,
// setting and both tallies; each table adds its own columns of the test after these.
Json verdict_row_context(const dataset::RowVerdict& r);
inline constexpr std::string_view kNotRun = "not run";
inline constexpr std::string_view kNone = "—";

// The thesis's default λ of the code, which is the λ-sweep row the published numbers at the
// defaults come from (Table 4.1 prints 1).
using agents::kCodeLambda;

class DataIndex {
 public:
  DataIndex(const ReportInputs& data, const published::Published& published,
            const ReferenceRuns* reference = nullptr,
            std::span<const published::RawResults> raw = {});

  const ReportInputs& data() const { return data_; }
  const published::Published& published() const { return published_; }
  // Runs of the reference code; nullptr when the report has none.
  const ReferenceRuns* reference() const { return reference_; }
  // The thesis code's trials of one block in the raw results of the publication whose name is
  // `profile` (thesis-2022, paper-2023); nullptr when there are none.
  const published::RawPerformance* raw_performance(std::string_view profile, agents::AgentId agent,
                                                   gridworld::ActionSet set,
                                                   std::string_view env) const;
  // The profile the report's main results show: the verification's, else thesis-2022 when it
  // ran, else the first one in the counts.
  const std::string& profile() const { return profile_; }
  bool has_profile(std::string_view profile) const;

  // A sweep of one agent on one level, by sweep index; empty when not run.
  std::vector<const dataset::CountsRow*> sweep(std::string_view profile, gridworld::ActionSet set,
                                               std::string_view agent, std::string_view env,
                                               SweepParam param) const;
  // The defaults' run (its curve and tallies); nullptr when not run.
  const dataset::PerformanceRow* performance(std::string_view profile, gridworld::ActionSet set,
                                             std::string_view agent, std::string_view env) const;
  const dataset::AblationTableRow* ablation(std::string_view table) const;
  const dataset::RowVerdict* verified(std::string_view table, std::string_view label) const;
  const dataset::PerformanceVerdict* performance_check(std::string_view table, std::string_view env,
                                                       std::string_view stat) const;

  // The row of a published table printed for this setting (values agree to the printed three
  // decimals); nullopt when the thesis has none.
  static std::optional<std::size_t> published_row(const published::TallyTable& t, double value);
  // The published row of the code's defaults (λ = 1/1.501) for an agent on a level, and the
  // λ-sweep table it is printed in; nullptr when the thesis has none.
  const published::TallyRow* published_default(agents::AgentId agent, gridworld::ActionSet set,
                                               std::string_view env,
                                               const published::TallyTable** table = nullptr) const;

 private:
  using SweepKey =
      std::tuple<std::string, gridworld::ActionSet, std::string, std::string, SweepParam>;
  using RunKey = std::tuple<std::string, gridworld::ActionSet, std::string, std::string>;
  const ReportInputs& data_;
  const published::Published& published_;
  const ReferenceRuns* reference_;
  std::span<const published::RawResults> raw_;
  std::string profile_;
  std::map<SweepKey, std::vector<const dataset::CountsRow*>> sweeps_;
  std::map<RunKey, const dataset::PerformanceRow*> runs_;
  std::map<std::pair<std::string, std::string>, const dataset::RowVerdict*> verified_;
};

}  // namespace vaup::report
