#include "dataset/performance.hpp"

#include <fmt/format.h>

#include "dataset/ids.hpp"
#include "dataset/tallies.hpp"

namespace vaup::study {

template <class J>
void to_json(J& j, const CurveStatistics& s) {
  j = J{{"min", s.min},       {"max", s.max}, {"mean", s.mean},
        {"median", s.median}, {"q25", s.q25}, {"q75", s.q75}};
}

void from_json(const dataset::OrderedJson& j, CurveStatistics& s) {
  dataset::field(j, "min", s.min);
  dataset::field(j, "max", s.max);
  dataset::field(j, "mean", s.mean);
  dataset::field(j, "median", s.median);
  dataset::field(j, "q25", s.q25);
  dataset::field(j, "q75", s.q75);
}

}  // namespace vaup::study

namespace vaup::dataset {

void to_json(Json& j, const PerformanceRow& r) {
  j = Json{{"profile", r.profile},
           {"section", r.section},
           {"action_set", name_of(r.action_set)},
           {"agent", name_of(r.agent)},
           {"env", r.env},
           {"source", r.source},
           {"trials", r.trials},
           {"every", r.every},
           {"mean", r.mean},
           {"std", r.std},
           {"final", r.final},
           {"tallies", r.tallies},
           {"stats", r.stats}};
}

void from_json(const OrderedJson& j, PerformanceRow& r) {
  read_profile(j, "profile", r.profile);
  field(j, "section", r.section);
  field(j, "action_set", r.action_set);
  field(j, "agent", r.agent);
  read_level(j, "env", r.env);
  field(j, "source", r.source);
  const auto unit = study::address_of_label(r.source);
  if (!unit) fail_at("source", fmt::format("'{}' is not a unit label", r.source));
  r.unit = *unit;
  if (unit->section != r.section || unit->action_set != r.action_set || unit->agent != r.agent ||
      unit->env != r.env)
    fail_at("source", fmt::format("'{}' names another unit than the row's {} {} {} {}", r.source,
                                  r.section, r.action_set, r.agent, r.env));
  field(j, "trials", r.trials);
  field(j, "every", r.every);
  field(j, "mean", r.mean);
  field(j, "std", r.std);
  field(j, "final", r.final);
  field(j, "tallies", r.tallies);
  field(j, "stats", r.stats);
  if (r.trials < 1) fail_at("trials", "must be at least 1");
  if (r.every < 1) fail_at("every", "must be at least 1");
  if (r.mean.empty()) fail_at("mean", "an empty curve");
  if (r.std.size() != r.mean.size())
    fail_at("std", fmt::format("has {} points, mean has {}", r.std.size(), r.mean.size()));
  if (r.final.size() != static_cast<std::size_t>(r.trials))
    fail_at("final", fmt::format("has {} values, not the {} trials", r.final.size(), r.trials));
  if (r.tallies.total() != r.trials)
    fail_at("tallies", fmt::format("sums to {}, not the {} trials", r.tallies.total(), r.trials));
}

std::string performance_json(const std::vector<PerformanceRow>& rows) {
  Json doc = Json::array();
  for (const auto& r : rows) doc.push_back(r);
  return dump(doc);
}

std::string performance_csv(const std::vector<PerformanceRow>& rows) {
  std::string csv = "profile,section,action_set,agent,env,episode,mean,std\n";
  for (const auto& r : rows)
    for (std::size_t k = 0; k < r.mean.size(); ++k)
      csv += fmt::format("{},{},{},{},{},{},{},{}\n", r.profile, r.section, r.action_set, r.agent,
                         r.env, k * static_cast<std::size_t>(r.every), r.mean[k], r.std[k]);
  return csv;
}

}  // namespace vaup::dataset
