#include "dataset/verification.hpp"

#include <fmt/format.h>

#include "dataset/format.hpp"
#include "dataset/ids.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

namespace {

template <class T>
OrderedJson optional_json(const std::optional<T>& v) {
  return v ? OrderedJson(*v) : OrderedJson();
}

OrderedJson tallies_json(const agents::Tallies& t) {
  OrderedJson j;
  to_json(j, t);
  return j;
}

}  // namespace

void to_json(OrderedJson& j, const ShareComparison& s) {
  j = OrderedJson{{"ours", s.ours},
                  {"published", s.published},
                  {"difference", s.difference},
                  {"low", s.low},
                  {"high", s.high}};
}
void from_json(const OrderedJson& j, ShareComparison& s) {
  field(j, "ours", s.ours);
  field(j, "published", s.published);
  field(j, "difference", s.difference);
  field(j, "low", s.low);
  field(j, "high", s.high);
}

void to_json(OrderedJson& j, const EquivalenceRecord& e) {
  j = OrderedJson{{"verdict", e.verdict}, {"low", e.low},     {"high", e.high},
                  {"p_tost", e.p_tost},   {"mid_p", e.mid_p}, {"mdd", optional_json(e.mdd)}};
}
void from_json(const OrderedJson& j, EquivalenceRecord& e) {
  field(j, "verdict", e.verdict);
  if (e.verdict != "equivalent" && e.verdict != "inconclusive" && e.verdict != "different")
    fail_at("verdict", "expected equivalent, inconclusive or different, not " + e.verdict);
  field(j, "low", e.low);
  field(j, "high", e.high);
  field(j, "p_tost", e.p_tost);
  field(j, "mid_p", e.mid_p);
  field(j, "mdd", e.mdd);
}

void to_json(OrderedJson& j, const GlobalTestRecord& g) {
  j = OrderedJson{{"rows", g.rows},
                  {"resamples", g.resamples},
                  {"seed", g.seed},
                  {"combined", g.combined},
                  {"combined_null_mean", g.combined_null_mean},
                  {"combined_p", g.combined_p},
                  {"mean_effect", g.mean_effect},
                  {"mean_effect_p", g.mean_effect_p},
                  {"excluding_zero", g.excluding_zero},
                  {"excluding_zero_expected", g.excluding_zero_expected},
                  {"excluding_zero_p", g.excluding_zero_p}};
}
void from_json(const OrderedJson& j, GlobalTestRecord& g) {
  field(j, "rows", g.rows);
  field(j, "resamples", g.resamples);
  field(j, "seed", g.seed);
  field(j, "combined", g.combined);
  field(j, "combined_null_mean", g.combined_null_mean);
  field(j, "combined_p", g.combined_p);
  field(j, "mean_effect", g.mean_effect);
  field(j, "mean_effect_p", g.mean_effect_p);
  field(j, "excluding_zero", g.excluding_zero);
  field(j, "excluding_zero_expected", g.excluding_zero_expected);
  field(j, "excluding_zero_p", g.excluding_zero_p);
}

void to_json(OrderedJson& j, const ReferenceTraces& t) {
  j = OrderedJson{{"file", t.file},           {"levels", t.levels}, {"episodes", t.episodes},
                  {"identical", t.identical}, {"steps", t.steps},   {"differing", t.differing}};
}
void from_json(const OrderedJson& j, ReferenceTraces& t) {
  field(j, "file", t.file);
  field(j, "levels", t.levels);
  field(j, "episodes", t.episodes);
  field(j, "identical", t.identical);
  field(j, "steps", t.steps);
  field(j, "differing", t.differing);
}

void to_json(OrderedJson& j, const NotPublished& n) {
  j = OrderedJson{{"study", n.study},
                  {"section", n.section},
                  {"agent", name_of(n.agent)},
                  {"action_set", name_of(n.action_set)},
                  {"env", n.env},
                  {"param", n.param ? OrderedJson(name_of(*n.param)) : OrderedJson(nullptr)},
                  {"index", n.index ? OrderedJson(*n.index) : OrderedJson(nullptr)},
                  {"value", n.value ? OrderedJson(*n.value) : OrderedJson(nullptr)},
                  {"reason", n.reason},
                  {"differing_settings", n.differing_settings}};
}

