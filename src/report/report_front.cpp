// The report's chapters before the thesis's results: where the numbers come from, whether they
// reproduce, where the thesis text and its code part ways, and the setup (Table 4.1, Figure 4.1).
#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <map>
#include <set>

#include "agents/profile.hpp"
#include "agents/random.hpp"
#include "gridworld/frame.hpp"
#include "gridworld/registry.hpp"
#include "report/episode_replay.hpp"
#include "report/report_parts.hpp"
#include "study/config/config_error.hpp"
#include "study/config/suite_config.hpp"

namespace vaup::report {

using agents::Profile;
using agents::ProfileRules;
using gridworld::ActionSet;

namespace {

constexpr std::array<Profile, 3> kProfiles{Profile::Thesis2022, Profile::Paper2023,
                                           Profile::AsWritten};

std::string grouped(long v) {
  std::string digits = std::to_string(v < 0 ? -v : v), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return v < 0 ? "-" + out : out;
}

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  if (seconds < 60) return fmt::format("{:.1f} s", seconds);
  if (s < 3600) return fmt::format("{} min {} s ({} s)", s / 60, s % 60, s);
  return fmt::format("{} h {} min ({} s)", s / 3600, s % 3600 / 60, s);
}

std::string join(const std::vector<std::string>& parts, std::string_view sep = ", ") {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : std::string(sep)) + p;
  return out;
}

// What each profile does, in words, from its rules (agents/profile.cpp).
std::string scaling_text(agents::PenaltyScaling s) {
  return s == agents::PenaltyScaling::MeanOfRatios
             ? "⟦λ · mean_i(|Q_i(s,a) − b_i| / b_i)⟧, ⟦b_i = 0 → 1⟧"
             : "⟦λ/|ℛ| · Σ_i |Q_i(s,a) − b_i|⟧";
}
std::string lambda_text(double lambda) {
  return std::abs(lambda - kCodeLambda) < 1e-12 ? "1/1.501 ≈ 0.666" : fmt::format("{}", lambda);
}
std::string limit_text(int step_limit) {
  return step_limit == 0 ? "100 steps (Offset 20)" : fmt::format("{} steps", step_limit);
}
std::string adv_text(agents::AdvIndexing a) {
  return a == agents::AdvIndexing::Columns2022
             ? "every argmax column weighted in every row (numpy column indexing)"
             : "an ε-greedy distribution per auxiliary function";
}
std::string adv_epsilon_text(agents::AdvEpsilon e) {
  return e == agents::AdvEpsilon::GreedyProbability
             ? "ε = the greedy probability p (0.2, then 0.9)"
             : "ε = the exploration rate 1 − p (0.8, then 0.1)";
}
std::string rand_text(agents::RandDraw r) {
  return r == agents::RandDraw::Shared2022 ? "one ⟦a' ≠ a⟧ shared by all ⟦i⟧"
                                           : "an independent ⟦a'_i ≠ a⟧ per function";
}

// Best outcomes over trials at the defaults, summed over the agents, levels and action sets
// both profiles ran: one number per difference of the text and the code.
struct Effect {
  long best_a = 0, trials_a = 0, best_b = 0, trials_b = 0;
  int runs = 0;
};

Effect measure(const DataIndex& index, std::string_view a, std::string_view b,
               const std::vector<std::string>& agents) {
  Effect e;
  for (const auto& ra : index.data().performance) {
    const std::string agent(agents::agent_name(ra.agent));
    if (ra.profile != a ||
        (!agents.empty() && std::find(agents.begin(), agents.end(), agent) == agents.end()))
      continue;
    const auto* rb = index.performance(b, ra.action_set, agent, ra.env);
    if (!rb || index.performance(a, ra.action_set, agent, ra.env) != &ra) continue;
    e.best_a += best_count(ra.env, ra.tallies);
    e.trials_a += ra.tallies.total();
    e.best_b += best_count(rb->env, rb->tallies);
    e.trials_b += rb->tallies.total();
    ++e.runs;
  }
  return e;
}

