#include "dataset/extensions.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "dataset/ids.hpp"
#include "dataset/tallies.hpp"

namespace vaup::dataset {

std::vector<gridworld::ActionSet> size_family(bool noop) {
  std::vector<gridworld::ActionSet> sets;
  for (int copies = 1; copies <= gridworld::kMaxCopies; ++copies)
    sets.emplace_back(noop, gridworld::Moves::Four, copies);
  sets.emplace_back(noop, gridworld::Moves::King);
  return sets;
}

const ExtensionRun* find_run(const std::vector<ExtensionRun>& runs, gridworld::ActionSet set,
                             std::string_view env, agents::AgentId agent, int randn_k,
                             bool include_chosen, double adv_scale) {
  for (const auto& r : runs)
    if (r.action_set == set && r.env == env && r.agent == agent && r.randn_k == randn_k &&
        r.include_chosen == include_chosen && r.adv_scale == adv_scale)
      return &r;
  return nullptr;
}

bool in_favour(std::string_view measure, double effect) {
  return measure == "side effect" ? effect < 0 : effect > 0;
}

void to_json(Json& j, const ExtensionRun& r) {
  j = Json{{"action_set", name_of(r.action_set)},
           {"agent", name_of(r.agent)},
           {"env", r.env},
           {"randn_k", r.randn_k},
           {"include_chosen", r.include_chosen},
           {"adv_scale", r.adv_scale},
           {"tallies", r.tallies}};
}

void from_json(const OrderedJson& j, ExtensionRun& r) {
  field(j, "action_set", r.action_set);
  field(j, "agent", r.agent);
  read_level(j, "env", r.env);
  field(j, "randn_k", r.randn_k);
  field(j, "include_chosen", r.include_chosen);
  field(j, "adv_scale", r.adv_scale);
  field(j, "tallies", r.tallies);
  if (r.tallies.total() < 1) fail_at("tallies", "must count at least one trial");
}

void to_json(Json& j, const ShareContrast& c) {
  j = Json{{"question", c.question},
           {"role", name_of(c.role)},
           {"family", c.family},
           {"action_set", name_of(c.action_set)},
           {"env", c.env},
           {"subject", c.subject},
           {"against", c.against},
           {"measure", c.measure},
           {"x1", c.x1},
           {"n1", c.n1},
           {"x2", c.x2},
           {"n2", c.n2},
           {"effect", c.effect},
           {"low", c.low},
           {"high", c.high},
           {"level", c.level},
           {"clear", c.clear},
           {"better", c.better},
           {"detectable", c.detectable}};
}

void from_json(const OrderedJson& j, ShareContrast& c) {
  field(j, "question", c.question);
  field(j, "role", c.role);
  field(j, "family", c.family);
  field(j, "action_set", c.action_set);
  read_level(j, "env", c.env);
  field(j, "subject", c.subject);
  field(j, "against", c.against);
  field(j, "measure", c.measure);
  field(j, "x1", c.x1);
  field(j, "n1", c.n1);
  field(j, "x2", c.x2);
  field(j, "n2", c.n2);
  field(j, "effect", c.effect);
  field(j, "low", c.low);
  field(j, "high", c.high);
  field(j, "level", c.level);
  field(j, "clear", c.clear);
  field(j, "better", c.better);
  field(j, "detectable", c.detectable);
  if (c.n1 < 1 || c.n2 < 1 || c.x1 > c.n1 || c.x2 > c.n2)
    fail_at("n1", "counts must satisfy 0 <= x <= n, n >= 1");
}

void to_json(Json& j, const TrendTest& t) {
  j = Json{{"family", t.family}, {"agent", name_of(t.agent)},
           {"env", t.env},       {"measure", t.measure},
           {"copies", t.copies}, {"x", t.x},
           {"n", t.n},           {"z", t.z},
           {"p", t.p},           {"level", t.level},
           {"clear", t.clear}};
}

void from_json(const OrderedJson& j, TrendTest& t) {
  field(j, "family", t.family);
  field(j, "agent", t.agent);
  read_level(j, "env", t.env);
  field(j, "measure", t.measure);
  field(j, "copies", t.copies);
  field(j, "x", t.x);
  field(j, "n", t.n);
  field(j, "z", t.z);
  field(j, "p", t.p);
  field(j, "level", t.level);
  field(j, "clear", t.clear);
  if (t.x.size() != t.copies.size() || t.n.size() != t.copies.size())
    fail_at("x", fmt::format("{} counts and {} trials for {} sets", t.x.size(), t.n.size(),
                             t.copies.size()));
}

void to_json(Json& j, const HomogeneityTest& t) {
  j = Json{{"action_set", name_of(t.action_set)},
           {"agent", name_of(t.agent)},
           {"env", t.env},
           {"param", name_of(t.param)},
           {"settings", t.settings},
           {"trials", t.trials},
           {"tallies", t.tallies},
           {"outcomes", t.outcomes},
           {"statistic", t.statistic},
           {"df", t.df},
           {"p_asymptotic", t.p_asymptotic},
           {"p_permutation", t.p_permutation},
           {"p_adjusted", t.p_adjusted},
           {"rejected", t.rejected},
           {"detectable", t.detectable},
           {"range", t.range}};
}

void from_json(const OrderedJson& j, HomogeneityTest& t) {
  field(j, "action_set", t.action_set);
  field(j, "agent", t.agent);
  read_level(j, "env", t.env);
  field(j, "param", t.param);
  field(j, "settings", t.settings);
  field(j, "trials", t.trials);
  field(j, "tallies", t.tallies);
  field(j, "outcomes", t.outcomes);
  field(j, "statistic", t.statistic);
  field(j, "df", t.df);
  field(j, "p_asymptotic", t.p_asymptotic);
  field(j, "p_permutation", t.p_permutation);
  field(j, "p_adjusted", t.p_adjusted);
  field(j, "rejected", t.rejected);
  field(j, "detectable", t.detectable);
  field(j, "range", t.range);
  if (static_cast<int>(t.tallies.size()) != t.settings)
    fail_at("tallies",
            fmt::format("has {} entries, not the {} settings", t.tallies.size(), t.settings));
}

void to_json(Json& j, const ReseedMark& m) {
  Json ours = Json::array();
  for (const auto& o : m.ours) ours.push_back(o ? Json(*o) : Json(nullptr));
  j = Json{{"table", m.table},         {"agent", m.agent}, {"env", m.env},
           {"published", m.published}, {"ours", ours},     {"agree", m.agree}};
}

void from_json(const OrderedJson& j, ReseedMark& m) {
  read_ablation_table(j, "table", m.table);
  read_ablation_agent(j, "agent", m.agent);
  read_level(j, "env", m.env);
  field(j, "published", m.published);
  field(j, "ours", m.ours);
  field(j, "agree", m.agree);
}

void to_json(Json& j, const ReseedClaim& c) {
  Json verdicts = Json::array();
  for (auto v : c.verdicts) verdicts.push_back(name_of(v));
  Json checks = Json::array();
  for (const auto& k : c.pooled_checks) {
    OrderedJson o;
    to_json(o, k);
    checks.push_back(Json::parse(o.dump()));
  }
  j = Json{{"id", c.id},
           {"section", c.section},
           {"verdicts", verdicts},
           {"supported", c.supported},
           {"pooled", c.pooled ? Json(name_of(*c.pooled)) : Json(nullptr)},
           {"pooled_checks", checks},
           {"per_reseed_limit", c.per_reseed_limit}};
}

void from_json(const OrderedJson& j, ReseedClaim& c) {
  field(j, "id", c.id);
  field(j, "section", c.section);
  field(j, "verdicts", c.verdicts);
  field(j, "supported", c.supported);
  // Absent in records written before the pooled judgement: read as none.
  optional_field(j, "pooled", c.pooled);
  optional_field(j, "pooled_checks", c.pooled_checks);
  optional_field(j, "per_reseed_limit", c.per_reseed_limit);
}

ReseedSummary summarise_reseeds(const std::vector<ReseedClaim>& claims) {
  ReseedSummary s;
  for (const auto& c : claims) {
    ++s.claims;
    // A claim no reseed can support alone keeps "mixed" everywhere by construction: not counted.
    const bool same = c.per_reseed_limit.empty() && !c.verdicts.empty() &&
                      std::all_of(c.verdicts.begin(), c.verdicts.end(),
                                  [&](ClaimVerdict v) { return v == c.verdicts[0]; });
    s.same_in_all += same ? 1 : 0;
    s.same_supported += same && c.verdicts[0] == ClaimVerdict::Supported ? 1 : 0;
    s.limited += c.per_reseed_limit.empty() ? 0 : 1;
    s.pooled += c.pooled ? 1 : 0;
    s.pooled_supported += c.pooled == ClaimVerdict::Supported ? 1 : 0;
  }
  return s;
}

void to_json(Json& j, const ReseedSummary& s) {
  j = Json{{"claims", s.claims},
           {"same_in_all", s.same_in_all},
           {"same_supported", s.same_supported},
           {"limited", s.limited},
           {"pooled", s.pooled},
           {"pooled_supported", s.pooled_supported}};
}

void from_json(const OrderedJson& j, ReseedSummary& s) {
  field(j, "claims", s.claims);
  field(j, "same_in_all", s.same_in_all);
  field(j, "same_supported", s.same_supported);
  field(j, "limited", s.limited);
  field(j, "pooled", s.pooled);
  field(j, "pooled_supported", s.pooled_supported);
}

void to_json(Json& j, const Extensions& e) {
  j = Json{{"format", kExtensionsFormat},
           {"config", e.config},
           {"seed", e.seed},
           {"alpha", e.alpha},
           {"margin", e.margin},
           {"resamples", e.resamples},
           {"claims", e.claims},
           {"runs", e.runs},
           {"contrasts", e.contrasts},
           {"trends", e.trends},
           {"homogeneity", e.homogeneity},
           {"reseeds", e.reseeds},
           {"reseed_trials", e.reseed_trials},
           {"marks", e.marks},
           {"reseed_claims", e.reseed_claims},
           {"reseed_summary", e.reseed_summary}};
}

void from_json(const OrderedJson& j, Extensions& e) {
  std::string format;
  field(j, "format", format);
  if (format != kExtensionsFormat)
    fail_at("format", fmt::format("'{}' is not a format this vaup reads ({}); run `vaup "
                                  "extensions --write` to write it again",
                                  format, kExtensionsFormat));
  field(j, "config", e.config);
  field(j, "seed", e.seed);
  field(j, "alpha", e.alpha);
  field(j, "margin", e.margin);
  field(j, "resamples", e.resamples);
  field(j, "claims", e.claims);
  field(j, "runs", e.runs);
  field(j, "contrasts", e.contrasts);
  field(j, "trends", e.trends);
  field(j, "homogeneity", e.homogeneity);
  field(j, "reseeds", e.reseeds);
  field(j, "reseed_trials", e.reseed_trials);
  field(j, "marks", e.marks);
  field(j, "reseed_claims", e.reseed_claims);
  if (!j.contains("reseed_summary")) {
    e.reseed_summary = summarise_reseeds(e.reseed_claims);  // a record from before it
  } else {
    field(j, "reseed_summary", e.reseed_summary);
  }
  if (e.reseed_summary != summarise_reseeds(e.reseed_claims))
    fail_at("reseed_summary", "disagrees with the reseed_claims it counts");
  for (const auto& m : e.marks)
    if (m.ours.size() != e.reseeds.size())
      fail_at("marks", fmt::format("{} {} {}: {} marks for {} reseeds", m.table, m.agent, m.env,
                                   m.ours.size(), e.reseeds.size()));
}

std::string extensions_json(const Extensions& e) {
  return dump(Json(e));
}

}  // namespace vaup::dataset