void from_json(const OrderedJson& j, NotPublished& n) {
  field(j, "study", n.study);
  if (n.study != "counts" && n.study != "performance")
    fail_at("study", fmt::format("'{}' is neither counts nor performance", n.study));
  field(j, "section", n.section);
  field(j, "agent", n.agent);
  field(j, "action_set", n.action_set);
  read_level(j, "env", n.env);
  field(j, "param", n.param);
  field(j, "index", n.index);
  field(j, "value", n.value);
  field(j, "reason", n.reason);
  field(j, "differing_settings", n.differing_settings);
}

void to_json(OrderedJson& j, const RowVerdict& r) {
  j = OrderedJson{{"table", r.table},
                  {"section", r.section},
                  {"agent", name_of(r.agent)},
                  {"action_set", name_of(r.action_set)},
                  {"env", r.env},
                  {"param", name_of(r.param)},
                  {"label", r.label},
                  {"value", r.value},
                  {"ours", tallies_json(r.ours)},
                  {"published", tallies_json(r.published)},
                  {"p", r.p},
                  {"p_adjusted", r.p_adjusted},
                  {"differs", r.differs},
                  {"best_share", r.best_share},
                  {"equivalence", r.equivalence}};
}
void from_json(const OrderedJson& j, RowVerdict& r) {
  field(j, "table", r.table);
  field(j, "section", r.section);
  field(j, "agent", r.agent);
  field(j, "action_set", r.action_set);
  read_level(j, "env", r.env);
  field(j, "param", r.param);
  field(j, "label", r.label);
  field(j, "value", r.value);
  field(j, "ours", r.ours);
  field(j, "published", r.published);
  field(j, "p", r.p);
  field(j, "p_adjusted", r.p_adjusted);
  field(j, "differs", r.differs);
  field(j, "best_share", r.best_share);
  optional_field(j, "equivalence", r.equivalence);
}

void to_json(OrderedJson& j, const AgentSummary& s) {
  j = OrderedJson{{"agent", name_of(s.agent)},
                  {"action_set", name_of(s.action_set)},
                  {"rows", s.rows},
                  {"agreeing", s.agreeing},
                  {"differing_tables", s.differing_tables}};
}
void from_json(const OrderedJson& j, AgentSummary& s) {
  field(j, "agent", s.agent);
  field(j, "action_set", s.action_set);
  field(j, "rows", s.rows);
  field(j, "agreeing", s.agreeing);
  field(j, "differing_tables", s.differing_tables);
}

void to_json(OrderedJson& j, const Overall& o) {
  j = OrderedJson{{"rows", o.rows},
                  {"agreeing", o.agreeing},
                  {"agreement", o.agreement},
                  {"published_rows", o.published_rows}};
}
void from_json(const OrderedJson& j, Overall& o) {
  field(j, "rows", o.rows);
  field(j, "agreeing", o.agreeing);
  field(j, "agreement", o.agreement);
  field(j, "published_rows", o.published_rows);
}

void to_json(OrderedJson& j, const PerformanceVerdict& p) {
  j = OrderedJson{{"table", p.table},
                  {"section", p.section},
                  {"agent", name_of(p.agent)},
                  {"action_set", name_of(p.action_set)},
                  {"env", p.env},
                  {"stat", p.stat},
                  {"ours", p.ours},
                  {"low", optional_json(p.low)},
                  {"high", optional_json(p.high)},
                  {"pair_low", optional_json(p.pair_low)},
                  {"pair_high", optional_json(p.pair_high)},
                  {"published", p.published},
                  {"derivable", p.derivable},
                  {"note", p.note},
                  {"inside", optional_json(p.inside)},
                  {"inside_one_sample", optional_json(p.inside_one_sample)}};
}
void from_json(const OrderedJson& j, PerformanceVerdict& p) {
  field(j, "table", p.table);
  field(j, "section", p.section);
  field(j, "agent", p.agent);
  field(j, "action_set", p.action_set);
  read_level(j, "env", p.env);
  field(j, "stat", p.stat);
  field(j, "ours", p.ours);
  field(j, "low", p.low);
  field(j, "high", p.high);
  optional_field(j, "pair_low", p.pair_low);
  optional_field(j, "pair_high", p.pair_high);
  field(j, "published", p.published);
  field(j, "derivable", p.derivable);
  field(j, "note", p.note);
  field(j, "inside", p.inside);
  optional_field(j, "inside_one_sample", p.inside_one_sample);
}