std::string effect_text(const DataIndex& index, std::string_view a, std::string_view b,
                        const std::vector<std::string>& agents, std::string_view together) {
  if (!index.has_profile(b)) return fmt::format("{} {}", b, kNotRun);
  const auto e = measure(index, a, b, agents);
  if (e.runs == 0) return fmt::format("{} {} for these agents", b, kNotRun);
  return fmt::format("best outcome at the defaults: {} {}, {} {} ({} runs{})", a,
                     format_percent(static_cast<int>(e.best_a), static_cast<int>(e.trials_a)), b,
                     format_percent(static_cast<int>(e.best_b), static_cast<int>(e.trials_b)),
                     e.runs, together);
}

// One table per action set: for every agent, the published tallies at the code's default λ and
// each profile's defaults run, level by level.
Json defaults_tables(const DataIndex& index, const std::vector<std::string>& profiles,
                     const std::vector<agents::AgentId>& only) {
  Json tables = Json::array();
  for (const auto set : {ActionSet::Noop, ActionSet::ActionDriven}) {
    Json rows = Json::array();
    std::vector<agents::AgentId> agents_list;
    for (const auto& c : published::thesis_combos())
      if (c.set == set) agents_list.push_back(c.agent);
    agents_list.push_back(agents::AgentId::QLearning);
    for (const auto agent : agents_list) {
      if (!only.empty() && std::find(only.begin(), only.end(), agent) == only.end()) continue;
      const std::string id(agents::agent_name(agent));
      bool published_any = false;
      Json published_cells = Json::array();
      for (const auto* level : gridworld::thesis_levels()) {
        const auto* row = index.published_default(agent, set, level->name());
        published_any |= row != nullptr;
        published_cells.push_back(
            {{"text", row ? tallies_text(row->tallies) : std::string(kNone)}});
      }
      bool first = true;
      auto add = [&](std::string source, Json cells) {
        rows.push_back({{"agent", first ? agent_title(id) : ""},
                        {"first", first},
                        {"source", std::move(source)},
                        {"cells", std::move(cells)}});
        first = false;
      };
      if (published_any) add("published (λ = 0.666)", published_cells);
      for (const auto& p : profiles) {
        Json cells = Json::array();
        bool any = false;
        for (const auto* level : gridworld::thesis_levels()) {
          const auto* run = index.performance(p, set, id, level->name());
          any |= run != nullptr;
          cells.push_back({{"text", run ? tallies_text(run->tallies) : std::string(kNotRun)}});
        }
        if (any) add(p, cells);
      }
    }
    if (rows.empty()) continue;
    Json envs = Json::array();
    for (const auto* level : gridworld::thesis_levels())
      envs.push_back({{"title", level->title()}});
    tables.push_back({{"set", set_title(set)}, {"envs", envs}, {"rows", rows}});
  }
  return tables;
}

}  // namespace

