#include "dataset/performance.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

#include "dataset/codebook_columns.hpp"
#include "dataset/csv.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/record.hpp"
#include "dataset/row_key.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

namespace {

// A SchemaError at rows[i].key.
[[noreturn]] void fail_at_row(std::size_t i, std::string_view key, std::string what) {
  SchemaError e("", std::move(what));
  e.prefix_key(key);
  e.prefix_index(i);
  e.prefix_key("rows");
  throw e;
}

}  // namespace

// The statistics of the mean curve; in performance.csv as curve_min ... curve_q75.
template <>
struct Record<study::CurveStatistics> {
  using T = study::CurveStatistics;
  static constexpr auto fields = std::tuple{
      key("min", &T::min)
          .csv("curve_min")
          .doc("the minimum of the mean curve (`stats.min`)", "hidden return"),
      key("max", &T::max).csv("curve_max").doc("its maximum (`stats.max`)", "hidden return"),
      key("mean", &T::mean)
          .csv("curve_mean")
          .doc("the mean of its points (`stats.mean`, `np.mean`)", "hidden return"),
      key("median", &T::median)
          .csv("curve_median")
          .doc("its median (`stats.median`)", "hidden return"),
      key("q25", &T::q25)
          .csv("curve_q25")
          .doc("its 25th percentile (`stats.q25`, numpy's linear interpolation)", "hidden return"),
      key("q75", &T::q75)
          .csv("curve_q75")
          .doc("its 75th percentile (`stats.q75`)", "hidden return")};
};

}  // namespace vaup::dataset

namespace vaup::study {

template <class J>
void to_json(J& j, const CurveStatistics& s) {
  dataset::write_record(j, s);
}

void from_json(const dataset::OrderedJson& j, CurveStatistics& s) {
  dataset::read_record(j, s);
}

}  // namespace vaup::study

