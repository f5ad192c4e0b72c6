#include "dataset/trial_comparison.hpp"

#include "dataset/ids.hpp"
#include "dataset/record.hpp"

namespace vaup::dataset {

template <>
struct Record<StatisticComparison> {
  using T = StatisticComparison;
  static constexpr auto fields = std::tuple{key("stat", &T::stat),
                                            key("ours", &T::ours),
                                            key("thesis", &T::thesis),
                                            key("low", &T::low),
                                            key("high", &T::high),
                                            key("p", &T::p),
                                            key("p_adjusted", &T::p_adjusted),
                                            key("detectable", &T::detectable),
                                            key("verdict", &T::verdict),
                                            key("printed_inside", &T::printed_inside)};
};
VAUP_JSON_RECORD(OrderedJson, StatisticComparison)

template <>
struct Record<CurveComparison> {
  using T = CurveComparison;
  static constexpr auto fields = std::tuple{key("agent", &T::agent),
                                            key("action_set", &T::action_set),
                                            key("env", &T::env),
                                            key("profile", &T::profile),
                                            key("source", &T::source),
                                            key("ours_trials", &T::ours_trials),
                                            key("thesis_trials", &T::thesis_trials),
                                            key("verdict", &T::verdict),
                                            key("note", &T::note),
                                            key("distance", &T::distance),
                                            key("p", &T::p),
                                            key("p_adjusted", &T::p_adjusted),
                                            key("statistics", &T::statistics)};
};
VAUP_JSON_RECORD(OrderedJson, CurveComparison)

template <>
struct Record<TrialComparison> {
  using T = TrialComparison;
  static constexpr auto fields =
      std::tuple{key("file", &T::file),
                 key("publication", &T::publication),
                 key("alpha", &T::alpha),
                 key("margin", &T::margin),
                 key("permutations", &T::permutations),
                 key("differ", &T::differ),
                 key("equivalent", &T::equivalent),
                 key("inconclusive", &T::inconclusive),
                 key("not_judged", &T::not_judged),
                 key("printed_cells", &T::printed_cells),
                 key("printed_misses", &T::printed_misses),
                 key("printed_misses_expected", &T::printed_misses_expected),
                 key("misses_differ", &T::misses_differ),
                 key("misses_equivalent", &T::misses_equivalent),
                 key("misses_inconclusive", &T::misses_inconclusive),
                 key("tally_rows", &T::tally_rows),
                 key("tally_rows_agreeing", &T::tally_rows_agreeing),
                 key("tally_rows_differing", &T::tally_rows_differing),
                 key("curves", &T::curves)};
};
VAUP_JSON_RECORD(OrderedJson, TrialComparison)

}  // namespace vaup::dataset
