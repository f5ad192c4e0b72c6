#include "dataset/verification.hpp"

#include <fmt/format.h>

#include "dataset/codebook_columns.hpp"
#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/record.hpp"
#include "dataset/row_key.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

template <>
struct Record<ShareComparison> {
  using T = ShareComparison;
  static constexpr auto fields =
      std::tuple{key("ours", &T::ours), key("published", &T::published),
                 key("difference", &T::difference), key("low", &T::low), key("high", &T::high)};
};
VAUP_JSON_RECORD(OrderedJson, ShareComparison)

template <>
struct Record<EquivalenceRecord> {
  using T = EquivalenceRecord;
  static constexpr auto fields =
      std::tuple{key("verdict", &T::verdict).check_by([](const std::string& v) {
                   if (v != "equivalent" && v != "inconclusive" && v != "different")
                     fail("expected equivalent, inconclusive or different, not " + v);
                 }),
                 key("low", &T::low),
                 key("high", &T::high),
                 key("p_tost", &T::p_tost),
                 key("mid_p", &T::mid_p),
                 key("mdd", &T::mdd)};
};
VAUP_JSON_RECORD(OrderedJson, EquivalenceRecord)

template <>
struct Record<GlobalTestRecord> {
  using T = GlobalTestRecord;
  static constexpr auto fields =
      std::tuple{key("rows", &T::rows),
                 key("resamples", &T::resamples),
                 key("seed", &T::seed),
                 key("combined", &T::combined),
                 key("combined_null_mean", &T::combined_null_mean),
                 key("combined_p", &T::combined_p),
                 key("mean_effect", &T::mean_effect),
                 key("mean_effect_p", &T::mean_effect_p),
                 key("excluding_zero", &T::excluding_zero),
                 key("excluding_zero_expected", &T::excluding_zero_expected),
                 key("excluding_zero_p", &T::excluding_zero_p)};
};
VAUP_JSON_RECORD(OrderedJson, GlobalTestRecord)

template <>
struct Record<ReferenceTraces> {
  using T = ReferenceTraces;
  static constexpr auto fields = std::tuple{
      key("file", &T::file),           key("levels", &T::levels), key("episodes", &T::episodes),
      key("identical", &T::identical), key("steps", &T::steps),   key("differing", &T::differing)};
};
VAUP_JSON_RECORD(OrderedJson, ReferenceTraces)

template <>
struct Record<NotPublished> {
  using T = NotPublished;
  static constexpr auto fields =
      std::tuple{key("study", &T::study).check_by([](const std::string& s) {
                   if (s != "counts" && s != "performance")
                     fail(fmt::format("'{}' is neither counts nor performance", s));
                 }),
                 flat<RowKey>(),  // section, agent, action_set, env
                 key("param", &T::param),
                 key("index", &T::index),
                 key("value", &T::value),
                 key("reason", &T::reason),
                 key("differing_settings", &T::differing_settings)};
};
VAUP_JSON_RECORD(OrderedJson, NotPublished)

template <>
struct Record<RowVerdict> {
  using T = RowVerdict;
  static constexpr auto fields = std::tuple{key("table", &T::table),
                                            flat<RowKey>(),  // section, agent, action_set, env
                                            key("param", &T::param),
                                            key("label", &T::label),
                                            key("value", &T::value),
                                            key("ours", &T::ours),
                                            key("published", &T::published),
                                            key("p", &T::p),
                                            key("p_adjusted", &T::p_adjusted),
                                            key("differs", &T::differs),
                                            key("best_share", &T::best_share),
                                            key("equivalence", &T::equivalence).optional()};
};
VAUP_JSON_RECORD(OrderedJson, RowVerdict)

template <>
struct Record<AgentSummary> {
  using T = AgentSummary;
  static constexpr auto fields =
      std::tuple{key("agent", &T::agent), key("action_set", &T::action_set), key("rows", &T::rows),
                 key("agreeing", &T::agreeing), key("differing_tables", &T::differing_tables)};
};
VAUP_JSON_RECORD(OrderedJson, AgentSummary)