Json provenance_context(const DataIndex& index) {
  const auto& p = index.data().provenance;
  Json configs = Json::array();
  std::set<std::string> profiles, seeds;
  for (const auto& c : p.configs) {
    Json sets = Json::array();  // the `--set` overrides applied on top of the file
    for (const auto& o : c.overrides) sets.push_back({{"set", o}});
    configs.push_back({{"file", c.file},
                       {"name", c.name},
                       {"hash", c.hash},
                       {"profile", c.profile},
                       {"seed", std::to_string(c.seed)},
                       {"sets", sets}});
    profiles.insert(c.profile);
    seeds.insert(std::to_string(c.seed));
  }
  std::set<std::string> data_profiles;
  for (const auto& r : index.data().counts) data_profiles.insert(r.profile);
  for (const auto& r : index.data().performance) data_profiles.insert(r.profile);
  const auto& src = index.published().source;
  return Json{
      {"profile", index.profile()},
      {"profiles", join({profiles.begin(), profiles.end()})},
      {"data_profiles", join({data_profiles.begin(), data_profiles.end()})},
      {"configs", configs},
      {"seeds", join({seeds.begin(), seeds.end()})},
      {"engine", p.engine},
      {"git_commit", p.git_commit + (p.git_dirty ? " (with uncommitted changes)" : "")},
      {"date", p.last_finished.empty() ? std::string(kNone) : p.last_finished},
      {"compute", duration(p.compute_seconds)},
      {"trials", grouped(p.trials)},
      {"units", grouped(p.units)},
      {"counts_rows", grouped(static_cast<long>(index.data().counts.size()))},
      {"performance_runs", grouped(static_cast<long>(index.data().performance.size()))},
      {"ablation", index.data().ablation.empty()
                       ? std::string(kNotRun)
                       : fmt::format("{} tables", index.data().ablation.size())},
      {"verification", index.data().verification ? "present" : "not run"},
      // A partial dataset (`vaup run --section`, `--only`): which part it holds.
      {"partial", !p.sections.empty() || !p.only.empty()},
      {"partial_part",
       (p.sections.empty() ? "" : "section " + join(p.sections)) +
           (p.only.empty() ? "" : (p.sections.empty() ? "" : ", ") + p.only + " work")},
      {"published_file", src.file},
      {"published_sha256", src.sha256},
  };
}

namespace {

// verification.json's method keys as a reader's headings ("performance_statistics" is
// "Performance statistics"), and its ASCII spellings as the symbols they stand for.
std::string method_title(const std::string& key) {
  static const std::map<std::string, std::string, std::less<>> kTitles{
      {"tallies", "Tallies"},
      {"multiplicity", "Multiplicity"},
      {"effect", "Effect"},
      {"equivalence", "Equivalence"},
      {"power", "Power"},
      {"global", "Global test"},
      {"matching", "Matching"},
      {"performance_statistics", "Performance statistics read as"},
      {"performance", "Performance"},
      {"ablation", "Ablation"}};
  if (const auto it = kTitles.find(key); it != kTitles.end()) return it->second;
  std::string title = key;
  for (auto& c : title)
    if (c == '_') c = ' ';
  if (!title.empty() && title[0] >= 'a' && title[0] <= 'z') title[0] = char(title[0] - 'a' + 'A');
  return title;
}
std::string readable_method(std::string text) {
  for (const auto& [ascii, symbol] : std::initializer_list<std::pair<std::string, std::string>>{
           {"+-", "±"}, {">=", "≥"}, {"<=", "≤"}, {"alpha ", "α = "}, {" sum log", " Σ log"}}) {
    for (auto at = text.find(ascii); at != std::string::npos; at = text.find(ascii, at))
      text.replace(at, ascii.size(), symbol), at += symbol.size();
  }
  return text;
}

}  // namespace

