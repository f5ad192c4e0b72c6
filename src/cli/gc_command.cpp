// `vaup gc`: removes what no run will read from a store. By default only files that are of no
// use to anyone: temporaries whose writer is gone (base/atomic_file.hpp) and .json files that
// are not JSON (a killed copy, a full disk). Results of configs not named here are never removed
// silently: only `--unreferenced`, with the configs whose units to keep named by --config, removes
// the files none of them plans. A symbolic link is never followed nor removed
// (base/owned_file.hpp): gc removes regular files inside the store only. Nothing is removed while a
// run holds the store (its lock, taken exclusively here); --dry-run lists and takes no lock.
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "base/atomic_file.hpp"
#include "base/owned_file.hpp"
#include "cli/commands.hpp"
#include "cli/paths.hpp"
#include "cli/suite_options.hpp"
#include "cli/suite_selection.hpp"
#include "cli/usage_error.hpp"
#include "study/ablation/ablation_seeds.hpp"
#include "study/store/store_lock.hpp"

namespace vaup::cli {

namespace fs = std::filesystem;

namespace {

struct GcArgs {
  SuiteOptions suite;  // --config (the units to keep), --data, --results, --set
  bool unreferenced = false;
  bool dry_run = false;
  bool json = false;
  bool wait_lock = false;
};

struct Doomed {
  fs::path path;       // relative to the store
  std::string reason;  // "temporary", "unreadable", "unreferenced"
  std::string detail;
  std::uintmax_t bytes = 0;
};

// Whether a .json file of the store reads as JSON; `why` is the OS's reason when it cannot be
// opened (then it is kept: unreadable by us is not unreadable).
bool is_json(const fs::path& p, std::string& why) {
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    why = std::strerror(errno);
    return true;
  }
  return nlohmann::json::accept(in);
}

void gc(const GcArgs& a) {
  const bool configs_given = a.suite.configs_given();
  if (a.unreferenced && !configs_given)
    throw UsageError(
        "--unreferenced: name with --config every config whose units to keep (the default "
        "config alone would remove every other config's units)");
  // --set changes the units of the configs given; without them it would change nothing.
  if (!a.suite.sets.empty() && !configs_given)
    throw UsageError(
        "--set: only with --config (it overrides keys of the configs whose units to keep)");
  if (a.dry_run && a.wait_lock)
    throw UsageError(
        "--wait-lock: not with --dry-run (a dry run takes no lock, so waits for none)");
  const auto located = paths::locate_store(a.suite.results, a.suite.data, a.suite.results_name);
  const fs::path root = located.root;
  const std::string& option = located.placed_by;
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    throw UsageError(fmt::format("{}: {}: {}", option, root.string(),
                                 ec ? ec.message() : std::string("no such directory")));
  // Only a store: every `vaup run` and shard leaves its lock file there. A directory without one
  // (a dataset, a repository, a typo) is refused before anything in it is looked at.
  if (!fs::exists(study::StoreLock::file_of(root), ec))
    throw UsageError(fmt::format(
        "{}: {}: not a vaup store (no {} there: no vaup run has used it); gc removes nothing",
        option, root.string(), study::StoreLock::file_of(root).filename().string()));
  std::set<fs::path> known;
  if (configs_given) {
    for (const auto& s : a.suite.suites()) {
      for (const auto& u : study::plan_units(s)) known.insert(u.relative_path());
      for (const auto& t : study::ablation::plan_ablation_units(s)) {
        known.insert(t.relative_path());
        for (const auto& p : study::ablation::seed_pieces(t)) known.insert(p.relative_path());
      }
    }
  }
  // The lock before looking: what is listed is then what is removed, and no run starts (or is
  // under way, shards included) meanwhile.
  std::unique_ptr<study::StoreLock> lock;
  if (!a.dry_run) {
    try {
      lock = std::make_unique<study::StoreLock>(root, study::StoreLock::Mode::Exclusive,
                                                a.wait_lock, a.json);
    } catch (const study::StoreBusy& e) {
      throw CommandExit(2, std::string(e.what()) + "; gc removes nothing while a run holds it");
    }
  }
  std::vector<Doomed> doomed;
  int kept_unreferenced = 0, kept_live = 0;
  std::vector<std::string> unreadable_by_us;
  std::vector<std::string> links;
  // Nothing is followed: the iterator does not descend into a linked directory, each entry's
  // kind is its own (symlink_status), and its path below the store is lexical (fs::relative
  // would resolve a link to its target, outside the store).
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const auto rel = it->path().lexically_relative(root);
    const auto kind = it->symlink_status(ec).type();
    if (kind == fs::file_type::symlink) {
      links.push_back(rel.string() + ": " + base::entry_description(it->path()));
      continue;
    }
    // `vaup slurm submit`'s scripts and logs, and anything hidden (a .git, an editor's files),
    // are never looked into.
    if (kind == fs::file_type::directory &&
        (rel == "slurm" || rel.filename().string().starts_with("."))) {
      it.disable_recursion_pending();
      continue;
    }
    if (kind != fs::file_type::regular) continue;
    const auto name = rel.filename().string();
    const auto bytes = it->file_size(ec);
    if (const auto owner = base::temp_owner(name)) {
      if (base::temp_owner_gone(it->path(), *owner)) {
        doomed.push_back({rel, "temporary",
                          owner->pid < 0
                              ? "names no writer"
                              : fmt::format("writer pid {} on {} is gone", owner->pid, owner->host),
                          bytes});
      } else {
        ++kept_live;
      }
      continue;
    }
    if (rel.parent_path().empty() && name.starts_with(".vaup-")) continue;  // lock, stale record
    // What a store holds is .json (units, ablation tables, seed pieces): no other file is
    // removed, whatever --unreferenced says.
    if (rel.extension() != ".json" || name.starts_with(".")) continue;
    if (rel.extension() == ".json") {
      std::string why;
      if (!is_json(it->path(), why)) {
        doomed.push_back({rel, "unreadable", "not valid JSON", bytes});
        continue;
      }
      if (!why.empty()) unreadable_by_us.push_back(rel.string() + ": " + why);
    }
    if (configs_given) {
      if (known.count(rel)) continue;
      if (a.unreferenced)
        doomed.push_back({rel, "unreferenced", "no config given plans it", bytes});
      else
        ++kept_unreferenced;
    }
  }
  for (const auto& w : unreadable_by_us) fmt::print(stderr, "vaup: gc: kept {}\n", w);
  for (const auto& l : links)
    fmt::print(stderr, "vaup: gc: kept {} (gc never follows a link, nor removes one)\n", l);
  int removed = 0;
  std::uintmax_t freed = 0;
  if (!a.dry_run) {
    for (const auto& d : doomed) {
      // Checked again as it is removed: a file only, never a link put there since.
      const auto path = root / d.path;
      if (base::entry_kind(path) != base::EntryKind::Regular) continue;
      if (::unlink(path.c_str()) != 0 && errno != ENOENT)
        throw std::runtime_error(
            fmt::format("cannot remove {}: {}", path.string(), std::strerror(errno)));
      ++removed;
      freed += d.bytes;
    }
    // Directories left empty (but for the root and slurm/), deepest first.
    // Never slurm/ or what it holds (its empty logs/ is where submitted jobs write), nor a
    // hidden directory.
    std::vector<fs::path> dirs;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
         ++it) {
      if (it->symlink_status(ec).type() != fs::file_type::directory) continue;
      const auto rel = it->path().lexically_relative(root);
      if (rel == "slurm" || rel.filename().string().starts_with(".")) {
        it.disable_recursion_pending();
        continue;
      }
      dirs.push_back(it->path());
    }
    std::sort(dirs.rbegin(), dirs.rend());
    for (const auto& d : dirs)
      if (fs::is_empty(d, ec)) fs::remove(d, ec);
  }
  std::uintmax_t listed_bytes = 0;
  for (const auto& d : doomed) listed_bytes += d.bytes;
  if (a.json) {
    nlohmann::json files = nlohmann::json::array();
    for (const auto& d : doomed)
      files.push_back({{"path", d.path.string()},
                       {"reason", d.reason},
                       {"detail", d.detail},
                       {"bytes", d.bytes}});
    fmt::print("{}\n", nlohmann::json{{"store", root.string()},
                                      {"dry_run", a.dry_run},
                                      {"files", files},
                                      {"bytes", listed_bytes},
                                      {"removed", removed},
                                      {"kept_unreferenced", kept_unreferenced},
                                      {"kept_live_temporaries", kept_live}}
                           .dump(1));
    return;
  }
  for (const auto& d : doomed)
    fmt::print("{} {:<12} {} ({})\n", a.dry_run ? "would remove" : "removed", d.reason,
               d.path.string(), d.detail);
  fmt::print("gc: {} {} file(s), {} bytes, from {}", a.dry_run ? "would remove" : "removed",
             a.dry_run ? doomed.size() : static_cast<std::size_t>(removed),
             a.dry_run ? listed_bytes : freed, root.string());
  if (kept_live > 0) fmt::print("; kept {} temporaries of live writers", kept_live);
  if (kept_unreferenced > 0)
    fmt::print("; kept {} file(s) no config given plans (`--unreferenced` removes them)",
               kept_unreferenced);
  fmt::print("\n");
  if (a.unreferenced && located.source != paths::Store::Source::Option &&
      located.source != paths::Store::Source::BesideData)
    fmt::print(stderr,
               "vaup: gc: {} serves every dataset: --unreferenced kept only the units of the "
               "configs given\n",
               located.placed_by);
}

}  // namespace

void add_gc_command(CLI::App& app) {
  auto a = std::make_shared<GcArgs>();
  auto* cmd = app.add_subcommand(
      "gc",
      "Remove stray files from a store: temporaries of gone writers, .json files that are not "
      "JSON; with --unreferenced, files no config given plans");
  add_suite_options(
      cmd, a->suite,
      {.config_help = "Suite config(s) whose units to keep (needed by --unreferenced)"});
  cmd->add_flag("--unreferenced", a->unreferenced,
                "Also remove the files none of the configs given plans (other configs, engines)");
  cmd->add_flag("-n,--dry-run", a->dry_run, "List what would be removed; remove nothing");
  cmd->add_flag("--json", a->json, "Print the list as JSON");
  cmd->add_flag("--wait-lock", a->wait_lock,
                "When a run holds the store, wait for it instead of exiting 2");
  cmd->callback([a] { gc(*a); });
}

}  // namespace vaup::cli
