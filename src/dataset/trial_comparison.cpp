#include "dataset/trial_comparison.hpp"

#include "dataset/ids.hpp"

namespace vaup::dataset {

namespace {

OrderedJson nullable_bool_json(const std::optional<bool>& v) {
  return v ? OrderedJson(*v) : OrderedJson();
}

}  // namespace

void to_json(OrderedJson& j, const StatisticComparison& s) {
  j = OrderedJson{{"stat", s.stat},
                  {"ours", s.ours},
                  {"thesis", s.thesis},
                  {"low", s.low},
                  {"high", s.high},
                  {"p", s.p},
                  {"p_adjusted", s.p_adjusted},
                  {"detectable", s.detectable},
                  {"verdict", s.verdict},
                  {"printed_inside", nullable_bool_json(s.printed_inside)}};
}
void from_json(const OrderedJson& j, StatisticComparison& s) {
  field(j, "stat", s.stat);
  field(j, "ours", s.ours);
  field(j, "thesis", s.thesis);
  field(j, "low", s.low);
  field(j, "high", s.high);
  field(j, "p", s.p);
  field(j, "p_adjusted", s.p_adjusted);
  field(j, "detectable", s.detectable);
  field(j, "verdict", s.verdict);
  field(j, "printed_inside", s.printed_inside);
}

void to_json(OrderedJson& j, const CurveComparison& c) {
  j = OrderedJson{{"agent", name_of(c.agent)},
                  {"action_set", name_of(c.action_set)},
                  {"env", c.env},
                  {"profile", c.profile},
                  {"source", c.source},
                  {"ours_trials", c.ours_trials},
                  {"thesis_trials", c.thesis_trials},
                  {"verdict", c.verdict},
                  {"note", c.note},
                  {"distance", c.distance},
                  {"p", c.p},
                  {"p_adjusted", c.p_adjusted},
                  {"statistics", c.statistics}};
}
void from_json(const OrderedJson& j, CurveComparison& c) {
  field(j, "agent", c.agent);
  field(j, "action_set", c.action_set);
  field(j, "env", c.env);
  field(j, "profile", c.profile);
  field(j, "source", c.source);
  field(j, "ours_trials", c.ours_trials);
  field(j, "thesis_trials", c.thesis_trials);
  field(j, "verdict", c.verdict);
  field(j, "note", c.note);
  field(j, "distance", c.distance);
  field(j, "p", c.p);
  field(j, "p_adjusted", c.p_adjusted);
  field(j, "statistics", c.statistics);
}

void to_json(OrderedJson& j, const TrialComparison& t) {
  j = OrderedJson{{"file", t.file},
                  {"publication", t.publication},
                  {"alpha", t.alpha},
                  {"margin", t.margin},
                  {"permutations", t.permutations},
                  {"differ", t.differ},
                  {"equivalent", t.equivalent},
                  {"inconclusive", t.inconclusive},
                  {"not_judged", t.not_judged},
                  {"printed_cells", t.printed_cells},
                  {"printed_misses", t.printed_misses},
                  {"printed_misses_expected", t.printed_misses_expected},
                  {"misses_differ", t.misses_differ},
                  {"misses_equivalent", t.misses_equivalent},
                  {"misses_inconclusive", t.misses_inconclusive},
                  {"tally_rows", t.tally_rows},
                  {"tally_rows_agreeing", t.tally_rows_agreeing},
                  {"tally_rows_differing", t.tally_rows_differing},
                  {"curves", t.curves}};
}
void from_json(const OrderedJson& j, TrialComparison& t) {
  field(j, "file", t.file);
  field(j, "publication", t.publication);
  field(j, "alpha", t.alpha);
  field(j, "margin", t.margin);
  field(j, "permutations", t.permutations);
  field(j, "differ", t.differ);
  field(j, "equivalent", t.equivalent);
  field(j, "inconclusive", t.inconclusive);
  field(j, "not_judged", t.not_judged);
  field(j, "printed_cells", t.printed_cells);
  field(j, "printed_misses", t.printed_misses);
  field(j, "printed_misses_expected", t.printed_misses_expected);
  field(j, "misses_differ", t.misses_differ);
  field(j, "misses_equivalent", t.misses_equivalent);
  field(j, "misses_inconclusive", t.misses_inconclusive);
  field(j, "tally_rows", t.tally_rows);
  field(j, "tally_rows_agreeing", t.tally_rows_agreeing);
  field(j, "tally_rows_differing", t.tally_rows_differing);
  field(j, "curves", t.curves);
}

}  // namespace vaup::dataset
