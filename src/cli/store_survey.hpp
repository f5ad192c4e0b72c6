#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "study/ablation/ablation_unit.hpp"
#include "study/config/unit.hpp"
#include "study/store/force_marker.hpp"
#include "study/store/result_store.hpp"

namespace vaup::cli {

// What the store holds of each unit and ablation table a run would take up, read only (no lock,
// nothing written): what `vaup run --dry-run` lists and `vaup status` counts. A state other than
// Current is work a `vaup run` would do.
enum class ItemState {
  Current,    // stored, of this code: cached
  Missing,    // no file
  Corrupt,    // a file that cannot be used (not JSON, another unit's, inconsistent): recomputed
  Stale,      // of other code, and its kind was found changed (or it cannot be sampled): recomputed
  Unchecked,  // of other code (or none): its first trial is rerun; re-stamped if it agrees
  Forced,     // stored, but --force recomputes it
  Copied,     // no file; a twin (ResultStore::Twin) of this code is stored or computed now
};
std::string_view state_name(ItemState s);  // "current", "missing", "corrupt", ...

struct SurveyItem {
  std::string kind;  // "unit" or "ablation"
  std::string key;
  std::string label;
  std::string path;  // relative to the store
  std::string section;
  ItemState state = ItemState::Current;
  std::string detail;  // why (a corrupt file's problem, a stale kind's finding, shards' seeds)
};

struct Survey {
  std::vector<SurveyItem> items;  // units in plan order, then the tables
  int count(ItemState s) const;
  int to_run() const;  // items not Current
};

struct SurveyOptions {
  bool force = false;  // every stored item Forced (but those `marker` says were redone)
  // An interrupted forced run of this selection (force_marker.hpp): with or without `force`,
  // the stored items it has not redone yet are Forced, the others judged as without force.
  const study::ForceMarker* marker = nullptr;
  bool shared_store = false;  // as a shard sees it: units of other code are recomputed, unsampled
};

Survey survey_store(const std::vector<study::Unit>& units,
                    const std::vector<study::ablation::AblationUnit>& tables,
                    const study::ResultStore& store, const SurveyOptions& options = {});

// The store's forced-run marker (force_marker.hpp) when it is of `selection`. One of another
// selection is ignored, and a line on stderr says so and what `then` happens to it.
std::optional<study::ForceMarker> marker_of(const study::ResultStore& store,
                                            const std::string& selection, std::string_view then);

// Every file of the store the plan reads or writes (units, ablation tables and their seed
// pieces), refused with a UsageError (exit 2) naming the first that vaup could not have written
// there: a directory, a device, fifo or socket, or a symbolic link that leads out of the store.
// Called before anything is computed, so such a path stops a run at the start, not midway.
void check_store_paths(const std::vector<study::Unit>& units,
                       const std::vector<study::ablation::AblationUnit>& tables,
                       const study::ResultStore& store);

nlohmann::json item_json(const SurveyItem& item);
// "missing  3f2a… 5.2 counts noop mf-aup options lambda[5]=0.6662" (and the detail after " — ").
std::string item_line(const SurveyItem& item);

}  // namespace vaup::cli