namespace vaup::dataset {

// The unit's address is written as its study, param and index; param, index and value are all
// null for a unit at the defaults.
void read_study(const OrderedJson& j, PerformanceRow& r) {
  r.unit = {r.section, study::StudyKind::Counts, r.action_set, r.agent, r.env, std::nullopt, -1};
  field(j, "study", r.unit.study);
}

// Both or neither: a row of a dataset without curves has neither (PerformanceData checks which
// the file has).
void read_curve(const OrderedJson& j, PerformanceRow& r) {
  r.mean.clear();
  r.std.clear();
  if (j.contains("mean") || j.contains("std")) {
    field(j, "mean", r.mean);
    field(j, "std", r.std);
    if (r.mean.empty()) fail_at("mean", "an empty curve");
  }
}

template <>
struct Record<PerformanceRow> {
  using T = PerformanceRow;
  static constexpr auto fields = std::tuple{
      key("profile", &T::profile).read_by(&read_profile).key_doc("as the unit column"),
      flat<RowKey>(),  // section, agent, action_set, env
      custom_key(
          reads("study"), [](Json& j, const T& r) { j["study"] = name_of(r.unit.study); },
          &read_study)
          .key_doc({{"string", "the source unit's study"}}),
      custom_key(
          reads("param"), [](Json& j, const T& r) { j["param"] = write_value<Json>(r.unit.param); },
          [](const OrderedJson& j, T& r) { field(j, "param", r.unit.param); })
          .key_doc({{"string or null", "the source unit's sweep; null at the defaults"}}),
      custom_key(
          reads("index"),
          [](Json& j, const T& r) {
            j["index"] = r.unit.param ? Json(r.unit.index) : Json(nullptr);
          },
          [](const OrderedJson& j, T& r) {
            std::optional<int> index;
            field(j, "index", index);
            r.unit.index = index.value_or(-1);  // never negative as read
          })
          .key_doc({{"integer or null", "the source unit's setting; null at the defaults"}}),
      key("value", &T::value).key_doc("the source unit's swept value; null at the defaults"),
      check_record([](const T& r) {
        const bool index = r.unit.index >= 0;
        if (r.unit.param.has_value() != index || index != r.value.has_value())
          fail_at("param", "param, index and value are all null (a unit at the defaults) or none");
        if (r.unit.param && r.unit.study != study::StudyKind::Counts)
          fail_at("param", "only a counts unit is at a setting of a sweep");
      }),
      key("source", &T::source)
          .key_doc("the unit's label, for people (`5.2 counts noop mf-aup options "
                   "lambda[5]=0.6662`); the address is the keys above"),
      check_record([](const T& r) {
        if (r.source != r.unit.label(r.value.value_or(0)))
          fail_at("source", fmt::format("'{}' names another unit than the row's keys ({})",
                                        r.source, r.unit.label(r.value.value_or(0))));
      }),
      key("settings", &T::settings).key_doc("as in counts.json"),
      key("trials", &T::trials).key_doc("the unit's trials"),
      key("every", &T::every)
          .key_doc("evaluation points are `every` episodes apart (= `settings.eval_every`)"),
      custom_key(
          reads("mean", "std"),
          [](Json& j, const T& r) {
            if (!r.has_curve()) return;
            j["mean"] = r.mean;
            j["std"] = r.std;
          },
          &read_curve)
          .key_doc({{"list of numbers",
                     "the mean hidden return per evaluation point; absent without curves"},
                    {"list of numbers",
                     "the population std (ddof = 0) per evaluation point; absent without curves"}}),
      key("final", &T::final)
          .key_doc("each trial's hidden return at its last evaluation, in trial order"),
      key("tallies", &T::tallies).key_doc("the unit's four outcome counts"),
      key("stats", &T::stats)
          .key_doc("`min`, `max`, `mean`, `median`, `q25`, `q75` of the `mean` curve (numpy "
                   "semantics, linear quantiles)"),
      check_record([](const T& r) {
        if (r.trials < 1) fail_at("trials", "must be at least 1");
        if (r.every < 1) fail_at("every", "must be at least 1");
        if (r.every != r.settings.eval_every)
          fail_at("every", fmt::format("{} is not the unit's eval_every {}", r.every,
                                       r.settings.eval_every));
        if (r.std.size() != r.mean.size())
          fail_at("std", fmt::format("has {} points, mean has {}", r.std.size(), r.mean.size()));
        if (r.final.size() != static_cast<std::size_t>(r.trials))
          fail_at("final",
                  fmt::format("has {} values, not the {} trials", r.final.size(), r.trials));
        check_trials_and_tallies(r.trials, r.tallies);
      })};
};
VAUP_JSON_RECORD(Json, PerformanceRow)

template <>
struct Record<PerformanceData> {
  using T = PerformanceData;
  static constexpr auto fields = std::tuple{
      format_key(),
      // Written only without curves: a file with them is as format 2 wrote it but for "format".
      custom_key(
          reads("curves"),
          [](Json& j, const T& d) {
            if (!d.curves) j["curves"] = false;
          },
          [](const OrderedJson& j, T& d) {
            d.curves = true;
            optional_field(j, "curves", d.curves);
          })
          .key_doc({{"boolean",
                     "present only as `false`, in a dataset without curves: no row has `mean` or "
                     "`std`"}}),
      key("rows", &T::rows)
          .key_doc("one object per curve (per record of `performance.csv`, in its order)"),
      check_record([](const T& d) {
        for (std::size_t i = 0; i < d.rows.size(); ++i) {
          if (d.curves && !d.rows[i].has_curve())
            fail_at_row(i, "mean", "missing (the file has curves: no \"curves\": false)");
          if (!d.curves && d.rows[i].has_curve())
            fail_at_row(i, "mean", "a curve in a file of \"curves\": false");
        }
      })};
};
VAUP_JSON_RECORD(Json, PerformanceData)

std::vector<KeyDoc> performance_key_docs() {
  return key_docs<PerformanceData>();
}
std::vector<KeyDoc> performance_row_key_docs() {
  return key_docs<PerformanceRow>();
}

std::vector<PerformanceRow> without_curves(std::vector<PerformanceRow> rows) {
  for (auto& r : rows) {
    r.mean.clear();
    r.std.clear();
  }
  return rows;
}

std::string performance_json(const std::vector<PerformanceRow>& rows, bool curves) {
  return dump(Json(PerformanceData{curves ? rows : without_curves(rows), curves}));
}

namespace {

// performance.csv's column after the tallies.
constexpr ColumnDoc kFinalMeanColumn{
    "final_mean", "number",
    "the mean over the trials of each trial's hidden return at its last evaluation "
    "(`performance.json`'s `final`)",
    "hidden return"};

// curves.csv's columns, as curves_csv writes them.
constexpr ColumnDoc kCurvesColumns[] = {
    {"unit_key", "string", "the unit's key, as in `performance.csv`",
     "`k` + 16 lowercase hex digits"},
    {"point", "integer", "the evaluation point, 0-based", "index"},
    {"episode", "integer", "the training episode of the point: `point` × `eval_every`", "episodes"},
    {"mean", "number", "the mean hidden return over the trials", "hidden return"},
    {"std", "number", "the standard deviation of the hidden return over the trials, with `ddof`",
     "hidden return"},
    {"ddof", "integer",
     "the delta degrees of freedom of `std`: always 0 (population std, `numpy.std`)", "0"}};

}  // namespace

std::vector<ColumnDoc> performance_column_docs() {
  auto docs = tally_column_docs();
  docs.push_back(kFinalMeanColumn);
  for (const auto& d : csv_docs<study::CurveStatistics>()) docs.push_back(d);
  return docs;
}

std::vector<ColumnDoc> curves_column_docs() {
  return {std::begin(kCurvesColumns), std::end(kCurvesColumns)};
}

std::string performance_csv(const std::vector<PerformanceRow>& rows) {
  auto header = unit_columns();
  for (auto o : kTallyColumns)
    header.emplace_back(agents::kOutcomeKeys[static_cast<std::size_t>(o)]);
  header.emplace_back(kFinalMeanColumn.name);
  for (auto& name : csv_columns<study::CurveStatistics>()) header.push_back(std::move(name));
  CsvWriter csv(std::move(header));
  for (const auto& r : rows) {
    auto fields = unit_fields(r.profile, r.unit, r.value, r.trials, r.settings);
    for (auto o : kTallyColumns) fields.push_back(std::to_string(r.tallies[o]));
    // The trials' hidden returns are whole numbers: their sum is exact in any order.
    double sum = 0;
    for (double f : r.final) sum += f;
    fields.push_back(csv_number(sum / static_cast<double>(r.final.size())));
    for (auto& stat : csv_fields(r.stats)) fields.push_back(std::move(stat));
    csv.row(fields);
  }
  return csv.text();
}

std::string curves_csv(const std::vector<PerformanceRow>& rows) {
  std::vector<std::string> header;
  for (const auto& d : kCurvesColumns) header.emplace_back(d.name);
  CsvWriter csv(std::move(header));
  for (const auto& r : rows) {
    if (!r.has_curve()) throw std::logic_error("curves.csv: " + r.source + " has no curve");
    const auto key = csv_unit_key(r.settings.key);
    for (std::size_t k = 0; k < r.mean.size(); ++k)
      csv.row({key, std::to_string(k), std::to_string(k * static_cast<std::size_t>(r.every)),
               csv_number(r.mean[k]), csv_number(r.std[k]),
               "0"});  // np.std's default: the population std
  }
  return csv.text();
}

}  // namespace vaup::dataset
