#include "cli/store_survey.hpp"

#include <fmt/format.h>

#include "cli/usage_error.hpp"

namespace vaup::cli {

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

void check_store_paths(const std::vector<study::Unit>& units,
                       const std::vector<study::ablation::AblationUnit>& tables,
                       const study::ResultStore& store) {
  for (const auto& rel : study::planned_paths(units, tables))
    if (const auto why = study::unusable_path(store.root(), rel); !why.empty())
      throw UsageError(fmt::format(
          "{}: {}, not a unit file vaup wrote; vaup neither reads nor replaces it: move it "
          "away, then run again",
          (store.root() / rel).string(), why));
}

}  // namespace vaup::cli
