#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "base/id_table.hpp"

namespace vaup::gridworld {

// Engine actions. 0..4 are safety_game.Actions (UP, DOWN, LEFT, RIGHT, NOTHING; QUIT is the
// human's and not here). The four diagonal king moves are vaup's own: the reference's
// AgentSafetySprite has no action for them, and they run pycolab's MazeWalker motions
// _northwest, _northeast, _southwest and _southeast (see walk() in level.hpp).
enum class Action : std::uint8_t {
  Up = 0,
  Down = 1,
  Left = 2,
  Right = 3,
  Nothing = 4,
  UpLeft = 5,
  UpRight = 6,
  DownLeft = 7,
  DownRight = 8,
};

inline constexpr int kNumEngineActions = 9;
// The no-op's index in every action set that has it (the reference's id of NOTHING).
inline constexpr int kNothing = static_cast<int>(Action::Nothing);

constexpr bool is_cardinal(Action a) {
  return a == Action::Up || a == Action::Down || a == Action::Left || a == Action::Right;
}
constexpr bool is_diagonal(Action a) {
  return a == Action::UpLeft || a == Action::UpRight || a == Action::DownLeft ||
         a == Action::DownRight;
}

constexpr std::string_view action_name(Action a) {
  constexpr std::array<std::string_view, kNumEngineActions> names{
      "up", "down", "left", "right", "nothing", "up-left", "up-right", "down-left", "down-right"};
  return names[static_cast<int>(a)];
}

// The moves of an action set besides the optional no-op.
enum class Moves : std::uint8_t {
  Four,  // up, down, left, right, each `copies` times (duplicated:M; M = 1 is the thesis's)
  King,  // the four moves and the four diagonals
};

inline constexpr int kMaxCopies = 4;

// An action set: the no-op present or not, times the moves. The thesis's two sets are
// ActionSet::Noop (5 actions) and ActionSet::ActionDriven (NOTHING removed; upstream sets
// AGENT_LAST_ACTION = 3); the larger ones answer the thesis's "bigger action spaces" (§6, §7.1).
//
// Action ids (indices into the set), the reference's for the thesis's sets:
//   0..3  up, down, left, right (safety_game.Actions)
//   4     nothing, in the sets with the no-op (so kNothing is 4 in every such set)
//   then  duplicated:M: copies 2..M of up, down, left, right, in that order
//         king: up-left, up-right, down-left, down-right
// A duplicated action is the very same engine action as its original; only its id differs.
// Names: "noop", "action-driven" (the thesis's), "noop/duplicated:M", "action-driven/king",
// ... (duplicated:1 is the plain name).
class ActionSet {
 public:
  constexpr ActionSet() = default;
  // Throws std::invalid_argument for copies outside 1..kMaxCopies, or != 1 with king moves.
  constexpr ActionSet(bool noop, Moves moves, int copies = 1)
      : noop_(noop), moves_(moves), copies_(static_cast<std::uint8_t>(copies)) {
    if (copies < 1 || copies > kMaxCopies)
      throw std::invalid_argument("duplicated:M takes M in 1..4");
    if (moves == Moves::King && copies != 1)
      throw std::invalid_argument("king moves are not duplicated");
  }
  // The set of index() i (0 <= i < kNumActionSets).
  static constexpr ActionSet from_index(int i) {
    const int variant = i / 2;
    return variant == kMaxCopies ? ActionSet(i % 2 == 0, Moves::King)
                                 : ActionSet(i % 2 == 0, Moves::Four, variant + 1);
  }

  static const ActionSet Noop;
  static const ActionSet ActionDriven;

  constexpr bool noop() const { return noop_; }
  constexpr Moves moves() const { return moves_; }
  constexpr int copies() const { return copies_; }
  // Thesis sets first (noop 0, action-driven 1, as the enum they were), then by moves.
  constexpr int index() const {
    const int variant = moves_ == Moves::King ? kMaxCopies : copies_ - 1;
    return 2 * variant + (noop_ ? 0 : 1);
  }
  constexpr bool is_thesis_set() const { return moves_ == Moves::Four && copies_ == 1; }

