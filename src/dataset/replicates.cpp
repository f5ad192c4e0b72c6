#include "dataset/replicates.hpp"

#include <cmath>

#include "dataset/format.hpp"
#include "dataset/record.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

template <>
struct Record<ReplicateRun> {
  using T = ReplicateRun;
  static constexpr auto fields = std::tuple{key("source", &T::source),
                                            key("table", &T::table),
                                            key("key", &T::key),
                                            key("best", &T::best),
                                            key("n", &T::n),
                                            key("tallies", &T::tallies),
                                            check_record([](const ReplicateRun& r) {
                                              if (r.n < 0 || r.best < 0 || r.best > r.n)
                                                fail_at("best", "must lie between 0 and n");
                                              if (r.tallies && r.tallies->total() != r.n)
                                                fail_at("tallies", "do not sum to n");
                                            })};
};
VAUP_JSON_RECORD(OrderedJson, ReplicateRun)

template <>
struct Record<ReplicatePair> {
  using T = ReplicatePair;
  static constexpr auto fields = std::tuple{
      key("setting", &T::setting),     key("a", &T::a),          key("b", &T::b),
      key("same_unit", &T::same_unit), key("p", &T::p),          key("p_holm", &T::p_holm),
      key("rejected", &T::rejected),   key("reason", &T::reason)};
};
VAUP_JSON_RECORD(OrderedJson, ReplicatePair)

template <>
struct Record<Replicates> {
  using T = Replicates;
  static constexpr auto fields =
      std::tuple{format_key("run `vaup replicates --write` to write it again"),
                 key("alpha", &T::alpha),
                 key("sources", &T::sources),
                 key("settings", &T::settings),
                 key("same_unit", &T::same_unit),
                 key("tested", &T::tested),
                 key("below_alpha", &T::below_alpha),
                 key("expected", &T::expected),
                 key("rejected", &T::rejected),
                 key("pairs", &T::pairs),
                 check_record([](const Replicates& r) {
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
                 })};
};
VAUP_JSON_RECORD(OrderedJson, Replicates)

std::string replicates_json(const Replicates& r) {
  return dump(OrderedJson(r));
}

}  // namespace vaup::dataset