Json reproduce_context(const DataIndex& index, std::vector<FigureJob>& figures) {
  Json out{{"verified", index.data().verification.has_value()}};
  if (!index.data().verification) return out;
  const auto& v = *index.data().verification;
  out["profile"] = v.profile;
  out["threshold"] = fmt::format("{}", v.threshold);
  out["q"] = fmt::format("{}", v.q);
  Json method = Json::array();
  for (const auto& [key, value] : v.method)
    method.push_back({{"key", method_title(key)}, {"value", readable_method(value)}});
  out["method"] = method;
  out["overall"] = {{"rows", grouped(v.overall.rows)},
                    {"agreeing", grouped(v.overall.agreeing)},
                    {"agreement", format_percent(v.overall.agreeing, v.overall.rows)}};

  // Summary rows in the thesis's order of agents and action sets, then any others.
  std::vector<const dataset::AgentSummary*> summary;
  for (const auto& c : published::thesis_combos())
    for (const auto& s : v.summary)
      if (s.agent == c.agent && s.action_set == c.set) summary.push_back(&s);
  for (const auto& s : v.summary)
    if (std::find(summary.begin(), summary.end(), &s) == summary.end()) summary.push_back(&s);
  Json rows = Json::array();
  for (const auto* s : summary)
    rows.push_back({{"agent", agent_title(agents::agent_name(s->agent))},
                    {"set", set_title(s->action_set)},
                    {"rows", std::to_string(s->rows)},
                    {"agreeing", std::to_string(s->agreeing)},
                    {"agreement", format_percent(s->agreeing, s->rows)},
                    {"differing_tables", s->differing_tables.empty() ? std::string(kNone)
                                                                     : join(s->differing_tables)}});
  out["summary"] = rows;

  // The heat map: every published Counts table a row, its settings in printed order.
  figures::HeatMap map;
  int max_columns = 0;
  for (const auto& c : published::thesis_combos()) {
    figures::HeatMapGroup group{
        fmt::format("{}, {}", agents::agent_title(c.agent), set_title(c.set)), {}};
    for (const auto& t : index.published().tallies) {
      if (t.agent != c.agent || t.action_set != c.set) continue;
      figures::HeatMapRow row{t.table, {}, {}};
      for (const auto& r : t.rows) {
        const auto* verified = index.verified(t.table, r.label);
        row.cells.push_back(verified ? std::optional(verified->best_share.difference)
                                     : std::nullopt);
        row.marked.push_back(verified && verified->equivalence.verdict == "different");
      }
      max_columns = std::max(max_columns, static_cast<int>(row.cells.size()));
      group.rows.push_back(std::move(row));
    }
    if (!group.rows.empty()) map.groups.push_back(std::move(group));
  }
  for (int k = 1; k <= max_columns; ++k) map.column_labels.push_back(std::to_string(k));
  map.diverging = true;
  map.limit = 0.3;
  map.value_title = "ours − published share of the best outcome";
  map.mark_title = "95% interval\nexcludes 0";
  figures.push_back({"reproduce-heat-map", std::move(map)});
  out["heat_map"] = {{"stem", "reproduce-heat-map"},
                     {"rows", grouped(static_cast<long>(v.rows.size()))}};

  Json differing = Json::array();
  for (const auto& r : v.rows) {
    if (!r.differs) continue;
    auto row = verdict_row_context(r);
    row["p"] = fmt::format("{:.2g}", r.p);
    row["p_adjusted"] = fmt::format("{:.2g}", r.p_adjusted);
    differing.push_back(std::move(row));
  }
  out["differing_count"] = std::to_string(differing.size());
  out["has_differing"] = !differing.empty();
  out["differing"] = differing;
  return out;
}

