#include "dataset/differences.hpp"

#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/record.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

template <>
struct Record<DifferenceRow> {
  using T = DifferenceRow;
  static constexpr auto fields =
      std::tuple{key("name", &T::name),
                 key("value", &T::value),
                 key("profile", &T::profile).read_by(&read_profile),
                 key("action_set", &T::action_set),
                 key("agent", &T::agent),
                 key("env", &T::env).read_by(&read_level),
                 key("base", &T::base),
                 key("switched", &T::switched),
                 key("base_best", &T::base_best),
                 key("switched_best", &T::switched_best),
                 key("effect", &T::effect),
                 key("low", &T::low),
                 key("high", &T::high),
                 check_record([](const DifferenceRow& r) {
                   if (r.base_best > r.base.total())
                     fail_at("base_best", "exceeds the base run's trials");
                   if (r.switched_best > r.switched.total())
                     fail_at("switched_best", "exceeds the switched run's trials");
                 })};
};
VAUP_JSON_RECORD(Json, DifferenceRow)

template <>
struct Record<Differences> {
  using T = Differences;
  static constexpr auto fields = std::tuple{
      format_key("run `vaup differences --write` to write it again"), key("config", &T::config),
      key("seed", &T::seed), key("trials", &T::trials), key("rows", &T::rows)};
};
VAUP_JSON_RECORD(Json, Differences)

std::string differences_json(const Differences& d) {
  return dump(Json(d));
}

}  // namespace vaup::dataset
