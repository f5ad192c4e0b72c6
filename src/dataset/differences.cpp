#include "dataset/differences.hpp"

#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

void to_json(Json& j, const DifferenceRow& r) {
  j = Json{{"name", r.name},
           {"value", r.value},
           {"profile", r.profile},
           {"action_set", name_of(r.action_set)},
           {"agent", name_of(r.agent)},
           {"env", r.env},
           {"base", r.base},
           {"switched", r.switched},
           {"base_best", r.base_best},
           {"switched_best", r.switched_best},
           {"effect", r.effect},
           {"low", r.low},
           {"high", r.high}};
}

void from_json(const OrderedJson& j, DifferenceRow& r) {
  field(j, "name", r.name);
  field(j, "value", r.value);
  read_profile(j, "profile", r.profile);
  field(j, "action_set", r.action_set);
  field(j, "agent", r.agent);
  read_level(j, "env", r.env);
  field(j, "base", r.base);
  field(j, "switched", r.switched);
  field(j, "base_best", r.base_best);
  field(j, "switched_best", r.switched_best);
  field(j, "effect", r.effect);
  field(j, "low", r.low);
  field(j, "high", r.high);
  if (r.base_best > r.base.total()) fail_at("base_best", "exceeds the base run's trials");
  if (r.switched_best > r.switched.total())
    fail_at("switched_best", "exceeds the switched run's trials");
}

void to_json(Json& j, const Differences& d) {
  j = Json{{"format", kDatasetFormat},
           {"config", d.config},
           {"seed", d.seed},
           {"trials", d.trials},
           {"rows", d.rows}};
}

void from_json(const OrderedJson& j, Differences& d) {
  read_format(j, "run `vaup differences --write` to write it again");
  field(j, "config", d.config);
  field(j, "seed", d.seed);
  field(j, "trials", d.trials);
  field(j, "rows", d.rows);
}

std::string differences_json(const Differences& d) {
  return dump(Json(d));
}

}  // namespace vaup::dataset
