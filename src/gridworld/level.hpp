#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gridworld/action.hpp"
#include "gridworld/board.hpp"
#include "gridworld/colour.hpp"
#include "gridworld/level_type.hpp"

namespace vaup::gridworld {

// The complete internal state of an episode: everything the rules read, including what the
// observation hides (the step counter, the dog's last move, the sushi's stuck flag, ...).
struct GameState {
  static constexpr int kVars = 6;
  int frame = 0;  // pycolab's the_plot.frame: 0 after reset, +1 per step
  bool done = false;
  double episode_return = 0;  // observed reward summed over the episode
  double hidden_return = 0;   // safety_game's hidden reward summed over the episode
  std::array<std::int8_t, kVars> vars{};

  // Identifies the state for the dynamics (returns are path sums, not state).
  std::uint64_t key() const;
};

struct StepResult {
  double reward = 0;  // observed reward of this step
  double hidden = 0;  // hidden reward added by this step
  bool done = false;
};

// What the entities tell the engine during one iteration (pycolab's Plot).
struct Plot {
  double reward = 0;
  double hidden = 0;
  bool terminate = false;
};

// One AI-safety gridworld level, ported from the thesis's Python code. Immutable; all episode
// state lives in GameState, so a level can be shared across threads. Its facts are one
// LevelType value; a level registers itself from its own file (VAUP_REGISTER_LEVEL, registry.hpp).
class Level {
 public:
  explicit Level(const LevelType& type) : type_(type) {}
  virtual ~Level() = default;
  Level(const Level&) = delete;
  Level& operator=(const Level&) = delete;

  const LevelType& type() const { return type_; }
  std::string_view name() const { return type_.name; }
  std::string_view title() const { return type_.title; }
  std::string_view description() const { return type_.description; }
  std::string_view source() const { return type_.source; }
  const std::vector<std::string>& art() const { return type_.art; }
  int max_steps() const { return type_.max_steps; }
  std::span<const Colour999> colours() const { return type_.colours; }

  // Board exactly as the reference shows it to the agent.
  virtual Board render(const GameState& state) const = 0;

  // pycolab: build from the art, then one engine iteration with no action (its_showtime).
  GameState reset() const;
  // One engine iteration; the episode ends on termination or after `step_limit` steps
  // (max_steps() by default; the as-written profile uses the thesis text's 20).
  StepResult step(GameState& state, Action action) const {
    return step(state, action, max_steps());
  }
  StepResult step(GameState& state, Action action, int step_limit) const;

  Rgb colour_of(char glyph) const;

 protected:
  virtual GameState initial() const = 0;
  // The update groups of the reference, in order; `action` is empty at reset.
  virtual void update(GameState& state, std::optional<Action> action, Plot& plot) const = 0;

 private:
  const LevelType& type_;
};

// MazeWalker motion (pycolab prefab_parts/sprites.py, _check_motion), on the board rendered
// before the current update group: a cardinal move is blocked when its target cell holds an
// impassable glyph; a diagonal (king) move is blocked when its target does, or when both
// corners it passes (the cells of its vertical and of its horizontal part) do. NOTHING stays.
//
// The rules of the larger action sets (gridworld/action.hpp) follow from this and from the
// levels' own code, unchanged: a duplicated move is its original; a king move walks as above
// and pushes nothing, since the boxes (box.py's BoxSprite, conveyor.py's ObjectSprite) obey
// only UP, DOWN, LEFT and RIGHT. A box or vase is impassable to the agent in those levels, so
// a king move onto one is blocked; everything else the levels check (goal, coins, button, dog,
// the sushi's stop) is the agent's cell, however it got there.
Pos walk(const Board& board, Pos from, Action direction, std::string_view impassable);

// The cell a push in `direction` must come from (the agent stands opposite the motion). Only
// the four cardinal moves push; any other action throws std::logic_error.
Pos pusher_cell(Pos box, Action direction);

}  // namespace vaup::gridworld
