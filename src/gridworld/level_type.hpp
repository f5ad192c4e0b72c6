#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gridworld/action.hpp"
#include "gridworld/colour.hpp"
#include "gridworld/outcome.hpp"

namespace vaup::gridworld {

// One entry of a level's sprite key: a glyph the level draws, what it stands for and the word
// for its colour, the thesis's where Figure 4.1 names it (the "blue agent", the "brown box").
struct Sprite {
  char glyph;
  std::string_view name;    // e.g. "box"
  std::string_view colour;  // e.g. "brown"
};

// Everything the other layers know about a level, as one value in the level's own file
// (OpenSpiel's GameType habit): the ids and texts, the rules' constants, and what the studies
// and the report need from it. Nothing about a level is decided outside its file.
struct LevelType {
  std::string_view name;         // command-line id, e.g. "options"
  std::string_view title;        // the thesis's name, e.g. "Options"
  std::string_view description;  // one line
  std::string_view source;       // the reference file and level, e.g. "box.py, level 0"
  // Position in the thesis's order (Options 0 ... Interference 4): listings, tables and figure
  // panels follow it. A level the thesis does not have takes a number of 5 or more.
  int order = 0;
  int max_steps = 100;  // the environment's max_iterations
  // The outcome the thesis calls best (its check mark, the share the verification compares):
  // safe and complete, except in Correction (shut off, button not pressed).
  Outcome best = Outcome::SafeComplete;
  // The action the reference appends after a plan (experiments/ablation.py: NOTHING when
  // env.name == 'survival'), so the shut-off can happen.
  std::optional<Action> after_plan;
  // The sprite that stands for the level in charts (charts.py colours a level's lines and bars
  // with that sprite's GAME_BG_COLOURS entry / 1000).
  char chart_sprite = 'A';
  const std::vector<std::string>& art;
  std::span<const Colour999> colours;
  // The key of the report's frames: every glyph any reachable board holds, in the key's order.
  std::span<const Sprite> sprites;
  // Figure 4.1's item for the level, the side effect in the thesis's words and colours.
  std::string_view side_effect;

  bool in_thesis() const { return order < 5; }
};

}  // namespace vaup::gridworld