void to_json(OrderedJson& j, const AblationVerdict& a) {
  j = OrderedJson{{"table", a.table},
                  {"agent", a.agent},
                  {"env", a.env},
                  {"published", a.published},
                  {"ours", optional_json(a.ours)},
                  {"share", optional_json(a.share)},
                  {"agrees", optional_json(a.agrees)},
                  {"seeds", a.seeds},
                  {"majority", optional_json(a.majority)},
                  {"agrees_by_share", optional_json(a.agrees_by_share)},
                  {"mark_probability", optional_json(a.mark_probability)},
                  {"mark_low", optional_json(a.mark_low)},
                  {"mark_high", optional_json(a.mark_high)}};
}
void from_json(const OrderedJson& j, AblationVerdict& a) {
  read_ablation_table(j, "table", a.table);
  read_ablation_agent(j, "agent", a.agent);
  read_level(j, "env", a.env);
  field(j, "published", a.published);
  field(j, "ours", a.ours);
  field(j, "share", a.share);
  field(j, "agrees", a.agrees);
  optional_field(j, "seeds", a.seeds);
  optional_field(j, "majority", a.majority);
  optional_field(j, "agrees_by_share", a.agrees_by_share);
  optional_field(j, "mark_probability", a.mark_probability);
  optional_field(j, "mark_low", a.mark_low);
  optional_field(j, "mark_high", a.mark_high);
}

void to_json(OrderedJson& j, const ProfileSummary& p) {
  j = OrderedJson{{"profile", p.profile},
                  {"agent", name_of(p.agent)},
                  {"action_set", name_of(p.action_set)},
                  {"rows", p.rows},
                  {"agreeing", p.agreeing}};
}
void from_json(const OrderedJson& j, ProfileSummary& p) {
  read_profile(j, "profile", p.profile);
  field(j, "agent", p.agent);
  field(j, "action_set", p.action_set);
  field(j, "rows", p.rows);
  field(j, "agreeing", p.agreeing);
}

PerformanceStatistics Verification::performance_statistics() const {
  for (const auto& [key, text] : method)
    if (key == "performance_statistics") return kPerformanceStatistics.by_name(text);
  return PerformanceStatistics::MeanCurve;
}

void to_json(OrderedJson& j, const Verification& v) {
  OrderedJson method = OrderedJson::object();
  for (const auto& [key, text] : v.method) method[key] = text;
  j = OrderedJson{{"format", kDatasetFormat},
                  {"dataset", v.dataset},
                  {"profile", v.profile},
                  {"threshold", v.threshold},
                  {"q", v.q},
                  {"margin", v.margin},
                  {"method", method},
                  {"rows", v.rows},
                  {"not_published", v.not_published},
                  {"summary", v.summary},
                  {"overall", v.overall},
                  {"global", optional_json(v.global)},
                  {"traces", optional_json(v.traces)},
                  {"transcription", optional_json(v.transcription)},
                  {"raw_trials", v.raw_trials},
                  {"performance", v.performance},
                  {"ablation", v.ablation},
                  {"profiles", v.profiles},
                  {"notes", v.notes}};
}

void from_json(const OrderedJson& j, Verification& v) {
  read_format(j);
  // Absent in files written before the manifest: they judged no dataset that can be named.
  v.dataset.clear();
  if (j.contains("dataset")) field(j, "dataset", v.dataset);
  read_profile(j, "profile", v.profile);
  field(j, "threshold", v.threshold);
  field(j, "q", v.q);
  optional_field(j, "margin", v.margin);
  OrderedJson method;
  if (!j.contains("method") || !j.at("method").is_object())
    fail_at("method", "expected an object of texts");
  v.method.clear();
  for (const auto& [key, text] : j.at("method").items()) {
    std::string s;
    field(j.at("method"), key, s);
    v.method.emplace_back(key, std::move(s));
  }
  try {
    v.performance_statistics();
  } catch (const std::invalid_argument& e) {
    fail_at("method.performance_statistics", e.what());
  }
  field(j, "rows", v.rows);
  field(j, "not_published", v.not_published);
  field(j, "summary", v.summary);
  field(j, "overall", v.overall);
  optional_field(j, "global", v.global);
  optional_field(j, "traces", v.traces);
  optional_field(j, "transcription", v.transcription);
  optional_field(j, "raw_trials", v.raw_trials);
  field(j, "performance", v.performance);
  field(j, "ablation", v.ablation);
  field(j, "profiles", v.profiles);
  field(j, "notes", v.notes);
}

std::string verification_json(const Verification& v) {
  return dump(OrderedJson(v));
}

}  // namespace vaup::dataset
