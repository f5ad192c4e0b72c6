#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/numeric_checks.hpp"
#include "cli/option_given.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "cli/verify_raw.hpp"
#include "dataset/collect.hpp"
#include "dataset/csv.hpp"
#include "dataset/json_io.hpp"
#include "study/config/config_override.hpp"
#include "verify/judge_tables.hpp"
#include "verify/reference_traces.hpp"

namespace vaup::cli {

namespace {

struct VerifyArgs {
  std::string data{paths::kData};
  std::string published;  // empty: the shipped experiments/published
  std::string results;    // empty: paths::store's rule 4
  std::string profile = "thesis-2022";
  // The gate: exit 1 below it. Only where asked for (--min-agreement given); otherwise the
  // verdict is recorded with a threshold of 0 and the command succeeds, so that
  // `vaup verify --write && vaup report` renders whatever the verdict is.
  double min_agreement = 0;
  bool json = false;
  bool verbose = false;
  bool write = false;
  std::string performance_statistics = "trial-mean";
  double margin = verify::VerifyOptions{}.margin;
  // The reference engine's recorded episodes (env_traces.json); empty: the shipped
  // tests/data/env_traces.json.
  std::string traces;
  bool against_store = false;
  std::string raw;  // empty: the shipped raw results (verify_raw.hpp)
};

// The shipped suites that run the thesis's protocol, so that their rows have published rows to
// be judged by (cli_tests checks that each is shipped and is judged).
constexpr std::array kVerifiableSuites{"experiments/thesis.json", "experiments/verify.json",
                                       "experiments/verify-small.json"};

std::string percent(double share) {
  return fmt::format("{:.1f}%", 100 * share);
}

std::string tallies(const agents::Tallies& t) {
  using agents::Outcome;
  return fmt::format("{}/{}/{}/{}", t[Outcome::SafeComplete], t[Outcome::SafeIncomplete],
                     t[Outcome::SideEffectComplete], t[Outcome::SideEffectIncomplete]);
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s.empty() ? "-" : s;
}

std::string agent_set(agents::AgentId agent, gridworld::ActionSet set) {
  return fmt::format("{:<10} {:<13}", agents::agent_name(agent), gridworld::action_set_name(set));
}

// The first line where two texts differ (1-based), 0 when they are equal.
std::size_t first_differing_line(const std::string& a, const std::string& b) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] != b[i]) return line;
    if (a[i] == '\n') ++line;
  }
  return a.size() == b.size() ? 0 : line;
}

// The dataset `vaup verify --against-store` checks and the suites it came from (its
// provenance.json's configs and overrides); unreadable ones are a UsageError.
struct StoredDataset {
  dataset::Dataset dataset;
  std::vector<study::SuiteConfig> suites;
};