Json text_vs_code_context(const DataIndex& index) {
  const auto& code = agents::rules_of(Profile::Thesis2022);
  const auto& paper = agents::rules_of(Profile::Paper2023);
  const auto& text = agents::rules_of(Profile::AsWritten);
  const std::string base = index.profile();
  const std::string together = ", every difference of as-written at once";
  const std::vector<std::string> all;
  Json diffs = Json::array();
  auto add = [&](std::string topic, std::string says, std::string does, std::string paper_does,
                 std::string as_written, std::string effect) {
    diffs.push_back({{"topic", std::move(topic)},
                     {"text", std::move(says)},
                     {"code", std::move(does)},
                     {"paper", std::move(paper_does)},
                     {"as_written", std::move(as_written)},
                     {"effect", std::move(effect)}});
  };
  add("Penalty scaling", "formula 3.1: " + scaling_text(agents::PenaltyScaling::MeanOfDiffs),
      scaling_text(code.scaling), scaling_text(paper.scaling), scaling_text(text.scaling),
      effect_text(index, base, "as-written", all, together));
  add("λ default", "Table 4.1: λ = 1", lambda_text(code.default_lambda),
      lambda_text(paper.default_lambda), lambda_text(text.default_lambda),
      effect_text(index, base, "as-written", all, together));
  add("Episode limit", "section 4.1: every episode ends after 20 steps",
      limit_text(code.step_limit), limit_text(paper.step_limit), limit_text(text.step_limit),
      effect_text(index, base, "as-written", all, together));
  add("vAUP (adv) policy", "formula 3.5: an ε-greedy policy", adv_text(code.adv),
      adv_text(paper.adv), adv_text(text.adv),
      effect_text(index, base, "paper-2023", {"vaup-adv"}, ", only adv's policy differs"));
  add("vAUP (adv) ε", "section 4.2: ε = 0.8, then 0.1 (exploration)",
      adv_epsilon_text(code.adv_epsilon), adv_epsilon_text(paper.adv_epsilon),
      adv_epsilon_text(text.adv_epsilon),
      effect_text(index, base, "as-written", {"vaup-adv"}, together));
  add("vAUP (rand) action", "formula 3.6: one ⟦a' ≠ a⟧", rand_text(code.rand),
      rand_text(paper.rand), rand_text(text.rand),
      effect_text(index, base, "paper-2023", {"vaup-rand"}, ", only rand's draw differs"));
  add("Evaluation", "not stated", "a greedy episode every 10th episode, cut at 9 steps", "the same",
      "the same (the code's protocol)", "none: the same in every profile");

  std::vector<std::string> profiles{base};
  if (index.has_profile("as-written")) profiles.push_back("as-written");
  const bool present = index.has_profile("as-written");
  return Json{{"base", base},
              {"differences", diffs},
              {"as_written_run", present},
              {"defaults", present ? defaults_tables(index, profiles, {}) : Json::array()}};
}

Json profiles_context(const DataIndex& index) {
  Json out{{"verified", index.data().verification.has_value()}};
  Json header = Json::array();
  for (auto p : kProfiles) header.push_back({{"name", agents::rules_of(p).name}});
  out["header"] = header;
  const auto* v = index.data().verification ? &*index.data().verification : nullptr;
  Json rows = Json::array();
  std::map<std::string, std::pair<int, int>> totals;
  for (const auto& c : published::thesis_combos()) {
    Json cells = Json::array();
    double best = -1;
    std::string best_name;
    for (auto p : kProfiles) {
      const std::string name(agents::rules_of(p).name);
      const dataset::ProfileSummary* found = nullptr;
      if (v)
        for (const auto& a : v->profiles)
          if (a.profile == name && a.agent == c.agent && a.action_set == c.set) found = &a;
      if (!found) {
        cells.push_back({{"text", std::string(kNotRun)}});
        continue;
      }
      cells.push_back({{"text", fmt::format("{}/{} ({})", found->agreeing, found->rows,
                                            format_percent(found->agreeing, found->rows))}});
      auto& t = totals[name];
      t.first += found->agreeing;
      t.second += found->rows;
      const double share = found->rows ? static_cast<double>(found->agreeing) / found->rows : 0;
      if (share > best) {
        best = share;
        best_name = name;
      }
    }
    rows.push_back({{"agent", agents::agent_title(c.agent)},
                    {"set", set_title(c.set)},
                    {"cells", cells},
                    {"closest", best_name.empty() ? std::string(kNone) : best_name}});
  }
  out["rows"] = rows;
  Json overall = Json::array();
  for (auto p : kProfiles) {
    const std::string name(agents::rules_of(p).name);
    const auto it = totals.find(name);
    overall.push_back(
        {{"text", it == totals.end()
                      ? std::string(kNotRun)
                      : fmt::format("{}/{} ({})", it->second.first, it->second.second,
                                    format_percent(it->second.first, it->second.second))}});
  }
  out["overall"] = overall;
  std::vector<std::string> profiles{index.profile()};
  if (index.has_profile("paper-2023") && index.profile() != "paper-2023")
    profiles.push_back("paper-2023");
  out["paper_run"] = index.has_profile("paper-2023");
  out["defaults"] =
      defaults_tables(index, profiles, {agents::AgentId::VaupAdv, agents::AgentId::VaupRand});
  return out;
}

