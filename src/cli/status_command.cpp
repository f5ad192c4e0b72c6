// `vaup status`: which units and ablation tables of the configs are done, missing or stale;
// exit 1 while a `vaup run` would still compute anything, 0 when the store is complete.
#include <fmt/core.h>

#include <array>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "base/atomic_file.hpp"
#include "base/shell_quote.hpp"
#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/store_survey.hpp"
#include "cli/suite_options.hpp"
#include "cli/suite_selection.hpp"
#include "cli/usage_error.hpp"
#include "study/ablation/ablation_seeds.hpp"
#include "study/code_fingerprint.hpp"
#include "study/store/staleness.hpp"

namespace vaup::cli {

namespace {

struct StatusArgs {
  SuiteOptions suite;  // --config, --data, --results, --set
  std::string only;
  std::string section;
  bool json = false;
  bool list = false;  // every unit still to run, not only the first few
};

// Without --list, the first units still to run that plain `vaup status` names: enough to see
// what is missing, few enough that the summary of a whole suite stays on one screen.
constexpr int kFirstToRun = 5;

// Files of the store no config here plans (other configs, engines, killed writers), but for
// the store's own and `vaup slurm submit`'s scripts and logs (its slurm/ directory).
std::vector<std::filesystem::path> stray_files(const study::SuitePlans& plans,
                                               const study::ResultStore& store) {
  std::set<std::filesystem::path> known;
  for (const auto& plan : plans) {
    for (const auto& u : plan.units) known.insert(u.relative_path());
    for (const auto& t : plan.tables) {
      known.insert(t.relative_path());
      for (const auto& p : study::ablation::seed_pieces(t)) known.insert(p.relative_path());
    }
  }
  auto strays = store.strays(known);
  std::erase_if(strays, [&](const std::filesystem::path& p) {
    return *std::filesystem::relative(p, store.root()).begin() == "slurm";
  });
  return strays;
}

// Rows of the table: done, missing, unusable per section, study and action set (units), and
// one per ablation table.
struct Row {
  std::string name;
  std::array<int, 3> n{};
};

struct StatusTable {
  std::map<std::string, Row> unit_rows;
  std::vector<Row> table_rows;
  // Units of other code, by kind and state: what `vaup run` will sample or recompute.
  std::map<std::string, std::map<ItemState, int>> stale;
};

// The survey's items (units first, in work.units' order) as the table's rows; each unusable
// file's problem on stderr.
StatusTable status_table(const Selection& work, const std::vector<SurveyItem>& items) {
  StatusTable out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto& item = items[i];
    Row* row = nullptr;
    if (i < work.units.size()) {
      const auto& u = work.units[i];
      const auto name = fmt::format("{} {} {}", u.section, study::study_name(u.study),
                                    gridworld::action_set_name(u.spec.action_set));
      row = &out.unit_rows.try_emplace(name, Row{name, {}}).first->second;
      if (item.state == ItemState::Stale || item.state == ItemState::Unchecked)
        ++out.stale[study::stale_kind(u)][item.state];
    } else {
      out.table_rows.push_back({work.tables[i - work.units.size()].section + " ablation " +
                                    work.tables[i - work.units.size()].table,
                                {}});
      row = &out.table_rows.back();
    }
    // A unit to be copied from its twin has no file yet: missing from its own section.
    const int column = item.state == ItemState::Missing || item.state == ItemState::Copied ? 1
                       : item.state == ItemState::Corrupt                                  ? 2
                                                                                           : 0;
    ++row->n[static_cast<std::size_t>(column)];
    // Diagnostics go to stderr, so stdout stays the listing (or pure JSON).
    if (item.state == ItemState::Corrupt) fmt::print(stderr, "unusable: {}\n", item.detail);
  }
  return out;
}

// What the store holds that no config here plans, and its temporaries, said on stderr; returns
// the count of the strays (temporaries apart).
std::size_t report_strays(const study::SuitePlans& plans, const study::ResultStore& store,
                          const StatusArgs& a, bool shared) {
  auto strays = stray_files(plans, store);
  // A temporary is no stray for `gc --unreferenced`: a live writer's is a run under way (gc
  // keeps it), a gone writer's is removed by a plain `vaup gc`.
  int live = 0, gone = 0;
  std::erase_if(strays, [&](const std::filesystem::path& p) {
    const auto owner = base::temp_owner(p.filename().string());
    if (!owner) return false;
    ++(base::temp_owner_gone(p, *owner) ? gone : live);
    return true;
  });
  if (live > 0)
    fmt::print(stderr,
               "{} temporary file(s) in {} of a writer still running (a run under way); left "
               "alone\n",
               live, store.root().string());
  if (gone > 0)
    fmt::print(stderr,
               "{} temporary file(s) in {} of writers that are gone; `vaup gc {}` removes "
               "them\n",
               gone, store.root().string(),
               a.suite.results.empty() ? "--data " + base::shell_quote(a.suite.data)
                                       : "--results " + base::shell_quote(a.suite.results));
  // The shared store holds every dataset's units: others' are no strays there, only a count.
  if (!strays.empty() && shared)
    fmt::print(stderr,
               "{} file(s) in the shared store {} are other configs' units (kept: the shared "
               "store serves every dataset)\n",
               strays.size(), store.root().string());
  else if (!strays.empty())
    fmt::print(stderr,
               "{} file(s) in {} no config here plans (other configs, engines or killed "
               "writers; not used), e.g. {}; `vaup gc --unreferenced --config ... --dry-run` "
               "(naming every config whose units to keep) lists them\n",
               strays.size(), store.root().string(), strays.front().string());
  return strays.size();
}

// What `vaup status` prints, as JSON or as text.
struct StatusView {
  const std::vector<study::SuiteConfig>& suites;
  const Selection& work;
  const Survey& survey;
  const StatusTable& table;
  const paths::Store& located;
  const study::ResultStore& store;
  const std::optional<study::ForceMarker>& marker;
  std::size_t strays = 0;
};

void print_status_json(const StatusView& v) {
  const auto& items = v.survey.items;
  const bool complete = v.survey.to_run() == 0;
  nlohmann::json rows = nlohmann::json::array();
  const auto add_row = [&](const Row& r) {
    rows.push_back({{"name", r.name}, {"done", r.n[0]}, {"missing", r.n[1]}, {"unusable", r.n[2]}});
  };
  for (const auto& [k, r] : v.table.unit_rows) add_row(r);
  for (const auto& r : v.table.table_rows) add_row(r);
  nlohmann::json listed = nlohmann::json::array();
  for (const auto& i : items)
    if (i.state != ItemState::Current) listed.push_back(item_json(i));
  int done = 0;
  for (const auto& i : items) done += i.state == ItemState::Current ? 1 : 0;
  const nlohmann::json out{
      {"configs", config_labels(v.suites)},
      {"overrides", override_texts(v.suites)},
      {"store", v.store.root().string()},
      {"store_placed_by", v.located.placed_by},
      {"code_fingerprint", study::code_fingerprint()},
      {"complete", complete},
      {"items_total", items.size()},
      {"current", done},
      {"missing", v.survey.count(ItemState::Missing)},
      {"copied", v.survey.count(ItemState::Copied)},
      {"unusable", v.survey.count(ItemState::Corrupt)},
      {"stale", v.survey.count(ItemState::Stale)},
      {"unchecked", v.survey.count(ItemState::Unchecked)},
      {"forced", v.survey.count(ItemState::Forced)},
      {"forced_run_since", v.marker ? nlohmann::json(v.marker->since()) : nullptr},
      {"rows", rows},
      {"items", listed},
      {"stray_files", v.strays}};
  fmt::print("{}\n", out.dump(1));
}

void print_status_text(const StatusView& v, bool list) {
  const auto& items = v.survey.items;
  const bool complete = v.survey.to_run() == 0;
  // The units a run would still compute (or sample), each by state, key and label: the first
  // few, or all of them with --list.
  int listed = 0;
  for (const auto& i : items)
    if (i.state != ItemState::Current && (list || listed < kFirstToRun)) {
      fmt::print("{:<9} {} {}\n", state_name(i.state), i.key, i.label);
      ++listed;
    }
  if (v.survey.to_run() > listed)
    fmt::print("... and {} more to run (`vaup status --list` lists every one)\n",
               v.survey.to_run() - listed);
  fmt::print("{:<32} {:>6} {:>8} {:>9}\n", "section study action-set", "done", "missing",
             "unusable");
  std::array<int, 3> total{};
  const auto print_row = [&](const Row& r) {
    fmt::print("{:<32} {:>6} {:>8} {:>9}\n", r.name, r.n[0], r.n[1], r.n[2]);
    for (std::size_t c = 0; c < 3; ++c) total[c] += r.n[c];
  };
  for (const auto& [k, r] : v.table.unit_rows) print_row(r);
  for (std::size_t t = 0; t < v.table.table_rows.size(); ++t) {
    print_row(v.table.table_rows[t]);
    const auto& item = items[v.work.units.size() + t];
    if (!item.detail.empty() && item.state == ItemState::Missing)
      fmt::print("{:<32} {}\n", "", item.detail);  // "2 of 3 seeds done by shards"
  }
  fmt::print("{:<32} {:>6} {:>8} {:>9}\n", "all", total[0], total[1], total[2]);
  for (const auto& [kind, by] : v.table.stale)
    for (const auto& [state, n] : by)
      fmt::print("{} done unit(s) of {}: {}\n", n, kind,
                 state == ItemState::Stale
                     ? "stale (a sample found a mismatch, or not sampled); `vaup run` "
                       "recomputes them"
                     : fmt::format("of other code than this binary's {} (or of none); `vaup "
                                   "run` reruns their first trials and re-stamps them if "
                                   "they agree",
                                   study::code_fingerprint()));
  std::string states;
  for (const auto state :
       {ItemState::Current, ItemState::Missing, ItemState::Copied, ItemState::Corrupt,
        ItemState::Stale, ItemState::Unchecked, ItemState::Forced})
    if (const int n = v.survey.count(state); n > 0)
      states += fmt::format("{}{} {}", states.empty() ? "" : ", ", n,
                            state == ItemState::Current ? "done" : state_name(state));
  if (!states.empty()) fmt::print("by state: {}\n", states);
  fmt::print("store: {} ({})\n", v.store.root().string(), v.located.placed_by);
  fmt::print("{}\n", complete ? "complete: nothing to run"
                              : fmt::format("incomplete: {} of {} to run (`vaup run --dry-run` "
                                            "says why)",
                                            v.survey.to_run(), items.size()));
}

void status(const StatusArgs& a) {
  const auto suites = a.suite.suites();
  const auto plans = study::plan_suites(suites);
  const auto work = select_work(plans, a.only, a.section);
  const auto located = paths::locate_store(a.suite.results, a.suite.data, a.suite.results_name);
  const bool shared = located.source != paths::Store::Source::Option &&
                      located.source != paths::Store::Source::BesideData;
  const study::ResultStore store(located.root);
  check_store_paths(work.units, work.tables, store);
  // An interrupted forced run of this selection: what it has not redone is still to run.
  const auto marker = marker_of(store, force_selection(suites, a.only, a.section), "");
  const auto survey =
      survey_store(work.units, work.tables, store, {.marker = marker ? &*marker : nullptr});
  if (marker)
    fmt::print(stderr,
               "vaup: a forced run of this selection started {} was interrupted: {} item(s) it "
               "has not redone are listed as forced; `vaup run --force` with the same options "
               "resumes it\n",
               marker->since(), survey.count(ItemState::Forced));
  const auto& items = survey.items;  // units first, in work.units' order

  const auto table = status_table(work, items);
  const auto strays = report_strays(plans, store, a, shared);
  const StatusView view{suites, work, survey, table, located, store, marker, strays};
  if (a.json)
    print_status_json(view);
  else
    print_status_text(view, a.list);
  if (survey.to_run() != 0) throw CommandExit(1, "");
}

}  // namespace

void add_status_command(CLI::App& app) {
  auto a = std::make_shared<StatusArgs>();
  auto* cmd = app.add_subcommand(
      "status", "Which units are done, missing or stale (exit 1 while any is still to run)");
  add_suite_options(cmd, a->suite);
  cmd->add_option("--only", a->only, "counts, performance or ablation")
      ->check(CLI::IsMember({"counts", "performance", "ablation"}));
  cmd->add_option("--section", a->section, "Only this section, e.g. 5.2");
  cmd->add_flag("--json", a->json, "Print the status as JSON (diagnostics stay on stderr)");
  cmd->add_flag("--list", a->list,
                "List every unit still to run (default: the first " + std::to_string(kFirstToRun) +
                    " and a summary)");
  cmd->callback([a] { status(*a); });
}

}  // namespace vaup::cli