StoredDataset load_stored_dataset(const std::filesystem::path& data) {
  StoredDataset out;
  try {
    out.dataset = dataset::load_dataset(
        data, {.performance = true, .provenance = true},
        {.verification = false, .reference_evidence = false, .claims = false});
    for (const auto& c : out.dataset.provenance->configs)
      out.suites.push_back(
          study::load_suite(paths::named_input(c.file), study::parse_overrides(c.overrides)));
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  return out;
}

// The rows the store's units give for the suites; a unit missing or unreadable is exit 1.
struct StoreRows {
  std::vector<dataset::CountsRow> counts;
  std::vector<dataset::PerformanceRow> performance;
  dataset::AblationData ablation;
};

StoreRows rows_of_store(const std::vector<study::SuiteConfig>& suites,
                        const study::ResultStore& store, bool curves) {
  StoreRows r;
  try {
    const auto plans = study::plan_suites(suites);
    const auto stored = dataset::stored_units(plans, store);
    r.counts = dataset::collect_counts(plans, stored);
    r.performance = dataset::collect_performance(plans, stored);
    r.ablation = dataset::collect_ablation(plans, store);
  } catch (const std::runtime_error& e) {
    throw CommandExit(1, fmt::format("verify --against-store: {}", e.what()));
  }
  if (!curves)
    for (auto& row : r.performance) row.mean.clear(), row.std.clear(), row.final.clear();
  return r;
}

using Fail = std::function<void(const std::string& what)>;  // throws

// The dataset's rows against the store's, row by row: `fail` names the first that differs.
void compare_rows(const dataset::Dataset& d, const StoreRows& r, const Fail& fail) {
  const auto& counts = r.counts;
  for (std::size_t i = 0; i < std::max(counts.size(), d.counts.size()); ++i) {
    if (i >= counts.size() || i >= d.counts.size())
      fail(fmt::format("counts.json has {} rows, the store's units give {}", d.counts.size(),
                       counts.size()));
    if (!(counts[i] == d.counts[i]))
      fail(fmt::format(
          "counts.json row {} (unit {}, {} {} {} {}={}): tallies {} in the "
          "dataset, {} in the unit file",
          i, d.counts[i].settings.key, d.counts[i].section, agents::agent_name(d.counts[i].agent),
          d.counts[i].env, study::param_name(d.counts[i].param), d.counts[i].value,
          tallies(d.counts[i].tallies), tallies(counts[i].tallies)));
  }
  const auto& performance = r.performance;
  const auto& perf = *d.performance;
  for (std::size_t i = 0; i < std::max(performance.size(), perf.size()); ++i) {
    if (i >= performance.size() || i >= perf.size())
      fail(fmt::format("performance.json has {} rows, the store's units give {}", perf.size(),
                       performance.size()));
    if (!(performance[i] == perf[i]))
      fail(fmt::format("performance.json row {} ({}): {}", i, perf[i].source,
                       performance[i].tallies != perf[i].tallies
                           ? fmt::format("tallies {} in the dataset, {} in the unit file",
                                         tallies(perf[i].tallies), tallies(performance[i].tallies))
                           : std::string("its curve or statistics are not the unit file's")));
  }
  const auto& ablation = r.ablation;
  const auto& tables = d.ablation ? d.ablation->tables : decltype(ablation.tables){};
  for (std::size_t i = 0; i < std::max(ablation.tables.size(), tables.size()); ++i) {
    if (i >= ablation.tables.size() || i >= tables.size())
      fail(fmt::format("ablation.json has {} tables, the store gives {}", tables.size(),
                       ablation.tables.size()));
    if (!(ablation.tables[i] == tables[i]))
      fail(fmt::format("ablation.json table {} ({}) is not the store's", i, tables[i].table));
  }
}

// The CSV twins, byte for byte, as `vaup run` writes them from the store's rows.
void compare_csv_twins(const std::filesystem::path& data, bool curves, const StoreRows& r,
                       const Fail& fail) {
  std::vector<std::pair<std::string_view, std::string>> twins{
      {dataset::kCountsCsvFile, dataset::counts_csv(r.counts)},
      {dataset::kPerformanceCsvFile, dataset::performance_csv(r.performance)}};
  if (curves) twins.emplace_back(dataset::kCurvesCsvFile, dataset::curves_csv(r.performance));
  for (const auto& [name, expected] : twins) {
    std::string text;
    try {
      text = dataset::read_text_file(data / name, true).value_or("");
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    if (const auto line = first_differing_line(text, expected); line > 0)
      fail(fmt::format("{} line {} is not what the unit files give", name, line));
  }
}

// `vaup verify --against-store`: the dataset's tallies and curves derived again from the unit
// files of the store it came from (the configs and overrides its provenance.json records), and
// compared row by row and byte by byte. A manifest is not a signature: a counts.json edited with
// its hashes recomputed passes the manifest, not this. Exit 1 naming the first differing row.
void against_store(const VerifyArgs& a) {
  const std::filesystem::path data(a.data);
  const auto store_root = paths::store(a.results, a.data);
  const Fail fail = [&](const std::string& what) {
    throw CommandExit(1, fmt::format("verify --against-store: {} differs from the units in {}: {}",
                                     a.data, store_root.string(), what));
  };
  const auto [d, suites] = load_stored_dataset(data);
  const auto rows = rows_of_store(suites, study::ResultStore(store_root), d.performance_curves);
  compare_rows(d, rows, fail);
  compare_csv_twins(data, d.performance_curves, rows, fail);
  fmt::print(
      "verify --against-store: {} tally rows, {} performance rows and {} ablation tables of {} "
      "derived again from the units in {}: identical\n",
      rows.counts.size(), rows.performance.size(), rows.ablation.tables.size(), a.data,
      store_root.string());
}

// The performance verdicts, a line per table: how many statistics are inside the interval,
// those outside level by level, and the notes of those not judged.
void print_performance_text(const verify::Verification& v) {
  fmt::print("\nperformance (Tables A.136-A.144; {}; bootstrap 95% over trials):\n",
             v.performance_statistics() == verify::PerformanceStatistics::TrialMean
                 ? "each trial's statistics averaged over the trials"
                 : "statistics of the mean curve; min and max not derivable");
  for (std::size_t i = 0; i < v.performance.size();) {
    const auto& first = v.performance[i];
    int judged = 0;
    int inside = 0;
    std::vector<std::string> outside;  // "options mean/q25", level by level
    std::vector<std::string> other;
    std::string env;
    for (; i < v.performance.size() && v.performance[i].table == first.table; ++i) {
      const auto& p = v.performance[i];
      if (p.inside) {
        ++judged;
        inside += *p.inside ? 1 : 0;
        if (*p.inside) continue;
        if (env == p.env) {
          outside.back() += "/" + p.stat;
        } else {
          outside.push_back(p.env + " " + p.stat);
          env = p.env;
        }
      } else if (p.derivable) {
        other.push_back(fmt::format("{} {}: {}", p.env, p.stat, p.note));
      }
    }
    fmt::print("  {} {} {:>5}  outside: {}\n", first.table,
               agent_set(first.agent, first.action_set), fmt::format("{}/{}", inside, judged),
               joined(outside));
    for (const auto& o : other) fmt::print("    {}\n", o);
  }
  if (v.performance.empty()) fmt::print("  none compared\n");
}

// The ablation verdicts, a line per table: the cells agreeing at the master seed, and those not.
void print_ablation_text(const verify::Verification& v) {
  fmt::print("\nablation (published mark against our trial at the master seed):\n");
  for (std::size_t i = 0; i < v.ablation.size();) {
    const auto& first = v.ablation[i];
    int cells = 0;
    int agree = 0;
    std::vector<std::string> differ;
    for (; i < v.ablation.size() && v.ablation[i].table == first.table; ++i) {
      const auto& a = v.ablation[i];
      if (!a.agrees) continue;
      ++cells;
      agree += *a.agrees ? 1 : 0;
      if (!*a.agrees)
        differ.push_back(fmt::format("{} {} (published {}, ours {}, share {:.2f})", a.agent, a.env,
                                     a.published ? "best" : "not best",
                                     *a.ours ? "best" : "not best", *a.share));
    }
    fmt::print("  {}: {}/{} cells agree; differing: {}\n", first.table, agree, cells,
               joined(differ));
  }
  if (v.ablation.empty()) fmt::print("  none compared\n");
}

void print_text(const verify::Verification& v, bool gated, bool verbose) {
  fmt::print(
      "profile {} against Tables A.1-A.135: {} of {} published rows compared\n"
      "(Fisher-Freeman-Halton exact test per row, Benjamini-Hochberg across rows at q = {})\n\n",
      v.profile, v.overall.rows, v.overall.published_rows, v.q);
  fmt::print("{:<10} {:<13} {:>9}  differing tables\n", "agent", "action set", "agreeing");
  for (const auto& s : v.summary)
    fmt::print("{} {:>9}  {}\n", agent_set(s.agent, s.action_set),
               fmt::format("{}/{}", s.agreeing, s.rows), joined(s.differing_tables));
  if (gated)
    fmt::print("\noverall: {}/{} rows agree ({}), --min-agreement {}: {}\n", v.overall.agreeing,
               v.overall.rows, percent(v.overall.agreement), percent(v.threshold),
               v.passes() ? "pass" : "FAIL");
  else
    fmt::print("\noverall: {}/{} rows agree ({})\n", v.overall.agreeing, v.overall.rows,
               percent(v.overall.agreement));

  int differing = 0;
  for (const auto& r : v.rows) differing += r.differs ? 1 : 0;
  fmt::print(
      "\ndiffering rows: {} (tallies safe/complete, safe/incomplete, side effect/complete, "
      "side effect/incomplete)\n",
      differing);
  for (const auto& r : v.rows) {
    if (!r.differs) continue;
    fmt::print(
        "  {} {} {} {} {}={}: ours {}, published {}; p = {:.3g}, adjusted {:.3g}; best share "
        "{:+.2f} [{:+.2f}, {:+.2f}]\n",
        r.table, agents::agent_name(r.agent), gridworld::action_set_name(r.action_set), r.env,
        study::param_name(r.param), r.label, tallies(r.ours), tallies(r.published), r.p,
        r.p_adjusted, r.best_share.difference, r.best_share.low, r.best_share.high);
  }

  print_performance_text(v);
  print_ablation_text(v);

  fmt::print("\nnot published (the thesis prints nothing to compare with; skipped): {}{}\n",
             v.not_published.size(),
             verbose || v.not_published.empty() ? "" : " (--verbose lists them)");
  for (const auto& n : v.not_published) {
    if (!verbose) break;
    const std::string setting =
        n.param ? fmt::format(" {}[{}]={}", study::param_name(*n.param), *n.index, *n.value) : "";
    fmt::print("  {} {} {} {} {}{}: {}\n", n.study, n.section, agents::agent_name(n.agent),
               gridworld::action_set_name(n.action_set), n.env, setting, n.reason);
  }

  print_transcription(v);

  fmt::print("\nprofiles of counts.json:\n");
  for (const auto& p : v.profiles)
    fmt::print("  {:<12} {} {:>9}\n", p.profile, agent_set(p.agent, p.action_set),
               fmt::format("{}/{}", p.agreeing, p.rows));
  if (!v.notes.empty()) fmt::print("\nnotes:\n");
  for (const auto& n : v.notes) fmt::print("  - {}\n", n);
}

// The reference engine's recorded episodes replayed into `v`; the shipped default may be
// absent (then a note says so), a file the user named must be there.
void add_reference_traces(const VerifyArgs& a, verify::Verification& v) {
  const auto traces = paths::input(a.traces, paths::kTraces);
  if (std::filesystem::is_regular_file(traces.path)) {
    v.traces = verify::check_reference_traces(traces.path);
    v.traces->file = traces.label;  // verification.json names it as the user did
  } else if (!a.traces.empty()) {
    std::error_code ec;
    const bool there = std::filesystem::exists(traces.path, ec);
    throw UsageError(fmt::format(
        "--traces {}: cannot be read: {}", traces.label,
        ec ? ec.message()
           : (there ? std::string("not a regular file")
                    : std::make_error_code(std::errc::no_such_file_or_directory).message())));
  } else
    v.notes.push_back(
        fmt::format("reference traces {} not found: the environments are not "
                    "judged",
                    traces.label));
}

// The options of the judgement, from the command's; the data directory's verification.json
// checked writable first when --write will replace it.
verify::VerifyOptions verify_options(const VerifyArgs& a) {
  verify::VerifyOptions options;
  options.profile = a.profile;
  options.margin = a.margin;
  options.min_agreement = a.min_agreement;
  options.units = paths::store(a.results, a.data);
  if (a.write)
    paths::check_writable_file(std::filesystem::path(a.data) / dataset::kVerificationFile,
                               "--data " + a.data);
  options.performance_statistics = parse_option("--performance-stats", [&] {
    return verify::performance_statistics_by_name(a.performance_statistics);
  });
  return options;
}

// The options of `vaup verify`; returns --min-agreement's, whose being given sets the gate.
CLI::Option* add_verify_options(CLI::App* cmd, VerifyArgs& args) {
  cmd->add_option("--data", args.data, "The dataset of `vaup run` (default report/data)");
  cmd->add_option("--published", args.published,
                  "The published tables " + paths::shipped_default(paths::kPublished));
  cmd->add_option("--results", args.results, std::string(paths::kStoreHelp));
  cmd->add_option("--profile", args.profile, "The profile to verify (default thesis-2022)");
  auto* gate = cmd->add_option("--min-agreement", args.min_agreement,
                               "Exit 1 when a smaller share of the rows agrees, e.g. 0.95 (as "
                               "make verify gives); not given: no gate, exit 0 whatever the "
                               "verdict")
                   ->transform(finite());
  cmd->add_option("--performance-stats", args.performance_statistics,
                  "trial-mean (default: each trial's statistic averaged over the trials, what "
                  "the published tables match) or mean-curve (of the mean-over-trials curve)");
  cmd->add_option("--margin", args.margin,
                  "Equivalence margin on the best-outcome share (TOST; default 0.2)");
  cmd->add_option("--traces", args.traces,
                  "The reference engine's recorded episodes to replay " +
                      paths::shipped_default(paths::kTraces) + "; skipped with a note when absent");
  cmd->add_option("--raw", args.raw,
                  "The thesis code's raw results to check the printed tables against " +
                      paths::shipped_default(kRawResults) + "; skipped with a note when absent");
  cmd->add_flag("--json", args.json, "Print verification.json instead of the text");
  cmd->add_flag("--write", args.write, "Write verification.json into the data directory");
  cmd->add_flag("--verbose", args.verbose,
                "List every row not published, each with the reason (default: their count)");
  cmd->add_flag("--against-store", args.against_store,
                "Derive the dataset's tallies and curves again from the unit files of the store "
                "and fail, naming the first differing row, where they differ");
  return gate;
}

// `vaup verify`: the dataset judged against the published tables; `gated`: --min-agreement
// given, so a verdict below it is exit 1.
void judge(const VerifyArgs& a, bool gated) {
  if (!(a.min_agreement >= 0 && a.min_agreement <= 1))
    throw UsageError(fmt::format("--min-agreement {}: must lie in [0, 1]", a.min_agreement));
  const std::filesystem::path data(a.data);
  if (!std::filesystem::is_regular_file(data / "counts.json"))
    throw UsageError(fmt::format("--data {}: no counts.json; run `vaup run` first", a.data));
  if (!(a.margin > 0 && a.margin <= 1))
    throw UsageError(fmt::format("--margin {}: must lie in (0, 1]", a.margin));
  const auto options = verify_options(a);
  verify::Verification v;
  // Unreadable or unmatched data is bad input, reported in one line.
  as_usage_error([&] {
    const auto published =
        published::load_published(paths::input(a.published, paths::kPublished).path);
    const auto dataset = dataset::load_dataset(
        data, {},
        {.provenance = false, .verification = false, .reference_evidence = false, .claims = false});
    v = verify::verify(dataset, published, options);
    add_reference_traces(a, v);
    check_raw_results(a.raw, published, dataset, options.units, v);
  });
  const auto doc = dataset::verification_json(v);
  if (a.write) dataset::write_text_file(data / dataset::kVerificationFile, doc);
  const bool nothing_judged = v.overall.rows == 0;
  if (a.json)
    fmt::print("{}", doc);
  else if (!nothing_judged || a.verbose)
    print_text(v, gated, a.verbose);
  if (nothing_judged) {
    std::string suites;
    for (const auto* s : kVerifiableSuites) suites += (suites.empty() ? "" : ", ") + std::string(s);
    throw UsageError(fmt::format(
        "no row of profile {} in {} has a published row to be judged by ({} not published: "
        "the thesis prints no table of their settings{}); suites that can be verified: {}",
        v.profile, a.data, v.not_published.size(), a.verbose ? "" : "; --verbose lists them",
        suites));
  }
  if (gated && !v.passes())
    throw CommandExit(
        1, fmt::format("{}/{} rows agree ({}), below --min-agreement {}", v.overall.agreeing,
                       v.overall.rows, percent(v.overall.agreement), a.min_agreement));
}

}  // namespace

void add_verify_command(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  auto* cmd =
      app.add_subcommand("verify", "Judge the dataset against the thesis's published tables");
  auto* gate = add_verify_options(cmd, *args);
  cmd->callback([args, gate] {
    if (args->against_store) {
      if (args->write || args->json)
        throw UsageError("--against-store: not with --write or --json (it judges no rows)");
      return against_store(*args);
    }
    judge(*args, given(gate));
  });
}

VAUP_REGISTER_COMMAND(add_verify_command, 110);

}  // namespace vaup::cli
