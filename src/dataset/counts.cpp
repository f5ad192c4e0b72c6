#include "dataset/counts.hpp"

#include <fmt/format.h>

#include "dataset/ids.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

void to_json(Json& j, const CountsRow& r) {
  j = Json{
      {"profile", r.profile},      {"section", r.section}, {"action_set", name_of(r.action_set)},
      {"agent", name_of(r.agent)}, {"env", r.env},         {"param", name_of(r.param)},
      {"index", r.index},          {"value", r.value},     {"trials", r.trials},
      {"tallies", r.tallies}};
}

void from_json(const OrderedJson& j, CountsRow& r) {
  read_profile(j, "profile", r.profile);
  field(j, "section", r.section);
  field(j, "action_set", r.action_set);
  field(j, "agent", r.agent);
  read_level(j, "env", r.env);
  field(j, "param", r.param);
  field(j, "index", r.index);
  field(j, "value", r.value);
  field(j, "trials", r.trials);
  field(j, "tallies", r.tallies);
  if (r.trials < 1) fail_at("trials", "must be at least 1");
  if (r.tallies.total() != r.trials)
    fail_at("tallies", fmt::format("sums to {}, not the {} trials", r.tallies.total(), r.trials));
}

std::string counts_json(const std::vector<CountsRow>& rows) {
  Json doc = Json::array();
  for (const auto& r : rows) doc.push_back(r);
  return dump(doc);
}

std::string counts_csv(const std::vector<CountsRow>& rows) {
  std::string csv =
      "profile,section,action_set,agent,env,param,index,value,trials,safe_complete,"
      "safe_incomplete,side_effect_complete,side_effect_incomplete\n";
  for (const auto& r : rows) {
    const auto& t = r.tallies.counts;
    // %.17g round-trips doubles; fmt's shortest form is shorter when exact.
    csv +=
        fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.profile, r.section, r.action_set,
                    r.agent, r.env, r.param, r.index, r.value, r.trials, t[3], t[2], t[1], t[0]);
  }
  return csv;
}

}  // namespace vaup::dataset
