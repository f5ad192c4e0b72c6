#include "dataset/extensions.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "dataset/ids.hpp"
#include "dataset/record.hpp"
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

template <>
struct Record<ExtensionRun> {
  using T = ExtensionRun;
  static constexpr auto fields = std::tuple{key("action_set", &T::action_set),
                                            key("agent", &T::agent),
                                            key("env", &T::env).read_by(&read_level),
                                            key("randn_k", &T::randn_k),
                                            key("include_chosen", &T::include_chosen),
                                            key("adv_scale", &T::adv_scale),
                                            key("tallies", &T::tallies),
                                            check_record([](const ExtensionRun& r) {
                                              if (r.tallies.total() < 1)
                                                fail_at("tallies", "must count at least one trial");
                                            })};
};
VAUP_JSON_RECORD(Json, ExtensionRun)

template <>
struct Record<ShareContrast> {
  using T = ShareContrast;
  static constexpr auto fields =
      std::tuple{key("question", &T::question),
                 key("role", &T::role),
                 key("family", &T::family),
                 key("action_set", &T::action_set),
                 key("env", &T::env).read_by(&read_level),
                 key("subject", &T::subject),
                 key("against", &T::against),
                 key("measure", &T::measure),
                 key("x1", &T::x1),
                 key("n1", &T::n1),
                 key("x2", &T::x2),
                 key("n2", &T::n2),
                 key("effect", &T::effect),
                 key("low", &T::low),
                 key("high", &T::high),
                 key("level", &T::level),
                 key("clear", &T::clear),
                 key("better", &T::better),
                 key("detectable", &T::detectable),
                 check_record([](const ShareContrast& c) {
                   if (c.n1 < 1 || c.n2 < 1 || c.x1 > c.n1 || c.x2 > c.n2)
                     fail_at("n1", "counts must satisfy 0 <= x <= n, n >= 1");
                 })};
};
VAUP_JSON_RECORD(Json, ShareContrast)

template <>
struct Record<TrendTest> {
  using T = TrendTest;
  static constexpr auto fields =
      std::tuple{key("family", &T::family),
                 key("agent", &T::agent),
                 key("env", &T::env).read_by(&read_level),
                 key("measure", &T::measure),
                 key("copies", &T::copies),
                 key("x", &T::x),
                 key("n", &T::n),
                 key("z", &T::z),
                 key("p", &T::p),
                 key("level", &T::level),
                 key("clear", &T::clear),
                 check_record([](const TrendTest& t) {
                   if (t.x.size() != t.copies.size() || t.n.size() != t.copies.size())
                     fail_at("x", fmt::format("{} counts and {} trials for {} sets", t.x.size(),
                                              t.n.size(), t.copies.size()));
                 })};
};
VAUP_JSON_RECORD(Json, TrendTest)

template <>
struct Record<HomogeneityTest> {
  using T = HomogeneityTest;
  static constexpr auto fields = std::tuple{
      key("action_set", &T::action_set),
      key("agent", &T::agent),
      key("env", &T::env).read_by(&read_level),
      key("param", &T::param),
      key("settings", &T::settings),
      key("trials", &T::trials),
      key("tallies", &T::tallies),
      key("outcomes", &T::outcomes),
      key("statistic", &T::statistic),
      key("df", &T::df),
      key("p_asymptotic", &T::p_asymptotic),
      key("p_permutation", &T::p_permutation),
      key("p_adjusted", &T::p_adjusted),
      key("rejected", &T::rejected),
      key("detectable", &T::detectable),
      key("range", &T::range),
      check_record([](const HomogeneityTest& t) {
        if (static_cast<int>(t.tallies.size()) != t.settings)
          fail_at("tallies",
                  fmt::format("has {} entries, not the {} settings", t.tallies.size(), t.settings));
      })};
};
VAUP_JSON_RECORD(Json, HomogeneityTest)

