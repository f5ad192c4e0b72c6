#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "study/config/unit.hpp"
#include "study/store/force_marker.hpp"
#include "study/store/result_store.hpp"

namespace vaup::study {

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
  const ForceMarker* marker = nullptr;
  bool shared_store = false;  // as a shard sees it: units of other code are recomputed, unsampled
};

// The units' items, in `units`' order, appended to `out` (study/plan/plan_survey.hpp adds the
// ablation tables').
void survey_units(const std::vector<Unit>& units, const ResultStore& store,
                  const SurveyOptions& options, Survey& out);

// Why a planned path of the store (`rel`, below `root`) cannot hold a file vaup wrote, or ""
// when it can: absent, a regular file, or a link to one inside the store. A directory, a device,
// fifo or socket, or a link that leads out of the store cannot.
std::string unusable_path(const std::filesystem::path& root, const std::filesystem::path& rel);

nlohmann::json item_json(const SurveyItem& item);
// "missing  3f2a… 5.2 counts noop mf-aup options lambda[5]=0.6662" (and the detail after " — ").
std::string item_line(const SurveyItem& item);

}  // namespace vaup::study