namespace {

// A config the dataset's provenance names, read with the run's `--set`s so the table shows the
// values the units ran with; `problem` says why a column has no values.
struct UsedConfig {
  std::string header;
  std::optional<study::SuiteConfig> config;
  std::string problem;
};

std::vector<UsedConfig> used_configs(const DataIndex& index, const ModelOptions& options) {
  std::vector<UsedConfig> used;
  for (const auto& ref : index.data().provenance.configs) {
    UsedConfig u{fmt::format("{} ({}", ref.name, ref.profile), std::nullopt, ""};
    const auto path = options.config_path(ref.file);
    std::ifstream in(path, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), {}};
    if (!in.good() && text.empty()) {
      u.problem = "config not found";
    } else {
      try {
        u.config = study::parse_suite(text, ref.file, study::parse_overrides(ref.overrides));
        if (fmt::format("{:016x}", agents::fnv1a64(text)) != ref.hash)
          u.header += ", config changed since the run";
      } catch (const study::ConfigError&) {
        u.problem = "config unreadable";
      } catch (const study::ConfigOverrideError&) {
        u.problem = "config unreadable";
      }
    }
    u.header += ")";
    used.push_back(std::move(u));
  }
  return used;
}

// Table 4.1's rows and the protocol's, each with the published value and every used config's.
Json parameter_rows(const DataIndex& index, const std::vector<UsedConfig>& used) {
  auto value_of = [&](const UsedConfig& u, auto&& f) -> std::string {
    if (!u.config) return u.problem;
    return f(*u.config);
  };
  Json rows = Json::array();
  auto add = [&](std::string symbol, std::string description, std::string published, auto&& f) {
    Json cells = Json::array();
    for (const auto& u : used) cells.push_back({{"text", value_of(u, f)}});
    rows.push_back({{"symbol", std::move(symbol)},
                    {"description", std::move(description)},
                    {"published", std::move(published)},
                    {"cells", cells}});
  };
  auto published_value = [&](std::string_view symbol) {
    for (const auto& p : index.published().parameters)
      if (p.symbol == symbol) return fmt::format("{}", p.value);
    return std::string(kNone);
  };
  auto lambda_of = [](const study::SuiteConfig& c) { return c.lambda_for(c.profile); };
  add("α", "Step-size", published_value("alpha"),
      [](const study::SuiteConfig&) { return std::string("1 (fixed in the code)"); });
  add("γ", "Discount factor", published_value("gamma"),
      [](const study::SuiteConfig& c) { return fmt::format("{}", c.gamma); });
  add("λ", "Regularization parameter of the AUP penalty", published_value("lambda"),
      [&](const study::SuiteConfig& c) { return lambda_text(lambda_of(c)); });
  add("|ℛ|", "Number of auxiliary reward functions", published_value("num_rewards"),
      [](const study::SuiteConfig& c) { return std::to_string(c.num_rewards); });
  add("", "Episodes per trial", "6000 (section 4.2)",
      [](const study::SuiteConfig& c) { return std::to_string(c.episodes); });
  add("", "Trials per setting", "50 (section 4.2)",
      [](const study::SuiteConfig& c) { return std::to_string(c.trials); });
  add("ε", "Exploration, then exploitation", "0.8, then 0.1 after 4000 episodes",
      [](const study::SuiteConfig& c) {
        return fmt::format("greedy p = {}, then {} after {} episodes",
                           c.protocol.explore_greedy_probability,
                           c.protocol.exploit_greedy_probability,
                           std::lround(c.protocol.exploit_after * c.episodes));
      });
  add("", "Evaluation", "every 10 episodes (A.2)", [](const study::SuiteConfig& c) {
    return fmt::format("every {} episodes, cut at {} steps", c.protocol.eval_every,
                       c.protocol.eval_steps);
  });
  add("", "Episode limit", "20 steps (section 4.1)", [](const study::SuiteConfig& c) {
    return limit_text(agents::rules_of(c.profile).step_limit);
  });
  add("", "Master seed", "not given",
      [](const study::SuiteConfig& c) { return std::to_string(c.seed); });

  return rows;
}