template <>
struct Record<ReseedMark> {
  using T = ReseedMark;
  static constexpr auto fields = std::tuple{key("table", &T::table).read_by(&read_ablation_table),
                                            key("agent", &T::agent).read_by(&read_ablation_agent),
                                            key("env", &T::env).read_by(&read_level),
                                            key("published", &T::published),
                                            key("ours", &T::ours),
                                            key("agree", &T::agree)};
};
VAUP_JSON_RECORD(Json, ReseedMark)

template <>
struct Record<ReseedClaim> {
  using T = ReseedClaim;
  // The checks as claims.json writes them, their keys sorted as everywhere in this file.
  static void write_checks(Json& out, const std::vector<ClaimCheck>& checks) {
    out = Json::array();
    for (const auto& k : checks) {
      OrderedJson o;
      to_json(o, k);
      out.push_back(Json::parse(o.dump()));
    }
  }
  static constexpr auto fields =
      std::tuple{key("id", &T::id), key("section", &T::section), key("verdicts", &T::verdicts),
                 key("supported", &T::supported),
                 // Absent in records written before the pooled judgement: read as none.
                 key("pooled", &T::pooled).optional(),
                 key("pooled_checks", &T::pooled_checks).optional().write_by(&write_checks),
                 key("per_reseed_limit", &T::per_reseed_limit).optional()};
};
VAUP_JSON_RECORD(Json, ReseedClaim)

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

template <>
struct Record<ReseedSummary> {
  using T = ReseedSummary;
  static constexpr auto fields = std::tuple{key("claims", &T::claims),
                                            key("same_in_all", &T::same_in_all),
                                            key("same_supported", &T::same_supported),
                                            key("limited", &T::limited),
                                            key("pooled", &T::pooled),
                                            key("pooled_supported", &T::pooled_supported)};
};
VAUP_JSON_RECORD(Json, ReseedSummary)

template <>
struct Record<Extensions> {
  using T = Extensions;
  // Absent in a record from before the summary: counted from its claims.
  static void read_summary(const OrderedJson& j, std::string_view at, ReseedSummary& summary,
                           const Extensions& e) {
    if (!j.contains(at))
      summary = summarise_reseeds(e.reseed_claims);
    else
      field(j, at, summary);
  }
  static constexpr auto fields = std::tuple{
      constant_key("format", kExtensionsFormat,
                   [](const std::string& format) {
                     if (format != kExtensionsFormat)
                       fail(
                           fmt::format("'{}' is not a format this vaup reads ({}); run `vaup "
                                       "extensions --write` to write it again",
                                       format, kExtensionsFormat));
                   }),
      key("config", &T::config),
      key("seed", &T::seed),
      key("alpha", &T::alpha),
      key("margin", &T::margin),
      key("resamples", &T::resamples),
      key("claims", &T::claims),
      key("runs", &T::runs),
      key("contrasts", &T::contrasts),
      key("trends", &T::trends),
      key("homogeneity", &T::homogeneity),
      key("reseeds", &T::reseeds),
      key("reseed_trials", &T::reseed_trials),
      key("marks", &T::marks),
      key("reseed_claims", &T::reseed_claims),
      key("reseed_summary", &T::reseed_summary).read_by(&read_summary),
      check_record([](const Extensions& e) {
        if (e.reseed_summary != summarise_reseeds(e.reseed_claims))
          fail_at("reseed_summary", "disagrees with the reseed_claims it counts");
        for (const auto& m : e.marks)
          if (m.ours.size() != e.reseeds.size())
            fail_at("marks", fmt::format("{} {} {}: {} marks for {} reseeds", m.table, m.agent,
                                         m.env, m.ours.size(), e.reseeds.size()));
      })};
};
VAUP_JSON_RECORD(Json, Extensions)

std::string extensions_json(const Extensions& e) {
  return dump(Json(e));
}

}  // namespace vaup::dataset
