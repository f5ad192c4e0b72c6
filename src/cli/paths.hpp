#pragma once

// Where vaup reads and writes, in one place. The rules:
//
// 1. What vaup ships (templates/, the suites experiments/*.json, the published tables
//    experiments/published/, experiments/reference/, tests/data/) lies in its share directory,
//    laid out as in the source tree. The share directory is found from the binary, never from
//    the current directory: an installed vaup (<prefix>/bin/vaup) reads <prefix>/share/vaup; the
//    vaup of a build tree reads the source tree it was built from.
// 2. A default input is always the shipped file. A path named on the command line is read as
//    given; a relative one that does not exist there is read from the share directory, so
//    `--config experiments/quick.json` works from any directory.
// 3. What vaup writes goes where the user says, by default under the current directory: the
//    dataset into report/data, the report into report/.
// 4. One unit store serves every dataset, so a variant reuses each unit already computed: the
//    store --results (slurm submit: --store) names, else $VAUP_STORE, else the user's cache
//    ($XDG_CACHE_HOME/vaup/units, ~/.cache/vaup/units without it). A store already beside the
//    dataset (<data>/units with a run's lock file in it) stays that dataset's store: nothing
//    computed there is left behind.
// 5. An input that cannot be read is an error naming the path and the OS's reason.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vaup::cli::paths {

// The help of every --results option (rule 4).
inline constexpr std::string_view kStoreHelp =
    "Unit result store (default: $VAUP_STORE, else the shared $XDG_CACHE_HOME/vaup/units or "
    "~/.cache/vaup/units; <data>/units where a run made one)";

// Output defaults (rule 3), relative to the current directory.
inline constexpr std::string_view kData = "report/data";
inline constexpr std::string_view kReportOut = "report";

// Shipped inputs (rule 1), relative to the share directory.
inline constexpr std::string_view kThesisConfig = "experiments/thesis.json";
inline constexpr std::string_view kTextVsCodeConfig = "experiments/text_vs_code.json";
inline constexpr std::string_view kPublished = "experiments/published";
inline constexpr std::string_view kPublishedTallies = "experiments/published/tallies.json";
inline constexpr std::string_view kClaims = "experiments/claims.json";
inline constexpr std::string_view kReferenceRuns = "experiments/reference/ablation_runs.json";
inline constexpr std::string_view kTemplates = "templates";
inline constexpr std::string_view kTraces = "tests/data/env_traces.json";
inline constexpr std::string_view kFixtures = "tests/data/reference_trials";

// vaup's share directory (rule 1); throws CommandExit (exit 1) naming where it looked when
// there is none (a binary copied away from its install or build tree).
const std::filesystem::path& share_dir();

// An input file or directory: `label` as the user gave it (or the shipped name of a default),
// which is what records such as provenance.json keep; `path` where it is read.
struct Input {
  std::string label;
  std::filesystem::path path;
};

// Rule 2: `given` as the user named it, or the shipped `fallback` when `given` is empty.
Input input(const std::string& given, std::string_view fallback);
// The same for a repeatable option: every given path, or the one shipped default.
std::vector<Input> inputs(const std::vector<std::string>& given, std::string_view fallback);
// Rule 2 for a path named by the user or recorded by an earlier run (provenance.json's
// configs): as it is when it exists or is absolute, else the shipped file of that name if there
// is one, else as it is (so that the error names it).
std::filesystem::path named_input(const std::filesystem::path& named);

// Rule 4: where a command's store is and what placed it there.
struct Store {
  std::filesystem::path root;
  enum class Source { Option, Environment, BesideData, Shared } source;
  // What placed it, for errors and `vaup status`: "--results R", "VAUP_STORE", "--data D"
  // (a store beside the dataset) or "the shared store".
  std::string placed_by;
};
// The store from --results (or --store; `results_option` names it) and --data, and the
// environment (getenv). A path that is there but no directory, or lies under a file, is a
// UsageError naming what placed it, the path and the OS's reason (one line, instead of one
// "unusable" line per unit); one not there is an empty store. No --results, no VAUP_STORE and
// neither XDG_CACHE_HOME nor HOME set is a UsageError saying so.
Store locate_store(const std::string& results, const std::string& data,
                   std::string_view results_option = "--results");
// locate_store's root.
std::filesystem::path store(const std::string& results, const std::string& data,
                            std::string_view results_option = "--results");
// The shared store of rule 4 from the environment alone ($VAUP_STORE, $XDG_CACHE_HOME, $HOME).
std::filesystem::path shared_store();

// Outputs checked before anything is computed (rule 5 for what vaup writes): `dir` can be
// created (its nearest existing ancestor is a directory) and written in (a file is created and
// removed there), else a UsageError "OPTION: cannot write in DIR: <the OS's reason>". Root's
// writes pass permission bits, so only the real attempt tells.
void check_writable_dir(const std::filesystem::path& dir, const std::string& option);
// The same for a file to write: not a directory, and its directory writable.
void check_writable_file(const std::filesystem::path& file, const std::string& option);

// Help text for a shipped default: "(default: the shipped experiments/thesis.json)".
std::string shipped_default(std::string_view relative);

}  // namespace vaup::cli::paths
