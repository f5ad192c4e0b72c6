// The article's own parts: the authors and the repository's address, the abstract's figures and
// the headline that weighs the evidence (the strongest test first, informative rows apart from
// rows at the floor or ceiling, dependent rows counted as what they are), and the provenance of
// the extension dataset. Every number is read from the dataset (verification.json,
// shared_streams.json, claims.json, trial_exact.json, extensions-full/provenance.json); none is
// typed into a template.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "base/shell_quote.hpp"
#include "report/make_report_steps.hpp"
#include "report/report_parts.hpp"
#include "report/software.hpp"

namespace vaup::report {

namespace {

// 1234567 -> "1,234,567".
std::string article_grouped(long v) {
  std::string digits = std::to_string(v < 0 ? -v : v);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return v < 0 ? "-" + out : out;
}

// The three verdicts of a group of rows.
struct VerdictTally {
  long rows = 0, equivalent = 0, inconclusive = 0, different = 0;
  void add(const std::string& verdict) {
    ++rows;
    equivalent += verdict == "equivalent";
    inconclusive += verdict == "inconclusive";
    different += verdict == "different";
  }
};

Json tally_json(const VerdictTally& t) {
  return {{"rows", article_grouped(t.rows)},
          {"equivalent", article_grouped(t.equivalent)},
          {"inconclusive", article_grouped(t.inconclusive)},
          {"different", article_grouped(t.different)},
          {"equivalent_share",
           format_percent(static_cast<int>(t.equivalent), static_cast<int>(t.rows))}};
}

bool at_floor_or_ceiling(double share) {
  return share <= 0 || share >= 1;
}

// The code's default setting, which the λ sweep (λ = 1/1.501) and the |R| sweep (|R| = 30) both
// print: one setting in two rows.
bool default_row(const dataset::RowVerdict& r) {
  if (r.param == study::SweepParam::Lambda) return std::abs(r.value - kCodeLambda) < 1e-9;
  if (r.param == study::SweepParam::NumRewards) return std::lround(r.value) == 30;
  return false;
}

Json extension_provenance(const std::filesystem::path& dir) {
  const auto path = dir / "extensions-full" / std::string(dataset::kProvenanceFile);
  if (!std::filesystem::is_regular_file(path)) return Json{{"present", false}};
  const auto p = dataset::load_file<dataset::Provenance>(path);
  Json configs = Json::array();
  for (const auto& c : p.configs)
    configs.push_back({{"file", c.file},
                       {"name", c.name},
                       {"profile", c.profile},
                       {"seed", std::to_string(c.seed)},
                       {"hash", c.hash}});
  return {{"present", true},
          {"dir", (dir / "extensions-full").generic_string()},
          {"units", article_grouped(p.units)},
          {"trials", article_grouped(p.trials)},
          {"compute_hours", format_fixed(p.compute_seconds / 3600, 1)},
          {"git_commit", p.git_commit + (p.git_dirty ? " (with uncommitted changes)" : "")},
          {"date", p.last_finished.empty() ? std::string(kNone) : p.last_finished},
          {"engine", p.engine},
          {"fingerprint", p.code_fingerprint},
          {"configs", configs}};
}

// The software that renders the report, as a sentence's list ("A, B and C").
Json software_context() {
  Json software = Json::array();
  const auto items = rendering_software();
  for (std::size_t i = 0; i < items.size(); ++i)
    software.push_back(
        {{"name", items[i].name},
         {"version", items[i].version},
         {"sep", i + 1 == items.size() ? "" : (i + 2 == items.size() ? " and " : ", ")}});
  return software;
}

// The headline's tally rows: their equivalence verdicts by kind of row, and the
// Fisher-Freeman-Halton agreement.
Json tally_headline(const dataset::Verification& v) {
  // The strongest test first: equivalence of the best-outcome share, over every row, over the
  // rows whose published share lies strictly between 0 and 1 (informative), over those at
  // the floor or the ceiling, and over the 10-90% band.
  VerdictTally all, informative, bounded, both_bounded, band;
  std::set<std::tuple<std::string, std::string, std::string>> doubled;
  long default_rows = 0;
  for (const auto& r : v.rows) {
    const auto& verdict = r.equivalence.verdict;
    all.add(verdict);
    const double pub = r.best_share.published;
    (at_floor_or_ceiling(pub) ? bounded : informative).add(verdict);
    if (at_floor_or_ceiling(pub) && at_floor_or_ceiling(r.best_share.ours))
      both_bounded.add(verdict);
    if (pub >= 0.1 && pub <= 0.9) band.add(verdict);
    if (default_row(r)) {
      ++default_rows;
      doubled.insert({std::string(agents::agent_name(r.agent)), set_title(r.action_set), r.env});
    }
  }
  // A combination with both default rows holds one setting twice.
  const long repeated = default_rows - static_cast<long>(doubled.size());
  Json h{{"all", tally_json(all)},
         {"informative", tally_json(informative)},
         {"bounded", tally_json(bounded)},
         {"both_bounded", tally_json(both_bounded)},
         {"band", tally_json(band)},
         {"margin", fmt::format("{}", v.margin)},
         {"unique_settings", article_grouped(all.rows - repeated)},
         {"repeated_settings", article_grouped(repeated)},
         {"ffh_agreeing", article_grouped(v.overall.agreeing)},
         {"ffh_rows", article_grouped(v.overall.rows)},
         {"q", fmt::format("{}", v.q)}};
  return h;
}

// The headline's performance intervals and ablation cells, and the global test.
void add_performance_headline(const dataset::Verification& v, Json& h) {
  long judged = 0, misses = 0, extreme_misses = 0;
  for (const auto& p : v.performance) {
    if (!p.inside) continue;
    ++judged;
    misses += !*p.inside;
    extreme_misses += !*p.inside && (p.stat == "min" || p.stat == "max");
  }
  h["performance_extreme_misses"] = article_grouped(extreme_misses);
  h["performance_judged"] = article_grouped(judged);
  h["performance_misses"] = article_grouped(misses);
  // A 95% interval misses its target in 5% of cases when all is well.
  h["performance_expected"] = format_fixed(0.05 * static_cast<double>(judged), 1);
  long share_differ = 0, cells = 0;
  for (const auto& a : v.ablation) {
    ++cells;
    share_differ += a.agrees_by_share && !*a.agrees_by_share;
  }
  h["ablation_cells"] = article_grouped(cells);
  h["ablation_differ"] = article_grouped(share_differ);
  if (v.global) {
    h["global_p"] = format_fixed(v.global->combined_p, 3);
    h["excluding_zero"] = std::to_string(v.global->excluding_zero);
    h["excluding_zero_expected"] = format_fixed(v.global->excluding_zero_expected, 1);
  }
}

}  // namespace

Json article_context(const DataIndex& index, const std::filesystem::path& data_dir) {
  Json c;
  const std::string& address = repository_address();
  c["authors"] = "The vaup developers";
  c["has_repository"] = !address.empty();
  c["repository"] = address;
  c["clone"] = address.empty() ? std::string()
                               : "git clone " + base::shell_quote(address) + " vaup && cd vaup";
  c["extensions_provenance"] = extension_provenance(data_dir);
  const auto& prov = index.data().provenance;
  c["vaup_version"] = prov.vaup_version.empty() ? std::string(kNone) : prov.vaup_version;
  c["fingerprint"] = prov.code_fingerprint;
  c["software"] = software_context();

  const auto& v = index.data().verification;
  c["verified"] = v.has_value();
  if (v) {
    Json h = tally_headline(*v);
    add_performance_headline(*v, h);
    c["headline"] = h;
  }
  if (const auto& t = index.data().trial_exact)
    c["trial_exact"] = {{"runs", std::to_string(t->runs)},
                        {"identical", std::to_string(t->identical)}};
  if (const auto& s = index.data().shared_streams)
    c["streams"] = {{"pairs", std::to_string(s->published.pairs)},
                    {"identical", std::to_string(s->published.identical)},
                    {"expected", format_fixed(s->published.expected, 1)},
                    {"independent_identical", std::to_string(s->independent.identical)},
                    {"independent_pairs", std::to_string(s->independent.pairs)}};
  if (const auto& cl = index.data().claims)
    c["claims"] = {{"total", std::to_string(cl->claims.size())},
                   {"supported", std::to_string(cl->ours.supported)},
                   {"not_supported", std::to_string(cl->ours.not_supported)},
                   {"mixed", std::to_string(cl->ours.mixed)},
                   {"not_judged", std::to_string(cl->ours.not_judged)}};
  return c;
}

}  // namespace vaup::report
