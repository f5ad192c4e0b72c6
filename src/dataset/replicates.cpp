#include "dataset/replicates.hpp"

#include <cmath>

#include "dataset/format.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

void to_json(OrderedJson& j, const ReplicateRun& r) {
  j = OrderedJson{
      {"source", r.source}, {"table", r.table}, {"key", r.key}, {"best", r.best}, {"n", r.n}};
  j["tallies"] = r.tallies ? OrderedJson(*r.tallies) : OrderedJson(nullptr);
}

void from_json(const OrderedJson& j, ReplicateRun& r) {
  field(j, "source", r.source);
  field(j, "table", r.table);
  field(j, "key", r.key);
  field(j, "best", r.best);
  field(j, "n", r.n);
  field(j, "tallies", r.tallies);
  if (r.n < 0 || r.best < 0 || r.best > r.n) fail_at("best", "must lie between 0 and n");
  if (r.tallies && r.tallies->total() != r.n) fail_at("tallies", "do not sum to n");
}

void to_json(OrderedJson& j, const ReplicatePair& p) {
  j = OrderedJson{{"setting", p.setting}, {"a", p.a}, {"b", p.b}, {"same_unit", p.same_unit}};
  j["p"] = p.p ? OrderedJson(*p.p) : OrderedJson(nullptr);
  j["p_holm"] = p.p_holm ? OrderedJson(*p.p_holm) : OrderedJson(nullptr);
  j["rejected"] = p.rejected;
  j["reason"] = p.reason;
}

void from_json(const OrderedJson& j, ReplicatePair& p) {
  field(j, "setting", p.setting);
  field(j, "a", p.a);
  field(j, "b", p.b);
  field(j, "same_unit", p.same_unit);
  field(j, "p", p.p);
  field(j, "p_holm", p.p_holm);
  field(j, "rejected", p.rejected);
  field(j, "reason", p.reason);
}

void to_json(OrderedJson& j, const Replicates& r) {
  j = OrderedJson{{"format", kDatasetFormat},     {"alpha", r.alpha},
                  {"sources", r.sources},         {"settings", r.settings},
                  {"same_unit", r.same_unit},     {"tested", r.tested},
                  {"below_alpha", r.below_alpha}, {"expected", r.expected},
                  {"rejected", r.rejected},       {"pairs", r.pairs}};
}

void from_json(const OrderedJson& j, Replicates& r) {
  read_format(j, "run `vaup replicates --write` to write it again");
  field(j, "alpha", r.alpha);
  field(j, "sources", r.sources);
  field(j, "settings", r.settings);
  field(j, "same_unit", r.same_unit);
  field(j, "tested", r.tested);
  field(j, "below_alpha", r.below_alpha);
  field(j, "expected", r.expected);
  field(j, "rejected", r.rejected);
  field(j, "pairs", r.pairs);
  int same = 0, tested = 0, below = 0, rejected = 0;
  for (const auto& p : r.pairs) {
    same += p.same_unit ? 1 : 0;
    tested += p.p ? 1 : 0;
    below += p.p && *p.p < r.alpha ? 1 : 0;
    rejected += p.rejected ? 1 : 0;
  }
  if (same != r.same_unit) fail_at("same_unit", "disagrees with the pairs");
  if (tested != r.tested) fail_at("tested", "disagrees with the pairs");
  if (below != r.below_alpha) fail_at("below_alpha", "disagrees with the pairs");
  if (rejected != r.rejected) fail_at("rejected", "disagrees with the pairs");
}

std::string replicates_json(const Replicates& r) {
  return dump(OrderedJson(r));
}

}  // namespace vaup::dataset
