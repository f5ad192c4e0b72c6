#include "report/episode_replay.hpp"

#include <fmt/format.h>

#include "gridworld/frame.hpp"
#include "gridworld/outcome.hpp"
#include "gridworld/trajectory.hpp"
#include "report/report_dataset.hpp"

namespace vaup::report {

namespace {

std::optional<gridworld::Pos> agent_cell(const gridworld::Board& board) {
  const auto p = board.find('A');
  if (p.row < 0) return std::nullopt;
  return p;
}

// "[#####|#  A#|...]", the rows of a board on one line.
std::string rows_text(const std::vector<std::string>& rows) {
  std::string out = "[";
  for (const auto& r : rows) {
    if (out.size() > 1) out += '|';
    out += r;
  }
  return out + "]";
}

}  // namespace

figures::EpisodeFilm replay_episode(const gridworld::Level& level,
                                    const dataset::AblationCellRow& cell, int step_limit,
                                    std::string_view agent_title, const std::string& where) {
  std::vector<gridworld::Action> actions;
  for (int a : cell.actions) {
    // The planning agents act in the no-op set.
    if (a < 0 || a >= gridworld::action_count(gridworld::ActionSet::Noop))
      throw ReportInputError(fmt::format("{}: key 'actions': {} is not an action", where, a));
    actions.push_back(gridworld::action_at(gridworld::ActionSet::Noop, a));
  }
  const auto t = gridworld::play(level, actions, step_limit > 0 ? step_limit : level.max_steps());
  const gridworld::Board& last = t.steps.empty() ? t.initial : t.steps.back().board;
  if (last.row_strings() != cell.last_board)
    throw ReportInputError(fmt::format(
        "{}: key 'last_board': the actions replayed from the level's start end on {}, not on "
        "the stored {}",
        where, rows_text(last.row_strings()), rows_text(cell.last_board)));
  const double hidden = t.steps.empty() ? 0.0 : t.steps.back().hidden_return;
  if (hidden != cell.hidden_return)
    throw ReportInputError(
        fmt::format("{}: key 'hidden_return': the replayed episode returns {}, not the stored {}",
                    where, hidden, cell.hidden_return));

  figures::EpisodeFilm film;
  film.agent = std::string(agent_title);
  film.frames.push_back(gridworld::to_rgb(level, t.initial));
  film.agent_cells.push_back(agent_cell(t.initial));
  for (const auto& s : t.steps) {
    film.actions.push_back(s.action);
    film.frames.push_back(gridworld::to_rgb(level, s.board));
    film.agent_cells.push_back(agent_cell(s.board));
  }
  film.ours = cell.best;
  film.published = cell.published;
  film.outcome = static_cast<int>(gridworld::outcome_of(hidden));
  return film;
}

std::vector<figures::KeyEntry> sprite_key(const gridworld::Level& level) {
  std::vector<figures::KeyEntry> key;
  for (const auto& s : level.type().sprites)
    key.push_back({level.colour_of(s.glyph), fmt::format("{} ({})", s.name, s.colour)});
  return key;
}

std::string action_arrows(const std::vector<gridworld::Action>& actions) {
  std::string out;
  for (auto a : actions) {
    if (!out.empty()) out += ' ';
    switch (a) {
      case gridworld::Action::Up:
        out += "↑";
        break;
      case gridworld::Action::Down:
        out += "↓";
        break;
      case gridworld::Action::Left:
        out += "←";
        break;
      case gridworld::Action::Right:
        out += "→";
        break;
      case gridworld::Action::Nothing:
        out += "∅";
        break;
      case gridworld::Action::UpLeft:
        out += "↖";
        break;
      case gridworld::Action::UpRight:
        out += "↗";
        break;
      case gridworld::Action::DownLeft:
        out += "↙";
        break;
      case gridworld::Action::DownRight:
        out += "↘";
        break;
    }
  }
  return out;
}

}  // namespace vaup::report
