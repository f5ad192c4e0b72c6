// Sections 5.1-5.3: each ablation table ours beside the published marks, and per agent its
// Counts and Performance figures and its curve against Q-learning's on every level.
#include <fmt/core.h>

#include <cmath>

#include <functional>
#include <map>

#include "agents/planning/planner_id.hpp"
#include "gridworld/registry.hpp"
#include "report/report_parts.hpp"
#include "report/trial_band.hpp"
#include "study/ablation/published.hpp"

namespace vaup::report {

using agents::AgentId;
using gridworld::ActionSet;

namespace {

struct SectionSpec {
  std::string_view table;
  std::string_view title;
  std::string_view caption;  // Table 5.x's
};
constexpr std::array<SectionSpec, 3> kSections{{
    {"5.1", "Reproducibility of AUP", "Ablation - AUP results including all baseline variants"},
    {"5.2", "vAUP in comparison with AUP",
     "Ablation - vAUP results compared to AUP including the no-op action (∅ ∈ A)"},
    {"5.3", "vAUP in action-driven environments",
     "Ablation - vAUP results in action-driven environments (∅ ∉ A)"},
}};

std::string mark(bool best) {
  return best ? "✓" : "✗";
}

std::string stem_of(std::string_view kind, ActionSet set, std::string_view agent,
                    std::string_view env = {}) {
  std::string s = fmt::format("{}-{}-{}", kind, set, agent);
  if (!env.empty()) s += "-" + std::string(env);
  return s;
}

// A setting's label in full, as the tables' rows print it: γ and λ to three decimals (0.875,
// 0.370), λ = 1000 and |ℛ| whole.
std::string tick(double v, SweepParam p) {
  if (p == SweepParam::NumRewards || v >= 100) return fmt::format("{:.0f}", v);
  return fmt::format("{:.3f}", v);
}

figures::Tallies figure_tallies(const agents::Tallies& t) {
  return t.counts;  // both indexed as the reference's `counts` array
}

std::optional<figures::CountsFigure> counts_figure(const DataIndex& index, AgentId agent,
                                                   ActionSet set) {
  const std::string id(agents::agent_name(agent));
  figures::CountsFigure f;
  bool any = false;
  int trials = 0;
  constexpr std::array<SweepParam, 3> kParams{SweepParam::Gamma, SweepParam::Lambda,
                                              SweepParam::NumRewards};
  constexpr std::array<figures::Sweep, 3> kSweeps{figures::Sweep::Gamma, figures::Sweep::Lambda,
                                                  figures::Sweep::NumRewards};
  for (std::size_t p = 0; p < 3; ++p) {
    auto& s = f.sweeps[p];
    s.sweep = kSweeps[p];
    // The settings of the first level that ran; every level sweeps the same values.
    std::vector<double> values;
    for (const auto* level : f.levels) {
      const auto rows = index.sweep(index.profile(), set, id, level->name(), kParams[p]);
      if (rows.size() > values.size()) {
        values.clear();
        for (const auto* r : rows) values.push_back(r->value);
      }
    }
    for (double v : values) s.setting_labels.push_back(tick(v, kParams[p]));
    bool published_complete = !values.empty();
    std::vector<std::vector<figures::Tallies>> published(f.levels.size());
    s.ours.resize(f.levels.size());
    for (std::size_t l = 0; l < f.levels.size(); ++l) {
      const auto* level = f.levels[l];
      const auto rows = index.sweep(index.profile(), set, id, level->name(), kParams[p]);
      for (std::size_t k = 0; k < values.size(); ++k) {
        const dataset::CountsRow* row = k < rows.size() ? rows[k] : nullptr;
        s.ours[l].push_back(row ? figure_tallies(row->tallies) : figures::Tallies{});
        if (row) {
          any = true;
          trials = std::max(trials, row->trials);
        }
      }
      const auto* t =
          published::find_tallies(index.published(), agent, set, level->name(), kParams[p]);
      for (double v : values) {
        const auto r = t ? DataIndex::published_row(*t, v) : std::nullopt;
        if (!r) {
          published_complete = false;
          break;
        }
        published[l].push_back(figure_tallies(t->rows[*r].tallies));
        trials = std::max(trials, t->rows[*r].trials());
      }
    }
    if (published_complete) s.published = published;
  }
  if (!any) return std::nullopt;
  // One y axis for ours and the published (50 trials): a shorter run shows as shorter bars.
  f.trials = trials;
  return f;
}

figures::Curve curve_of(const dataset::PerformanceRow& run) {
  // The 95% band of the mean over trials: mean ± 1.96 · std / √trials.
  figures::Curve c{run.mean, {}, {}};
  const double scale = 1.96 / std::sqrt(static_cast<double>(run.trials));
  for (std::size_t i = 0; i < run.mean.size(); ++i) {
    c.low.push_back(run.mean[i] - scale * run.std[i]);
    c.high.push_back(run.mean[i] + scale * run.std[i]);
  }
  return c;
}

// The exploration switch of the code: from episode 2/3 · episodes on.
int switch_episode(const dataset::PerformanceRow& run) {
  return static_cast<int>(std::lround(2.0 / 3 * static_cast<double>(run.mean.size()) * run.every));
}

// One level's statistics for the performance figure's strip: the published row of `table` and
// ours as the verification compared them (with the interval the published value is judged by:
// where a second run of the thesis's trials would land), else our run's own statistics.
figures::CurveSummary curve_summary(const DataIndex& index,
                                    const published::PerformanceTable* table,
                                    const dataset::PerformanceRow* run, std::string_view env) {
  figures::CurveSummary out;
  const published::PerformanceRow* pub = nullptr;
  if (table)
    for (const auto& r : table->rows)
      if (r.env == env) pub = &r;
  for (std::size_t k = 0; k < figures::kCurveStatKeys.size(); ++k) {
    const auto key = figures::kCurveStatKeys[k];
    if (pub)
      out.published[k] = key == "mean"     ? pub->mean
                         : key == "median" ? pub->median
                         : key == "q25"    ? pub->q25
                                           : pub->q75;
    const auto* check = table ? index.performance_check(table->table, env, key) : nullptr;
    if (check) {
      figures::StatMark m{check->ours, check->pair_low ? check->pair_low : check->low,
                          check->pair_high ? check->pair_high : check->high};
      out.ours[k] = m;
    } else if (run) {
      const auto& st = run->stats;
      out.ours[k] = figures::StatMark{key == "mean"     ? st.mean
                                      : key == "median" ? st.median
                                      : key == "q25"    ? st.q25
                                                        : st.q75,
                                      {},
                                      {}};
    }
  }
  return out;
}

// The comparison figures are the report's own series, R.2 on (R.1 is the heat map, drawn when
// there is a verification; else from R.1): the number of the first one of block `k`, counting
// the figures the blocks before it drew.
int first_comparison_number(const DataIndex& index, std::size_t k) {
  int n = index.data().verification ? 2 : 1;
  const auto combos = published::thesis_combos();
  for (std::size_t j = 0; j < k && j < combos.size(); ++j) {
    const std::string id(agents::agent_name(combos[j].agent));
    for (const auto* level : gridworld::thesis_levels())
      n += index.performance(index.profile(), combos[j].set, id, level->name()) &&
           index.performance(index.profile(), combos[j].set, "q-learning", level->name());
  }
  return n;
}

// "5 of 50 (Table A.77)": how often the Counts runs at the defaults reached this cell's best
// outcome. One ablation trial is one draw from that distribution.
std::string published_counts_text(const DataIndex& index, std::string_view agent, ActionSet set,
                                  std::string_view env) {
  if (agents::planning::find_planner(agent)) return std::string(kNone);
  const published::TallyTable* table = nullptr;
  const auto* row = index.published_default(agents::agent_by_name(agent), set, env, &table);
  if (!row) return std::string(kNone);
  return fmt::format("{} of {} (Table {})", best_count(env, row->tallies), row->tallies.total(),
                     table->table);
}

// The same for our Counts row at the defaults (the λ sweep's; none for Q-learning, which has no
// sweep of its own).
std::string our_counts_text(const DataIndex& index, std::string_view agent, ActionSet set,
                            std::string_view env) {
  if (agents::planning::find_planner(agent)) return std::string(kNone);
  for (const auto* r : index.sweep(index.profile(), set, agent, env, SweepParam::Lambda))
    if (r && std::abs(r->value - kCodeLambda) < 1e-9)
      return fmt::format("{} of {}", best_count(env, r->tallies), r->tallies.total());
  return std::string(kNone);
}

// "0 of 6 runs (6000 episodes); 5 of 11 (300 episodes)", from the reference code's runs.
std::string reference_text(const DataIndex& index, std::string_view table, std::string_view agent,
                           std::string_view env) {
  if (!index.reference()) return std::string(kNone);
  std::map<int, std::pair<int, int>, std::greater<>> by_episodes;  // best, runs
  for (const auto& r : index.reference()->runs)
    if (r.table == table && r.agent == agent && r.env == env) {
      auto& [best, runs] = by_episodes[r.episodes];
      best += study::ablation::is_best(env, r.hidden_return) ? 1 : 0;
      ++runs;
    }
  std::string out;
  for (const auto& [episodes, counts] : by_episodes)
    out += fmt::format("{}{} of {} runs ({} episodes)", out.empty() ? "" : "; ", counts.first,
                       counts.second, episodes);
  return out.empty() ? std::string(kNone) : out;
}

Json ablation_context(const DataIndex& index, const SectionSpec& spec) {
  const auto* published = published::find_ablation(index.published(), spec.table);
  const auto* run = index.ablation(spec.table);
  Json envs = Json::array();
  for (const auto* level : gridworld::thesis_levels()) envs.push_back({{"title", level->title()}});
  std::vector<std::string> agents_list;
  if (published)
    for (const auto& c : published->cells)
      if (agents_list.empty() || agents_list.back() != c.agent) agents_list.push_back(c.agent);
  if (run)
    for (const auto& a : run->agents)
      if (std::find(agents_list.begin(), agents_list.end(), a) == agents_list.end())
        agents_list.push_back(a);
  int agree = 0, agree_majority = 0, total = 0;
  Json rows = Json::array();
  // The cells where the published mark is not what most of our seeds give, with what else
  // speaks to them: the published Counts at the defaults and runs of the reference code.
  Json disagreements = Json::array();
  for (const auto& agent : agents_list) {
    Json cells = Json::array();
    for (const auto* level : gridworld::thesis_levels()) {
      std::optional<bool> pub;
      if (published)
        for (const auto& c : published->cells)
          if (c.agent == agent && c.env == level->name()) pub = c.best;
      const dataset::AblationCellRow* ours = run ? run->cell(agent, level->name()) : nullptr;
      Json cell{{"ours", ours ? mark(ours->best) : std::string(kNone)},
                // false, not "": an empty string would still open {{#share}}.
                {"share", ours ? Json(format_fixed(ours->share, 2)) : Json(false)},
                {"published", pub ? mark(*pub) : std::string(kNone)},
                {"differs", ours && pub && ours->best != *pub}};
      if (ours && pub) {
        ++total;
        agree += ours->best == *pub;
        agree_majority += (ours->share >= 0.5) == *pub;
        if ((ours->share >= 0.5) != *pub)
          disagreements.push_back(
              {{"agent", agent_title(agent)},
               {"env", level->title()},
               {"published", mark(*pub)},
               {"share", format_fixed(ours->share, 2)},
               {"published_counts",
                published_counts_text(index, agent, published->action_set, level->name())},
               {"our_counts", our_counts_text(index, agent, published->action_set, level->name())},
               {"reference", reference_text(index, spec.table, agent, level->name())}});
      }
      cells.push_back(std::move(cell));
    }
    rows.push_back({{"agent", agent_title(agent)}, {"cells", cells}});
  }
  const bool any_disagreement = !disagreements.empty();
  Json out{{"id", spec.table},
           {"caption", spec.caption},
           {"run", run != nullptr},
           {"has_disagreements", any_disagreement},
           {"disagreements", std::move(disagreements)},
           {"reference_code", index.reference() ? index.reference()->code : std::string()},
           {"envs", envs},
           {"rows", rows}};
  if (run)
    out["summary"] = {{"profile", run->profile},
                      {"seed", std::to_string(run->seed)},
                      {"seeds", std::to_string(run->seeds)},
                      {"episodes", std::to_string(run->episodes)},
                      {"agree", std::to_string(agree)},
                      {"agree_majority", std::to_string(agree_majority)},
                      {"total", std::to_string(total)}};
  return out;
}

// A block's counts figure (5.(2k+1)): its number, caption, stem and the appendix tables it
// draws.
Json block_counts(const DataIndex& index, const published::Combo& c, std::size_t k,
                  const std::string& title, const std::string& environments,
                  std::vector<FigureJob>& figures) {
  const std::string id(agents::agent_name(c.agent));
  const std::string counts_number = fmt::format("5.{}", 2 * k + 1);
  Json counts{
      {"number", counts_number},
      {"caption", fmt::format("Counts - {} outcome tallies across all parameter settings in {}",
                              title, environments)}};
  if (auto f = counts_figure(index, c.agent, c.set)) {
    const auto stem = stem_of("counts", c.set, id);
    counts["stem"] = stem;
    counts["published"] = f->sweeps[0].published.has_value();
    figures.push_back({stem, std::move(*f)});
  }
  // The appendix tables each figure draws, named in its caption (a link in the PDF).
  std::vector<std::string> tally_tables;
  for (const auto& t : index.published().tallies)
    if (t.agent == c.agent && t.action_set == c.set) tally_tables.push_back(t.table);
  if (!tally_tables.empty())
    counts["tables"] = tally_tables.size() == 1
                           ? "Table " + tally_tables.front()
                           : fmt::format("Tables {}–{}", tally_tables.front(), tally_tables.back());
  return counts;
}

// A block's performance figure (5.(2k+2)): ours beside the published statistics and, where the
// publication's raw curves hold the block, the thesis code's trials.
Json block_performance(const DataIndex& index, const published::Combo& c, std::size_t k,
                       const std::string& title, const std::string& environments,
                       std::vector<FigureJob>& figures) {
  const std::string id(agents::agent_name(c.agent));
  const std::string perf_number = fmt::format("5.{}", 2 * k + 2);
  figures::PerformanceFigure perf;
  int trials = 0;
  bool all_levels = true;
  perf.curves.resize(perf.levels.size());
  const auto* pub_table = published::find_performance(index.published(), c.agent, c.set);
  if (pub_table) perf.published_label = fmt::format("published (Table {})", pub_table->table);
  // Ours and, where the publication's raw curves hold this block, the thesis code's trials:
  // the same statistic on both sides (trial_band.hpp).
  perf.curves_label = "ours: mean over trials, band mean ± std";
  perf.published_curves_label =
      fmt::format("thesis code's trials ({} raw curves): mean, band mean ± std", index.profile());
  perf.published_curves.resize(perf.levels.size());
  int raw_panels = 0;
  for (std::size_t l = 0; l < perf.levels.size(); ++l) {
    const auto* run = index.performance(index.profile(), c.set, id, perf.levels[l]->name());
    perf.summaries.push_back(curve_summary(index, pub_table, run, perf.levels[l]->name()));
    if (!run) {
      all_levels = false;
      continue;
    }
    perf.curves[l] = trial_band(*run);
    // Drawn on our x axis, so only a curve of as many evaluations as ours.
    const auto* raw =
        index.raw_performance(index.profile(), c.agent, c.set, perf.levels[l]->name());
    if (raw && !raw->trials.empty() && raw->trials.front().size() == run->mean.size()) {
      perf.published_curves[l] = trial_band(*raw);
      ++raw_panels;
    }
    perf.episodes_per_point = run->every;
    perf.exploration_switch = switch_episode(*run);
    trials = run->trials;
  }
  Json performance{{"number", perf_number},
                   {"caption", fmt::format("Performance - {} performance over {} trials in {}",
                                           title, trials ? trials : 50, environments)},
                   {"complete", all_levels},
                   {"table", pub_table ? pub_table->table : std::string()},
                   {"eval_every", std::to_string(perf.episodes_per_point)},
                   {"raw_band", raw_panels ? Json(index.profile()) : Json(false)},
                   {"raw_panels", std::to_string(raw_panels)}};
  if (trials) {
    const auto stem = stem_of("performance", c.set, id);
    performance["stem"] = stem;
    performance["switch"] = std::to_string(perf.exploration_switch);
    figures.push_back({stem, std::move(perf)});
  }
  for (const auto& t : index.published().performance)
    if (t.agent == c.agent && t.action_set == c.set) performance["tables"] = "Table " + t.table;
  return performance;
}

// Against Q-learning, level by level: the report's own Figures R.2-R.46.
Json block_comparisons(const DataIndex& index, const published::Combo& c, std::size_t k,
                       const std::string& title, std::vector<FigureJob>& figures) {
  const std::string id(agents::agent_name(c.agent));
  Json comparisons = Json::array();
  int number = first_comparison_number(index, k);
  for (const auto* level : gridworld::thesis_levels()) {
    const auto* run = index.performance(index.profile(), c.set, id, level->name());
    const auto* baseline = index.performance(index.profile(), c.set, "q-learning", level->name());
    if (!run || !baseline) continue;
    figures::ComparisonFigure f;
    f.level = level;
    f.variant_label = title;
    f.variant = curve_of(*run);
    f.baseline_label = "Standard (Q-learning)";
    f.baseline = curve_of(*baseline);
    f.episodes_per_point = run->every;
    f.exploration_switch = switch_episode(*run);
    const auto stem = stem_of("comparison", c.set, id, level->name());
    comparisons.push_back(
        {{"number", fmt::format("R.{}", number++)},
         {"stem", stem},
         {"caption", fmt::format("{}: {} against Standard (Q-learning), {}, mean over {} "
                                 "trials with 95% band; the baseline wide and dashed beneath "
                                 "the variant, so it shows where the two coincide",
                                 level->title(), title, set_title(c.set), run->trials)}});
    figures.push_back({stem, std::move(f)});
  }
  return comparisons;
}

}  // namespace

Json section_context(const DataIndex& index, std::string_view table,
                     std::vector<FigureJob>& figures) {
  const SectionSpec* spec = nullptr;
  for (const auto& s : kSections)
    if (s.table == table) spec = &s;
  if (!spec) throw std::invalid_argument(fmt::format("no section {}", table));

  // The agents this section's figures show: 5.1 model-free AUP, 5.2 the other no-op blocks,
  // 5.3 the action-driven ones. Figures 5.(2k+1) and 5.(2k+2) belong to block k.
  Json agents_out = Json::array();
  const auto combos = published::thesis_combos();
  for (std::size_t k = 0; k < combos.size(); ++k) {
    const auto& c = combos[k];
    const bool in_section = table == "5.1"   ? c.agent == AgentId::MfAup
                            : table == "5.2" ? c.set == ActionSet::Noop && c.agent != AgentId::MfAup
                                             : c.set == ActionSet::ActionDriven;
    if (!in_section) continue;
    const std::string title(agents::agent_title(c.agent));
    const std::string environments =
        c.set == ActionSet::Noop ? "no-op environments" : "action-driven environments";
    Json a{{"title", title}, {"set", set_title(c.set)}};

    a["counts"] = block_counts(index, c, k, title, environments, figures);
    a["performance"] = block_performance(index, c, k, title, environments, figures);
    a["comparisons"] = block_comparisons(index, c, k, title, figures);
    agents_out.push_back(std::move(a));
  }
  return Json{{"id", spec->table},
              {"title", spec->title},
              {"profile", index.profile()},
              {"ablation", ablation_context(index, *spec)},
              {"agents", agents_out}};
}

}  // namespace vaup::report
