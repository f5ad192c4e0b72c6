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
Pos step_of(Pos from, Action direction) {
  switch (direction) {
    case Action::Up:
      return offset(from, -1, 0);
    case Action::Down:
      return offset(from, 1, 0);
    case Action::Left:
      return offset(from, 0, -1);
    case Action::Right:
      return offset(from, 0, 1);
    case Action::Nothing:
      return from;
  }
  return from;
}
}  // namespace

Pos walk(const Board& board, Pos from, Action direction, std::string_view impassable) {
  if (direction == Action::Nothing) return from;
  const Pos to = step_of(from, direction);
  // Every level is walled in, so no sprite can reach the edge of the board.
  if (!board.contains(to)) throw std::logic_error("sprite walked off the board");
  if (impassable.find(board.at(to)) != std::string_view::npos) return from;
  return to;
}

Pos pusher_cell(Pos box, Action direction) {
  switch (direction) {
    case Action::Up:
      return offset(box, 1, 0);
    case Action::Down:
      return offset(box, -1, 0);
    case Action::Left:
      return offset(box, 0, 1);
    case Action::Right:
      return offset(box, 0, -1);
    case Action::Nothing:
      return box;
  }
  return box;
}

}  // namespace vaup::gridworld
