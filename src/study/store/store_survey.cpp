#include "study/store/store_survey.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "base/owned_file.hpp"
#include "study/code_fingerprint.hpp"
#include "study/store/staleness.hpp"

namespace vaup::study {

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

void survey_units(const std::vector<Unit>& units, const ResultStore& store,
                  const SurveyOptions& options, Survey& out) {
  const std::string fingerprint(code_fingerprint());
  StaleRecord record = load_stale_record(store);
  if (record.code_fingerprint != fingerprint) record = {fingerprint, {}};
  const bool forcing = options.force || options.marker != nullptr;
  // The label of the first unit of each key that the run computes (of units with twins): the
  // twins after it to be stored are stored from its trials.
  std::map<std::string, std::string> computed_keys;
  for (const auto& u : units) {
    SurveyItem item{"unit", u.key(), u.label(), u.relative_path().string(), u.section, {}, {}};
    // As run_units decides (scheduler.cpp), without running anything.
    auto loaded = store.load(u);
    if (loaded.result) {
      const bool redone =
          options.marker != nullptr &&
          options.marker->redone(store.root() / u.relative_path(), loaded.result->finished_at);
      const auto f = freshness_of(u, *loaded.result, fingerprint, record);
      const bool can_sample = !options.shared_store && !(u.rng == agents::RngKind::Reference &&
                                                         u.streams == StreamMode::ForkedPool);
      if (forcing && !redone) {
        item.state = ItemState::Forced;
        if (options.marker)
          item.detail = "finished before the forced run started " + options.marker->since();
      } else if (f == Freshness::Current) {
        item.state = ItemState::Current;
      } else if (f == Freshness::FoundStale) {
        item.state = ItemState::Stale;
        item.detail =
            "a sample of " + stale_kind(u) + " found a mismatch: " + record.kinds.at(stale_kind(u));
      } else {
        const std::string whose =
            f == Freshness::Unstamped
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
                     return freshness_of(u, r, fingerprint, record) == Freshness::Current;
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
}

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

}  // namespace vaup::study