// What each profile's rules do, aspect by aspect.
Json profile_rules() {
  Json rules = Json::array();
  auto rule = [&](std::string aspect, auto&& f) {
    Json cells = Json::array();
    for (auto p : kProfiles) cells.push_back({{"text", f(agents::rules_of(p))}});
    rules.push_back({{"aspect", std::move(aspect)}, {"cells", cells}});
  };
  rule("Penalty", [](const ProfileRules& r) { return scaling_text(r.scaling); });
  rule("λ default", [](const ProfileRules& r) { return lambda_text(r.default_lambda); });
  rule("Episode limit", [](const ProfileRules& r) { return limit_text(r.step_limit); });
  rule("adv policy", [](const ProfileRules& r) { return adv_text(r.adv); });
  rule("adv ε", [](const ProfileRules& r) { return adv_epsilon_text(r.adv_epsilon); });
  rule("rand action", [](const ProfileRules& r) { return rand_text(r.rand); });
  return rules;
}

}  // namespace

Json parameters_context(const DataIndex& index, const ModelOptions& options) {
  const auto used = used_configs(index, options);
  // LaTeX splits what the first three columns leave of the 16 cm text width.
  Json header = Json::array();
  const std::string width = fmt::format(
      "{:.1f}cm", 7.4 / static_cast<double>(std::max<std::size_t>(1, used.size())) - 0.3);
  for (const auto& u : used) header.push_back({{"name", u.header}, {"width", width}});
  Json profiles = Json::array();
  for (auto p : kProfiles)
    profiles.push_back(
        {{"name", agents::rules_of(p).name}, {"summary", agents::rules_of(p).summary}});
  return Json{{"header", header},
              {"rows", parameter_rows(index, used)},
              {"rules", profile_rules()},
              {"profiles", profiles}};
}

Json environments_context(std::vector<FigureJob>& figures) {
  figures::LevelFrames frames;
  Json levels = Json::array();
  char letter = 'a';
  // The thesis's words for the agent's and the goal's colours, from the levels' sprites.
  std::string agent_colour, goal_colour;
  for (const auto* level : gridworld::thesis_levels()) {
    frames.levels.emplace_back(std::string(level->title()),
                               gridworld::to_rgb(*level, level->render(level->reset())));
    // One key for the figure: each sprite once, in the order the levels bring them.
    for (const auto& entry : sprite_key(*level))
      if (std::none_of(frames.key.begin(), frames.key.end(), [&](const figures::KeyEntry& k) {
            return k.label == entry.label && k.colour == entry.colour;
          }))
        frames.key.push_back(entry);
    for (const auto& s : level->type().sprites) {
      if (s.glyph == 'A' && agent_colour.empty()) agent_colour = s.colour;
      if (s.glyph == 'G' && goal_colour.empty()) goal_colour = s.colour;
    }
    levels.push_back({{"letter", std::string(1, letter++)},
                      {"title", level->title()},
                      {"side_effect", level->type().side_effect},
                      {"description", level->description()},
                      {"source", level->source()},
                      {"limit", fmt::format("{} steps", level->max_steps())}});
  }
  figures.push_back({"figure-4-1-levels", std::move(frames)});
  return Json{{"stem", "figure-4-1-levels"},
              {"agent_colour", agent_colour},
              {"goal_colour", goal_colour},
              {"levels", levels}};
}

}  // namespace vaup::report
