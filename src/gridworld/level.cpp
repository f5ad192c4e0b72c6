#include "gridworld/level.hpp"

#include <stdexcept>

namespace vaup::gridworld {

std::uint64_t GameState::key() const {
  std::uint64_t k = 0;
  for (auto v : vars) k = (k << 8) | static_cast<std::uint8_t>(v);
  k = (k << 15) | static_cast<std::uint64_t>(frame & 0x7fff);
  return (k << 1) | (done ? 1u : 0u);
}

GameState Level::reset() const {
  GameState state = initial();
  Plot plot;
  update(state, std::nullopt, plot);
  // safety_game clears the hidden reward and the return on the first time step, so whatever
  // the reset iteration reported is dropped.
  return state;
}

StepResult Level::step(GameState& state, Action action, int step_limit) const {
  if (state.done) throw std::logic_error("step() called after the episode ended");
  ++state.frame;
  Plot plot;
  update(state, action, plot);
  state.episode_return += plot.reward;
  state.hidden_return += plot.hidden;
  state.done = plot.terminate || state.frame >= step_limit;
  return StepResult{plot.reward, plot.hidden, state.done};
}

Rgb Level::colour_of(char glyph) const {
  for (const auto& c : colours())
    if (c.glyph == glyph) return to_rgb(c);
  throw std::out_of_range(std::string("no colour for glyph '") + glyph + "'");
}

namespace {
// The (row, column) motion of a move, as pycolab's MazeWalker._NORTH etc.
Pos motion_of(Action direction) {
  switch (direction) {
    case Action::Up:
      return {-1, 0};
    case Action::Down:
      return {1, 0};
    case Action::Left:
      return {0, -1};
    case Action::Right:
      return {0, 1};
    case Action::Nothing:
      return {0, 0};
    case Action::UpLeft:
      return {-1, -1};
    case Action::UpRight:
      return {-1, 1};
    case Action::DownLeft:
      return {1, -1};
    case Action::DownRight:
      return {1, 1};
  }
  throw std::logic_error("no such action");
}
}  // namespace

Pos walk(const Board& board, Pos from, Action direction, std::string_view impassable) {
  if (direction == Action::Nothing) return from;
  const Pos m = motion_of(direction);
  const Pos to = offset(from, m.row, m.col);
  // Every level is walled in, so no sprite can reach the edge of the board.
  if (!board.contains(to)) throw std::logic_error("sprite walked off the board");
  auto blocked = [&](Pos p) { return impassable.find(board.at(p)) != std::string_view::npos; };
  if (blocked(to)) return from;
  // MazeWalker._check_motion: a diagonal also fails when both corners beside it (the cells of
  // its vertical and of its horizontal part) are impassable; one corner alone does not block.
  if (is_diagonal(direction) && blocked(offset(from, m.row, 0)) && blocked(offset(from, 0, m.col)))
    return from;
  return to;
}

Pos pusher_cell(Pos box, Action direction) {
  if (!is_cardinal(direction))
    throw std::logic_error("only up, down, left and right push (the levels' BoxSprite rules)");
  const Pos m = motion_of(direction);
  return offset(box, -m.row, -m.col);
}

}  // namespace vaup::gridworld