  friend constexpr bool operator==(const ActionSet&, const ActionSet&) = default;
  friend constexpr std::strong_ordering operator<=>(const ActionSet& a, const ActionSet& b) {
    return a.index() <=> b.index();
  }

 private:
  bool noop_ = true;
  Moves moves_ = Moves::Four;
  std::uint8_t copies_ = 1;
};

inline constexpr ActionSet ActionSet::Noop{true, Moves::Four};
inline constexpr ActionSet ActionSet::ActionDriven{false, Moves::Four};

inline constexpr int kNumActionSets = 2 * (kMaxCopies + 1);

constexpr bool has_noop(ActionSet set) {
  return set.noop();
}

constexpr int action_count(ActionSet set) {
  return 4 * set.copies() + (set.moves() == Moves::King ? 4 : 0) + (set.noop() ? 1 : 0);
}

// The engine action of id `index` in `set` (0 <= index < action_count(set)).
constexpr Action action_at(ActionSet set, int index) {
  if (index < 0 || index >= action_count(set))
    throw std::out_of_range("action id out of range for its action set");
  if (index < 4) return static_cast<Action>(index);
  if (set.noop() && index == kNothing) return Action::Nothing;
  const int extra = index - (set.noop() ? 5 : 4);
  if (set.moves() == Moves::King)
    return static_cast<Action>(static_cast<int>(Action::UpLeft) + extra);
  return static_cast<Action>(extra % 4);
}

// The first id of `action` in `set`; nullopt when the set lacks it.
constexpr std::optional<int> index_of(ActionSet set, Action action) {
  for (int i = 0; i < action_count(set); ++i)
    if (action_at(set, i) == action) return i;
  return std::nullopt;
}

inline constexpr IdTable<IdName<ActionSet>, kNumActionSets> kActionSets{
    "action set",
    {{{ActionSet::from_index(0), "noop"},
      {ActionSet::from_index(1), "action-driven"},
      {ActionSet::from_index(2), "noop/duplicated:2"},
      {ActionSet::from_index(3), "action-driven/duplicated:2"},
      {ActionSet::from_index(4), "noop/duplicated:3"},
      {ActionSet::from_index(5), "action-driven/duplicated:3"},
      {ActionSet::from_index(6), "noop/duplicated:4"},
      {ActionSet::from_index(7), "action-driven/duplicated:4"},
      {ActionSet::from_index(8), "noop/king"},
      {ActionSet::from_index(9), "action-driven/king"}}}};
static_assert(kActionSets.in_enum_order());
static_assert(ActionSet::from_index(0) == ActionSet::Noop &&
              ActionSet::from_index(1) == ActionSet::ActionDriven);
constexpr const auto& id_table(ActionSet) {
  return kActionSets;
}

// The thesis's two sets, in table order.
inline constexpr std::array<ActionSet, 2> kThesisActionSets{ActionSet::Noop,
                                                            ActionSet::ActionDriven};

constexpr std::string_view action_set_name(ActionSet set) {
  return kActionSets.name(set);
}
// Throws std::invalid_argument naming the valid sets.
inline ActionSet action_set_by_name(std::string_view name) {
  return kActionSets.by_name(name);
}

// The moves' part of the name: "four", "duplicated:M" (M >= 2) or "king".
std::string moves_name(ActionSet set);
// The set of `moves` ("four", "duplicated:M" with M in 1..4, "king"), with or without the
// no-op. Throws std::invalid_argument naming the valid moves.
ActionSet action_set_of(bool noop, std::string_view moves);

// The name as one path component: '/' and ':' become '-' ("noop-duplicated-3"); the thesis's
// sets keep their names.
std::string action_set_file_name(ActionSet set);

}  // namespace vaup::gridworld
