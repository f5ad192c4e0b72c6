#include "dataset/performance.hpp"

#include <fmt/format.h>

#include "dataset/csv.hpp"
#include "dataset/format.hpp"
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
           {"study", name_of(r.unit.study)},
           {"action_set", name_of(r.action_set)},
           {"agent", name_of(r.agent)},
           {"env", r.env},
           {"param", r.unit.param ? Json(name_of(*r.unit.param)) : Json(nullptr)},
           {"index", r.unit.param ? Json(r.unit.index) : Json(nullptr)},
           {"value", r.value ? Json(*r.value) : Json(nullptr)},
           {"source", r.source},
           {"settings", r.settings},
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
  r.unit = {r.section, study::StudyKind::Counts, r.action_set, r.agent, r.env, std::nullopt, -1};
  field(j, "study", r.unit.study);
  field(j, "param", r.unit.param);
  std::optional<int> index;
  field(j, "index", index);
  field(j, "value", r.value);
  if (r.unit.param.has_value() != index.has_value() || index.has_value() != r.value.has_value())
    fail_at("param", "param, index and value are all null (a unit at the defaults) or none");
  if (r.unit.param && r.unit.study != study::StudyKind::Counts)
    fail_at("param", "only a counts unit is at a setting of a sweep");
  r.unit.index = index.value_or(-1);
  field(j, "source", r.source);
  if (r.source != r.unit.label(r.value.value_or(0)))
    fail_at("source", fmt::format("'{}' names another unit than the row's keys ({})", r.source,
                                  r.unit.label(r.value.value_or(0))));
  field(j, "settings", r.settings);
  field(j, "trials", r.trials);
  field(j, "every", r.every);
  field(j, "mean", r.mean);
  field(j, "std", r.std);
  field(j, "final", r.final);
  field(j, "tallies", r.tallies);
  field(j, "stats", r.stats);
  if (r.trials < 1) fail_at("trials", "must be at least 1");
  if (r.every < 1) fail_at("every", "must be at least 1");
  if (r.every != r.settings.eval_every)
    fail_at("every",
            fmt::format("{} is not the unit's eval_every {}", r.every, r.settings.eval_every));
  if (r.mean.empty()) fail_at("mean", "an empty curve");
  if (r.std.size() != r.mean.size())
    fail_at("std", fmt::format("has {} points, mean has {}", r.std.size(), r.mean.size()));
  if (r.final.size() != static_cast<std::size_t>(r.trials))
    fail_at("final", fmt::format("has {} values, not the {} trials", r.final.size(), r.trials));
  if (r.tallies.total() != r.trials)
    fail_at("tallies", fmt::format("sums to {}, not the {} trials", r.tallies.total(), r.trials));
}

void from_json(const OrderedJson& j, PerformanceData& d) {
  read_format(j);
  field(j, "rows", d.rows);
}

std::string performance_json(const std::vector<PerformanceRow>& rows) {
  return dump(Json{{"format", kDatasetFormat}, {"rows", rows}});
}

std::string performance_csv(const std::vector<PerformanceRow>& rows) {
  auto header = unit_columns();
  for (const char* c : {"point", "episode", "mean", "std", "ddof"}) header.emplace_back(c);
  CsvWriter csv(std::move(header));
  for (const auto& r : rows) {
    const auto unit = unit_fields(r.profile, r.unit, r.value, r.trials, r.settings);
    for (std::size_t k = 0; k < r.mean.size(); ++k) {
      auto fields = unit;
      fields.push_back(std::to_string(k));
      fields.push_back(std::to_string(k * static_cast<std::size_t>(r.every)));
      fields.push_back(csv_number(r.mean[k]));
      fields.push_back(csv_number(r.std[k]));
      fields.push_back("0");  // np.std's default: the population std
      csv.row(fields);
    }
  }
  return csv.text();
}

}  // namespace vaup::dataset
