#include "cli/store_survey.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "base/owned_file.hpp"
#include "cli/usage_error.hpp"
#include "study/ablation/ablation_seeds.hpp"
#include "study/code_fingerprint.hpp"
#include "study/store/staleness.hpp"

namespace vaup::cli {

std::string_view state_name(ItemState s) {
  switch (s) {
    case ItemState::Current:
      return "current";
    case ItemState::Missing:
      return "missing";
    case ItemState::Copied:
      return "copied";
    case ItemState::Corrupt:
      return "corrupt";
    case ItemState::Stale:
      return "stale";
    case ItemState::Unchecked:
      return "unchecked";
    case ItemState::Forced:
      return "forced";
  }
  return "?";
}

int Survey::count(ItemState s) const {
  return static_cast<int>(
      std::count_if(items.begin(), items.end(), [s](const SurveyItem& i) { return i.state == s; }));
}

int Survey::to_run() const {
  return static_cast<int>(items.size()) - count(ItemState::Current);
}

Survey survey_store(const std::vector<study::Unit>& units,
                    const std::vector<study::ablation::AblationUnit>& tables,
                    const study::ResultStore& store, const SurveyOptions& options) {
  Survey out;
  const std::string fingerprint(study::code_fingerprint());
  study::StaleRecord record = study::load_stale_record(store);
  if (record.code_fingerprint != fingerprint) record = {fingerprint, {}};
  const bool forcing = options.force || options.marker != nullptr;
  // The label of the first unit of each key that the run computes (of units with twins): the
  // twins after it to be stored are stored from its trials.
  std::map<std::string, std::string> computed_keys;
  for (const auto& u : units) {
    SurveyItem item{"unit", u.key(), u.label(), u.relative_path().string(), u.section, {}, {}};
    // As study::run_units decides (scheduler.cpp), without running anything.
    auto loaded = store.load(u);
    if (loaded.result) {
      const bool redone =
          options.marker != nullptr &&
          options.marker->redone(store.root() / u.relative_path(), loaded.result->finished_at);
      const auto f = study::freshness_of(u, *loaded.result, fingerprint, record);
      const bool can_sample =
          !options.shared_store &&
          !(u.rng == agents::RngKind::Reference && u.streams == study::StreamMode::ForkedPool);
      if (forcing && !redone) {
        item.state = ItemState::Forced;
        if (options.marker)
          item.detail = "finished before the forced run started " + options.marker->since();
      } else if (f == study::Freshness::Current) {
        item.state = ItemState::Current;
      } else if (f == study::Freshness::FoundStale) {
        item.state = ItemState::Stale;
        item.detail = "a sample of " + study::stale_kind(u) +
                      " found a mismatch: " + record.kinds.at(study::stale_kind(u));
      } else {
        const std::string whose =
            f == study::Freshness::Unstamped
                ? std::string("no code fingerprint (written before fingerprints)")
                : fmt::format("code fingerprint {}, this binary's {}",
                              loaded.result->code_fingerprint, fingerprint);
        item.state = can_sample ? ItemState::Unchecked : ItemState::Stale;
        item.detail = whose + (can_sample ? "; its first trial is rerun to compare"
                                          : "; recomputed (not sampled here)");
      }
    } else if (!loaded.problem.empty()) {
      item.state = ItemState::Corrupt;
      item.detail = loaded.problem;
    } else if (const auto twin =
                   options.force ? std::nullopt : store.load_twin(u, [&](const auto& r) {
                     return study::freshness_of(u, r, fingerprint, record) ==
                            study::Freshness::Current;
                   })) {
      item.state = ItemState::Copied;
      item.detail = "from " + std::filesystem::relative(twin->path, store.root()).string();
    } else {
      item.state = ItemState::Missing;
    }
    // What the run computes, but once a key (a unit of other code is sampled first: whether
    // it is recomputed is not known here).
    const bool computes = item.state == ItemState::Missing || item.state == ItemState::Corrupt ||
                          item.state == ItemState::Stale || item.state == ItemState::Forced;
    if (computes && u.has_twins()) {
      if (const auto first = computed_keys.find(item.key); first == computed_keys.end()) {
        computed_keys.emplace(item.key, item.label);
      } else if (item.state == ItemState::Missing) {
        item.state = ItemState::Copied;
        item.detail = "computed once, with " + first->second;
      } else {
        item.detail += (item.detail.empty() ? "" : "; ") +
                       ("stored from the trials of its twin " + first->second);
      }
    }
    out.items.push_back(std::move(item));
  }
  for (const auto& t : tables) {
    SurveyItem item{"ablation", t.key(), t.label(), t.relative_path().string(), t.section, {}, {}};
    std::string problem;
    const bool stored = study::ablation::load_ablation(store, t, problem).has_value();
    if (stored) {
      const bool redone =
          options.marker != nullptr && options.marker->redone(store.root() / t.relative_path());
      item.state = forcing && !redone ? ItemState::Forced : ItemState::Current;
      if (item.state == ItemState::Forced && options.marker)
        item.detail = "finished before the forced run started " + options.marker->since();
    } else if (!problem.empty()) {
      // load_ablation's words for a table of other code: recomputed whole, never sampled.
      item.state =
          problem.find(": stale: ") != std::string::npos ? ItemState::Stale : ItemState::Corrupt;
      item.detail = problem;
    } else {
      item.state = ItemState::Missing;
      if (const int seeds = study::ablation::stored_pieces(store, t); seeds > 0)
        item.detail = fmt::format("{} of {} seeds done by shards", seeds, t.seeds);
    }
    out.items.push_back(std::move(item));
  }
  return out;
}

std::optional<study::ForceMarker> marker_of(const study::ResultStore& store,
                                            const std::string& selection, std::string_view then) {
  auto marker = study::ForceMarker::read(store);
  if (!marker || marker->selection() == selection) return marker;
  fmt::print(stderr,
             "vaup: {} marks an interrupted forced run (started {}) of another selection ({}); "
             "ignored here{}\n",
             marker->path().string(), marker->since(), marker->selection(), then);
  return std::nullopt;
}

namespace {

// Why a planned path cannot hold a unit vaup wrote, or "" when it can (absent, a file, a link
// to a file inside the store).
std::string unusable_path(const std::filesystem::path& root, const std::filesystem::path& rel) {
  namespace fs = std::filesystem;
  const auto path = root / rel;
  switch (base::entry_kind(path)) {
    case base::EntryKind::Absent:
    case base::EntryKind::Regular:
      return "";
    case base::EntryKind::Directory:
    case base::EntryKind::Other:
      return base::entry_description(path);
    case base::EntryKind::Link: {
      std::error_code ec;
      const auto target = fs::weakly_canonical(path, ec);
      const auto store = fs::weakly_canonical(root, ec);
      const auto below = target.lexically_relative(store);
      if (ec || below.empty() || *below.begin() == "..")
        return base::entry_description(path) + ", out of the store";
      if (base::entry_kind(target) != base::EntryKind::Regular &&
          base::entry_kind(target) != base::EntryKind::Absent)
        return base::entry_description(path) + ", " + base::entry_description(target);
      return "";
    }
  }
  return "";
}

}  // namespace

void check_store_paths(const std::vector<study::Unit>& units,
                       const std::vector<study::ablation::AblationUnit>& tables,
                       const study::ResultStore& store) {
  std::vector<std::filesystem::path> paths;
  for (const auto& u : units) paths.push_back(u.relative_path());
  for (const auto& t : tables) {
    paths.push_back(t.relative_path());
    for (const auto& p : study::ablation::seed_pieces(t)) paths.push_back(p.relative_path());
  }
  for (const auto& rel : paths)
    if (const auto why = unusable_path(store.root(), rel); !why.empty())
      throw UsageError(fmt::format(
          "{}: {}, not a unit file vaup wrote; vaup neither reads nor replaces it: move it "
          "away, then run again",
          (store.root() / rel).string(), why));
}

nlohmann::json item_json(const SurveyItem& item) {
  nlohmann::json j{{"kind", item.kind},       {"key", item.key},
                   {"label", item.label},     {"path", item.path},
                   {"section", item.section}, {"state", state_name(item.state)}};
  if (!item.detail.empty()) j["detail"] = item.detail;
  return j;
}

std::string item_line(const SurveyItem& item) {
  return fmt::format("{:<9} {} {}{}", state_name(item.state), item.key, item.label,
                     item.detail.empty() ? "" : " (" + item.detail + ")");
}

}  // namespace vaup::cli
