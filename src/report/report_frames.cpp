// Appendix A.3, Figures A.1-A.15: every ablation cell's evaluation episode replayed from the
// level's start, as a filmstrip per table and level (LaTeX and Markdown) and as an animated GIF
// per cell (Markdown), our mark beside the published one.
#include <fmt/core.h>

#include <array>
#include <stdexcept>

#include "agents/profile.hpp"
#include "gridworld/registry.hpp"
#include "report/episode_replay.hpp"
#include "report/report_parts.hpp"

namespace vaup::report {

namespace {

std::string mark_text(std::optional<bool> passed) {
  return !passed ? std::string(kNone) : *passed ? "✓" : "✗";
}

std::string outcome_text(int outcome) {
  constexpr std::array<std::string_view, 4> kText{
      "side effect, incomplete", "side effect, complete", "no side effect, incomplete",
      "no side effect, complete"};
  return std::string(kText.at(static_cast<std::size_t>(outcome)));
}

std::string table_slug(std::string_view table) {
  std::string s(table);
  for (auto& c : s)
    if (c == '.') c = '-';
  return s;
}

}  // namespace

Json appendix_frames_context(const DataIndex& index, std::vector<FigureJob>& figures) {
  // The thesis's subsections and captions, A.3.1's as printed (it shows Table 5.1's agents).
  struct Group {
    std::string_view table;
    std::string_view heading;
    std::string_view caption;
  };
  constexpr std::array<Group, 3> kGroups{{
      {"5.1", "A.3.1. vAUP in action-driven environments", "vAUP in action-driven environments"},
      {"5.2", "A.3.2. vAUP in comparison with AUP", "vAUP in comparison with AUP"},
      {"5.3", "A.3.3. vAUP in action-driven environments", "vAUP in action-driven environments"},
  }};
  const std::string file = (index.data().dir / dataset::kAblationFile).string();
  Json groups = Json::array();
  int number = 1;
  for (const auto& g : kGroups) {
    const auto* run = index.ablation(g.table);
    // The published marks as Tables 5.1-5.3 print them (the same source as the section's table).
    const auto* published = published::find_ablation(index.published(), g.table);
    const auto published_mark = [&](std::string_view agent,
                                    std::string_view env) -> std::optional<bool> {
      if (published)
        for (const auto& c : published->cells)
          if (c.agent == agent && c.env == env) return c.best;
      return std::nullopt;
    };
    // The run's own episode limit (0: each level's), as the study stepped it.
    int step_limit = 0;
    if (run) try {
        step_limit = agents::rules_of(agents::profile_by_name(run->profile)).step_limit;
      } catch (const std::invalid_argument& e) {
        throw ReportInputError(
            fmt::format("{}: table {}: key 'profile': {}", file, g.table, e.what()));
      }
    Json items = Json::array();
    for (const auto* level : gridworld::thesis_levels()) {
      Json item{
          {"number", fmt::format("A.{}", number++)},
          {"caption", fmt::format("Last recorded frame of {} in {}", g.caption, level->title())},
          {"table", g.table},
          {"level", level->title()}};
      figures::FilmstripFigure f;
      f.key = sprite_key(*level);
      Json episodes = Json::array();
      if (run) {
        for (const auto& agent : run->agents) {
          const auto* cell = run->cell(agent, level->name());
          if (!cell || cell->last_board.empty()) continue;
          const std::string where =
              fmt::format("{}: table {} cell {} {}", file, g.table, agent, level->name());
          auto film = replay_episode(*level, *cell, step_limit, agent_title(agent), where);
          film.published = published_mark(agent, level->name());
          const std::string gif =
              fmt::format("episode-{}-{}-{}", table_slug(g.table), level->name(), agent);
          episodes.push_back(
              {{"agent", film.agent},
               {"ours", mark_text(film.ours)},
               {"published", mark_text(film.published)},
               {"gif", gif},
               {"actions", film.actions.empty() ? std::string(kNone) : action_arrows(film.actions)},
               {"steps", std::to_string(film.actions.size())},
               {"outcome", outcome_text(film.outcome)}});
          figures.push_back({gif, figures::EpisodeAnimation{film}});
          f.episodes.push_back(std::move(film));
        }
      }
      if (!f.episodes.empty()) {
        const std::string stem = fmt::format("frames-{}-{}", table_slug(g.table), level->name());
        item["stem"] = stem;
        item["seed"] = std::to_string(run->seed);
        item["episodes"] = std::move(episodes);
        figures.push_back({stem, std::move(f)});
      }
      items.push_back(std::move(item));
    }
    groups.push_back(
        {{"heading", g.heading}, {"table", g.table}, {"ran", run != nullptr}, {"figures", items}});
  }
  return Json{{"groups", groups}};
}

}  // namespace vaup::report
