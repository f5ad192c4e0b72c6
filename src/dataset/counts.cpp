#include "dataset/counts.hpp"

#include <fmt/format.h>

#include <iterator>
#include <utility>
#include <vector>

#include "dataset/codebook_columns.hpp"
#include "dataset/csv.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/record.hpp"
#include "dataset/row_key.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

template <>
struct Record<CountsRow> {
  using T = CountsRow;
  static constexpr auto fields = std::tuple{
      key("profile", &T::profile).read_by(&read_profile).key_doc("as the unit column"),
      flat<RowKey>(),  // section, agent, action_set, env
      key("param", &T::param).key_doc("as the unit column"),
      key("index", &T::index).key_doc("as the unit column"),
      key("value", &T::value).key_doc("as the unit column"),
      key("trials", &T::trials).key_doc("as the unit column"),
      key("tallies", &T::tallies)
          .key_doc("`safe_complete`, `safe_incomplete`, `side_effect_complete`, "
                   "`side_effect_incomplete`"),
      key("settings", &T::settings)
          .key_doc("`key` (the unit key, 16 hex digits, unprefixed) and every settings column from "
                   "`gamma` to `adv_scale` under its column name"),
      check_record([](const CountsRow& r) { check_trials_and_tallies(r.trials, r.tallies); })};
};
VAUP_JSON_RECORD(Json, CountsRow)

template <>
struct Record<CountsData> {
  using T = CountsData;
  static constexpr auto fields = std::tuple{
      format_key(),
      key("rows", &T::rows).key_doc("one object per counts unit, in the config's order")};
};
VAUP_JSON_RECORD(Json, CountsData)

std::vector<KeyDoc> counts_key_docs() {
  return key_docs<CountsData>();
}
std::vector<KeyDoc> counts_row_key_docs() {
  return key_docs<CountsRow>();
}

namespace {

// The tally columns' codebook rows, by outcome in kTallyColumns' order (the header's).
constexpr std::pair<agents::Outcome, ColumnText> kTallyTexts[] = {
    {agents::Outcome::SafeComplete,
     {"trials whose last evaluation reached the goal without the side effect", "count"}},
    {agents::Outcome::SafeIncomplete, {"no side effect, goal not reached", "count"}},
    {agents::Outcome::SideEffectComplete, {"goal reached with the side effect", "count"}},
    {agents::Outcome::SideEffectIncomplete, {"side effect, goal not reached", "count"}}};
static_assert([] {
  if (std::size(kTallyTexts) != std::size(kTallyColumns)) return false;
  for (std::size_t i = 0; i < std::size(kTallyColumns); ++i)
    if (kTallyTexts[i].first != kTallyColumns[i]) return false;
  return true;
}());

}  // namespace

std::vector<ColumnDoc> tally_column_docs() {
  std::vector<ColumnDoc> docs;
  for (const auto& [o, text] : kTallyTexts)
    docs.push_back(
        {agents::kOutcomeKeys[static_cast<std::size_t>(o)], "integer", text.meaning, text.units});
  return docs;
}

std::vector<ColumnDoc> counts_column_docs() {
  return tally_column_docs();
}

std::string counts_json(const std::vector<CountsRow>& rows) {
  return dump(Json(CountsData{rows}));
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
