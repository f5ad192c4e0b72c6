#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/owned_file.hpp"
#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/usage_error.hpp"
#include "dataset/dataset.hpp"
#include "dataset/extensions.hpp"
#include "dataset/manifest.hpp"
#include "gridworld/action.hpp"
#include "published/published_tables.hpp"
#include "study/config/suite_config.hpp"
#include "study/store/result_store.hpp"
#include "verify/claim_spec.hpp"
#include "verify/extensions.hpp"

namespace vaup::cli {

namespace {
inline constexpr std::string_view kExtensionsConfig = "experiments/extensions.json";
inline constexpr std::string_view kActionsConfig = "experiments/extensions-actions.json";

struct ExtensionsArgs {
  std::vector<std::string> configs;  // empty: the shipped extensions.json and -actions.json
  std::string data{paths::kData};
  std::string results;  // empty: paths::store's rule 4
  std::string claims;
  std::string published;
  std::string out;           // empty: <data>/extensions.json
  std::string reseeds_from;  // a dataset directory: question 5 from it, the rest from --out
  bool write = false;
};
}  // namespace

namespace {

void add_extensions_options(CLI::App* cmd, ExtensionsArgs& args) {
  cmd->add_option("-c,--config", args.configs,
                  "An extensions suite, repeatable; all are read as one and every unit of each "
                  "must be in the store (default: the shipped experiments/extensions.json and, "
                  "when its units are in the store, experiments/extensions-actions.json; when "
                  "none are, the action sets it alone holds are named as missing)");
  cmd->add_option("--data", args.data, "The dataset directory (default report/data)");
  cmd->add_option("--results", args.results, std::string(paths::kStoreHelp));
  cmd->add_option(
      "--claims", args.claims,
      "The claims judged on each reseeded suite " + paths::shipped_default(paths::kClaims));
  cmd->add_option("--published", args.published,
                  "The published tables " + paths::shipped_default(paths::kPublished));
  cmd->add_option("-o,--out", args.out,
                  "Where --write puts the record (default <data>/extensions.json)");
  cmd->add_option("--reseeds-from", args.reseeds_from,
                  "Judge the reseeded suites (question 5) again from this dataset directory "
                  "(e.g. report/data/extensions-full) instead of the store, keeping the rest of "
                  "the record in --out, which must exist; -c defaults to the suites it names");
  cmd->add_flag("--write", args.write, "Write the record to --out");
}

// A file of the user's at the record's name is refused before anything is measured, never
// replaced: ours is a dataset record or an extensions record ("vaup-extensions/N").
void check_record_replaceable(const std::filesystem::path& out_path) {
  try {
    base::check_replaceable(
        out_path,
        [](const std::filesystem::path& p) {
          if (dataset::written_by_vaup(p)) return true;
          const auto text = base::read_head(p, std::size_t{1} << 26);
          const auto j = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
          return j.is_object() && j.contains("format") && j["format"].is_string() &&
                 j["format"].get<std::string>().starts_with("vaup-extensions/");
        },
        "vaup extensions");
  } catch (const base::ForeignFile& foreign) {
    throw UsageError(foreign.what());
  }
}

// A suite as the record names it: as the user did (paths.hpp), the shipped one for none.
study::SuiteConfig load_named_suite(const std::string& name, std::string_view shipped) {
  const auto config = paths::input(name, shipped);
  auto suite = study::load_suite(config.path);
  suite.file = config.label;
  return suite;
}

// --reseeds-from: the record in `out_path` with its reseeded suites (question 5) judged again
// from that dataset directory; the suites are -c's, else those the record names ("A + B").
dataset::Extensions rejudge_reseeds(const ExtensionsArgs& a,
                                    const std::filesystem::path& out_path) {
  auto e = dataset::load_file<dataset::Extensions>(out_path, "run `vaup extensions --write`");
  std::vector<std::string> names = a.configs;
  if (names.empty()) {
    std::string rest = e.config;
    for (auto at = rest.find(" + "); at != std::string::npos; at = rest.find(" + ")) {
      names.push_back(rest.substr(0, at));
      rest = rest.substr(at + 3);
    }
    names.push_back(rest);
  }
  std::vector<study::SuiteConfig> suites;
  for (const auto& name : names) suites.push_back(load_named_suite(name, kExtensionsConfig));
  const auto claims_file = paths::input(a.claims, paths::kClaims);
  auto claims = verify::load_claims(claims_file.path);
  claims.file = claims_file.label;
  if (claims.file.string() != e.claims)
    throw UsageError(fmt::format("{}: judged with {}, not {}; give --claims {}", out_path.string(),
                                 e.claims, claims.file.string(), e.claims));
  const auto published =
      published::load_published(paths::input(a.published, paths::kPublished).path);
  dataset::Wanted wanted;
  wanted.verification = false;
  wanted.claims = false;
  wanted.reference_evidence = false;
  wanted.provenance = false;
  const auto data = dataset::load_dataset(a.reseeds_from, {}, wanted);
  verify::judge_reseeds(suites, data, claims, published, e);
  return e;
}

// Without -c: the shipped extensions.json, and extensions-actions.json when its units are in
// the store (none: a note naming the action sets left out; some: a UsageError naming the first
// missing).
std::vector<study::SuiteConfig> shipped_suites(const study::ResultStore& store) {
  std::vector<study::SuiteConfig> suites;
  suites.push_back(load_named_suite("", kExtensionsConfig));
  auto actions = load_named_suite("", kActionsConfig);
  const auto p = verify::suite_presence(actions, store);
  if (p.stored == 0) {
    std::string sets;
    for (const auto set : p.action_sets)
      sets += (sets.empty() ? "" : ", ") + std::string(gridworld::action_set_name(set));
    // A note, not the command's output: on stderr, as the run commands' notes are.
    fmt::print(stderr,
               "vaup: {}: none of its {} units in {}: the record leaves out the action sets {} "
               "(the chapter names them as missing; `vaup run -c {} --no-dataset --results {}` "
               "computes them)\n",
               actions.file.string(), p.units, store.root().string(), sets, kActionsConfig,
               store.root().string());
  } else if (p.stored < p.units) {
    throw UsageError(
        fmt::format("{}: {} of its {} units in {} (first missing: {}); run `vaup run -c {} "
                    "--no-dataset --results {}` to finish it",
                    actions.file.string(), p.stored, p.units, store.root().string(),
                    p.first_missing, kActionsConfig, store.root().string()));
  } else {
    suites.push_back(std::move(actions));
  }
  return suites;
}

// The record measured on the store's units of the suites (-c's, else the shipped ones).
dataset::Extensions measure_from_store(const ExtensionsArgs& a) {
  const study::ResultStore store(paths::store(a.results, a.data));
  std::vector<study::SuiteConfig> suites;
  if (a.configs.empty())
    suites = shipped_suites(store);
  else
    for (const auto& name : a.configs) suites.push_back(load_named_suite(name, kExtensionsConfig));
  const auto claims_file = paths::input(a.claims, paths::kClaims);
  auto claims = verify::load_claims(claims_file.path);
  claims.file = claims_file.label;
  const auto published =
      published::load_published(paths::input(a.published, paths::kPublished).path);
  return verify::measure_extensions(suites, store, claims, published);
}

void print_extensions(const dataset::Extensions& e) {
  fmt::print("{}\n", e.config);
  fmt::print(
      "{} runs at the defaults, {} contrasts, {} homogeneity tests ({} rejected), {} "
      "reseeded suites\n",
      e.runs.size(), e.contrasts.size(), e.homogeneity.size(),
      std::count_if(e.homogeneity.begin(), e.homogeneity.end(),
                    [](const auto& t) { return t.rejected; }),
      e.reseeds.size());
  int sets = 0, sets_clear = 0;
  for (const auto& c : e.contrasts)
    if (c.question == "actions") {
      ++sets;
      sets_clear += c.clear ? 1 : 0;
    }
  fmt::print("  action-set contrasts (question 2): {} ({} clear)\n", sets, sets_clear);
  for (const auto& t : e.homogeneity)
    fmt::print("  rand {:<13} {:<12} {:<11} X2 = {:7.2f} df {:2} p = {:.4f} (Holm {:.4f})\n",
               gridworld::action_set_name(t.action_set), t.env, study::param_name(t.param),
               t.statistic, t.df, t.p_permutation, t.p_adjusted);
  if (!e.reseeds.empty()) {
    int agree = 0, marks = 0;
    for (const auto& m : e.marks) {
      agree += m.agree;
      marks += static_cast<int>(m.ours.size());
    }
    fmt::print("  reseeded marks agreeing with the published: {} of {}\n", agree, marks);
    for (const auto& c : e.reseed_claims)
      fmt::print("  claim {:<4} supported in {} of {} suites{}\n", c.id, c.supported,
                 c.verdicts.size(),
                 c.pooled ? fmt::format("; pooled over them: {}", dataset::name_of(*c.pooled))
                          : std::string());
  }
}

void run_extensions(const ExtensionsArgs& a) {
  const auto out_path = a.out.empty() ? std::filesystem::path(a.data) / dataset::kExtensionsFile
                                      : std::filesystem::path(a.out);
  if (a.write) check_record_replaceable(out_path);
  const auto e = as_usage_error([&] {
    return a.reseeds_from.empty() ? measure_from_store(a) : rejudge_reseeds(a, out_path);
  });
  print_extensions(e);
  if (a.write) {
    try {
      dataset::write_text_file(out_path, dataset::extensions_json(e));
    } catch (const dataset::DatasetError& err) {
      throw UsageError(err.what());
    }
    fmt::print("wrote {}\n", out_path.string());
  }
}

}  // namespace

void add_extensions_command(CLI::App& app) {
  auto args = std::make_shared<ExtensionsArgs>();
  auto* cmd = app.add_subcommand(
      "extensions",
      "Beyond the thesis: randn's k, adv's scale, rand's homogeneity and the reseeded suites");
  add_extensions_options(cmd, *args);
  cmd->callback([args] { run_extensions(*args); });
}

VAUP_REGISTER_COMMAND(add_extensions_command, 180);

}  // namespace vaup::cli