template <>
struct Record<Overall> {
  using T = Overall;
  static constexpr auto fields =
      std::tuple{key("rows", &T::rows), key("agreeing", &T::agreeing),
                 key("agreement", &T::agreement), key("published_rows", &T::published_rows)};
};
VAUP_JSON_RECORD(OrderedJson, Overall)

template <>
struct Record<PerformanceVerdict> {
  using T = PerformanceVerdict;
  static constexpr auto fields =
      std::tuple{key("table", &T::table),
                 flat<RowKey>(),  // section, agent, action_set, env
                 key("stat", &T::stat),
                 key("ours", &T::ours),
                 key("low", &T::low),
                 key("high", &T::high),
                 key("pair_low", &T::pair_low).optional(),
                 key("pair_high", &T::pair_high).optional(),
                 key("published", &T::published),
                 key("derivable", &T::derivable),
                 key("note", &T::note),
                 key("inside", &T::inside),
                 key("inside_one_sample", &T::inside_one_sample).optional()};
};
VAUP_JSON_RECORD(OrderedJson, PerformanceVerdict)

template <>
struct Record<AblationVerdict> {
  using T = AblationVerdict;
  static constexpr auto fields =
      std::tuple{key("table", &T::table).read_by(&read_ablation_table),
                 key("agent", &T::agent).read_by(&read_ablation_agent),
                 key("env", &T::env).read_by(&read_level),
                 key("published", &T::published),
                 key("ours", &T::ours),
                 key("share", &T::share),
                 key("agrees", &T::agrees),
                 key("seeds", &T::seeds).optional(),
                 key("majority", &T::majority).optional(),
                 key("agrees_by_share", &T::agrees_by_share).optional(),
                 key("mark_probability", &T::mark_probability).optional(),
                 key("mark_low", &T::mark_low).optional(),
                 key("mark_high", &T::mark_high).optional()};
};
VAUP_JSON_RECORD(OrderedJson, AblationVerdict)

template <>
struct Record<ProfileSummary> {
  using T = ProfileSummary;
  static constexpr auto fields = std::tuple{
      key("profile", &T::profile).read_by(&read_profile), key("agent", &T::agent),
      key("action_set", &T::action_set), key("rows", &T::rows), key("agreeing", &T::agreeing)};
};
VAUP_JSON_RECORD(OrderedJson, ProfileSummary)

PerformanceStatistics Verification::performance_statistics() const {
  for (const auto& [key, text] : method)
    if (key == "performance_statistics") return kPerformanceStatistics.by_name(text);
  return PerformanceStatistics::MeanCurve;
}

