#pragma once

// The parts of the chapter "Beyond the thesis" (report_extensions.cpp assembles them), one file
// per question, and what they share: finding runs and contrasts in the record, the chapter's
// share maps, and its wording of shares, intervals and ranges.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/tallies.hpp"
#include "gridworld/registry.hpp"
#include "report/report_parts.hpp"

namespace vaup::report::extensions {

using dataset::ContrastRole;
using dataset::ExtensionRun;
using dataset::Extensions;
inline constexpr const auto& kFour = dataset::kFourVariants;

double best_share(const ExtensionRun& r);
std::string share_text(int x, int n);
std::string interval_text(const dataset::ShareContrast& c);
// The action sets of the record, in order of first appearance.
std::vector<gridworld::ActionSet> sets_of(const Extensions& e);
const ExtensionRun* find_run(const Extensions& e, gridworld::ActionSet set, std::string_view env,
                             agents::AgentId agent, int k = 0, bool include = false,
                             double scale = 1);
// The contrast of `role` on `set` and `env` whose subject is `subject`, in `measure`.
const dataset::ShareContrast* find_contrast(const Extensions& e, dataset::ContrastRole role,
                                            gridworld::ActionSet set, std::string_view env,
                                            std::string_view subject, std::string_view measure);
std::string randn_subject(int k, bool include);
// The levels as the heat maps' columns: their titles' first three letters (the cells are
// narrow; the captions name them in full).
std::vector<std::string> level_columns();
// The chapter's heat map of shares: the five levels as columns, a share per cell on the
// sequential scale (high dark), a dot meaning `mark_title`.
figures::HeatMap share_map(std::string row_title, std::string value_title,
                           std::string mark_title = {});
// "1 of 3" style ranges of the trials a run of `runs` had: "20" or "10–20".
std::string trials_range(const std::vector<const ExtensionRun*>& runs);
// The action sets the record has no run of, by name ("noop/duplicated:2, ..."), empty when
// every set is there: the chapter names them rather than answering silently without them.
std::vector<std::string> missing_sets(const Extensions& e);
// The range of the detectable differences (ShareContrast::detectable) of the contrasts
// `pick` selects, in points: "55" or "55–62"; "> 100" where one falls short at d = 1.
std::string detectable_range(const Extensions& e,
                             const std::function<bool(const dataset::ShareContrast&)>& pick);
std::string joined(const std::vector<std::string>& parts);

// The questions, each its part of the chapter's model and its figures.
Json randn_part(const Extensions& e, std::vector<FigureJob>& figures);    // the randn subsets
Json adv_part(const Extensions& e, std::vector<FigureJob>& figures);      // the adversary
Json actions_part(const Extensions& e, std::vector<FigureJob>& figures);  // larger action sets
Json rand_part(const Extensions& e, std::vector<FigureJob>& figures);     // rand's sensitivity
Json reseed_part(const Extensions& e, const DataIndex& index, std::vector<FigureJob>& figures);

}  // namespace vaup::report::extensions
