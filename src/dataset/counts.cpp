#include "dataset/counts.hpp"

#include <fmt/format.h>

#include "dataset/csv.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

void to_json(Json& j, const CountsRow& r) {
  j = Json{
      {"profile", r.profile},      {"section", r.section},  {"action_set", name_of(r.action_set)},
      {"agent", name_of(r.agent)}, {"env", r.env},          {"param", name_of(r.param)},
      {"index", r.index},          {"value", r.value},      {"trials", r.trials},
      {"tallies", r.tallies},      {"settings", r.settings}};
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
  field(j, "settings", r.settings);
  if (r.trials < 1) fail_at("trials", "must be at least 1");
  if (r.tallies.total() != r.trials)
    fail_at("tallies", fmt::format("sums to {}, not the {} trials", r.tallies.total(), r.trials));
}

void from_json(const OrderedJson& j, CountsData& d) {
  read_format(j);
  field(j, "rows", d.rows);
}

std::string counts_json(const std::vector<CountsRow>& rows) {
  return dump(Json{{"format", kDatasetFormat}, {"rows", rows}});
}

std::string counts_csv(const std::vector<CountsRow>& rows) {
  auto header = unit_columns();
  for (auto o : kTallyColumns)
    header.emplace_back(agents::kOutcomeKeys[static_cast<std::size_t>(o)]);
  CsvWriter csv(std::move(header));
  for (const auto& r : rows) {
    const study::UnitAddress unit{
        r.section, study::StudyKind::Counts, r.action_set, r.agent, r.env, r.param, r.index};
    auto fields = unit_fields(r.profile, unit, r.value, r.trials, r.settings);
    for (auto o : kTallyColumns) fields.push_back(std::to_string(r.tallies[o]));
    csv.row(fields);
  }
  return csv.text();
}

}  // namespace vaup::dataset