template <>
struct Record<Verification> {
  using T = Verification;
  // The method: an object of texts, in the order written.
  static void read_method(const OrderedJson& j, std::string_view at, Method& method) {
    if (!j.contains(at) || !j.at(at).is_object()) fail_at(at, "expected an object of texts");
    method.clear();
    for (const auto& [name, text] : j.at(at).items()) {
      std::string s;
      field(j.at(at), name, s);
      method.emplace_back(name, std::move(s));
    }
  }
  static void write_method(OrderedJson& out, const Method& method) {
    out = OrderedJson::object();
    for (const auto& [name, text] : method) out[name] = text;
  }
  static constexpr auto fields = std::tuple{
      format_key(),
      // Absent in files written before the manifest: they judged no dataset that can be named.
      key("dataset", &T::dataset)
          .optional()
          .key_doc("the `id` of the manifest of the dataset judged"),
      key("profile", &T::profile).read_by(&read_profile).key_doc("the profile judged"),
      key("threshold", &T::threshold).key_doc("the share of agreeing rows verification needs"),
      key("q", &T::q).key_doc("the Benjamini-Hochberg false discovery rate"),
      key("margin", &T::margin)
          .optional()
          .key_doc("the equivalence margin on the best-outcome share"),
      key("method", &T::method)
          .read_by(&read_method)
          .write_by(&write_method)
          .key_doc("object", "each test's description, by name"),
      check_record([](const Verification& v) {
        try {
          v.performance_statistics();
        } catch (const std::invalid_argument& e) {
          fail_at("method.performance_statistics", e.what());
        }
      }),
      key("rows", &T::rows)
          .key_doc(
              "the counts rows judged, in the thesis's order (table, printed row): tallies, p, "
              "adjusted p, `differs`, best share, equivalence"),
      key("not_published", &T::not_published)
          .key_doc(
              "rows and curves of ours the thesis prints nothing for (a custom sweep, level or "
              "agent, or settings other than the published rows': γ and |R| of Table 4.1, λ "
              "the profile's default, episodes and exploration of section 4.2, for curves the "
              "evaluation interval, the profile's code versions (`penalty_scaling`, "
              "`adv_indexing`, `adv_epsilon`, `rand_draw`), `step_limit` and `aux_rewards`, "
              "randn's `randn_k` 2 without the chosen action, `adv_scale` 1; each where it "
              "reaches the agent; the swept setting and the trials excepted): `study`, "
              "`section`, `agent`, `action_set`, `env`, `param`, `index`, `value` (null for "
              "curves), `reason` (naming each differing setting with ours and the published "
              "value), `differing_settings` (their names as in the unit columns; empty for "
              "another reason); listed, not judged"),
      key("summary", &T::summary)
          .key_doc("per agent and action set: rows judged, agreeing, differing tables"),
      key("overall", &T::overall)
          .key_doc("`rows` judged, `agreeing`, `agreement`, `published_rows`"),
      key("global", &T::global).optional().key_doc("the global test across rows"),
      key("traces", &T::traces)
          .optional()
          .key_doc("the reference engine's recorded episodes replayed"),
      key("transcription", &T::transcription)
          .optional()
          .key_doc("the printed tables against the thesis code's raw results "
                   "(`experiments/published/raw/thesis-2022.json`; null: not given): `file`, "
                   "`publication`, `commits`, `stored_columns` (the code's order of a row's "
                   "counts), `tally_tables`, `tally_tables_equal`, `reversed_tables` (printed in "
                   "the reverse of the code's row order), `performance_cells`, "
                   "`performance_cells_equal` (within `tolerance` of the raw trials' averaged "
                   "statistic), `differing` (each cell that is not: `table`, `row`, `column`, "
                   "`printed`, `raw`)"),
      key("raw_trials", &T::raw_trials)
          .optional()
          .key_doc("per raw publication (`thesis-2022`, `paper-2023`): our trials against the "
                   "thesis code's, level by level: `file`, `publication`, `alpha`, `margin`, "
                   "`permutations`, the curve verdicts counted (`differ`, `equivalent`, "
                   "`inconclusive`, `not_judged`), the printed-statistic verdicts of the same "
                   "levels (`printed_cells`, `printed_misses`, `printed_misses_expected`, and the "
                   "misses by trial verdict `misses_differ`, `misses_equivalent`, "
                   "`misses_inconclusive`), our tally rows of the publication's profile against "
                   "its raw counts by the printed tables' test (`tally_rows`, "
                   "`tally_rows_agreeing`, `tally_rows_differing`), and `curves`: per agent, "
                   "action set and level `profile`, `source` (our unit), `ours_trials`, "
                   "`thesis_trials`, `verdict`, `note`, `distance` (mean squared difference of "
                   "the mean curves), `p`, `p_adjusted` (Holm), `statistics` (per `stat` of min, "
                   "max, mean, median, q25, q75, final: `ours`, `thesis`, Welch's 90% "
                   "`low`/`high` of the difference, permutation `p`, `p_adjusted` "
                   "(Benjamini-Hochberg), `detectable` (80% power), `verdict`, `printed_inside`)"),
      key("performance", &T::performance)
          .key_doc("per published performance statistic: ours, intervals, published, `inside`"),
      key("ablation", &T::ablation)
          .key_doc("per published ablation cell: published mark, ours, share, agreement"),
      key("profiles", &T::profiles)
          .key_doc("per profile of counts.json, agent and action set: rows judged, agreeing"),
      key("notes", &T::notes).key_doc("what was skipped, and why")};
};
VAUP_JSON_RECORD(OrderedJson, Verification)

std::vector<KeyDoc> verification_key_docs() {
  return key_docs<Verification>();
}

std::string verification_json(const Verification& v) {
  return dump(OrderedJson(v));
}

}  // namespace vaup::dataset
