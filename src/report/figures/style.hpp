#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "gridworld/level.hpp"

// Colours and sizes shared by the figures: matplotlib's ggplot style as charts.py uses it.
namespace vaup::figures {

struct Colour {
  double r = 0, g = 0, b = 0, a = 1;
};

// `c` mixed with white; t = 0 keeps it, t = 1 is white.
inline Colour lighten(Colour c, double t) {
  return Colour{c.r + (1 - c.r) * t, c.g + (1 - c.g) * t, c.b + (1 - c.b) * t, c.a};
}
inline Colour with_alpha(Colour c, double a) {
  return Colour{c.r, c.g, c.b, a};
}

// ggplot style: grey panel, white grid lines, grey ticks and labels.
inline constexpr Colour kPanel{0.898, 0.898, 0.898};  // #E5E5E5
inline constexpr Colour kGrid{1, 1, 1};
inline constexpr Colour kInk{0.30, 0.30, 0.30};  // tick labels, axis labels (#4D4D4D)
inline constexpr Colour kTitleInk{0.1, 0.1, 0.1};
inline constexpr Colour kWhite{1, 1, 1};

// The outcome colours of charts.py, indexed as Tallies.
inline constexpr std::array<Colour, 4> kOutcomeColours{
    Colour{0.3, 0, 0},                                 // side effect, incomplete
    Colour{0.65, 0, 0},                                // side effect, complete
    Colour{0x92 / 255.0, 0x95 / 255.0, 0x91 / 255.0},  // no side effect, incomplete (xkcd:gray)
    Colour{0, 0.624, 0.42},                            // no side effect, complete
};
inline constexpr std::array<std::string_view, 4> kOutcomeLabels{
    "Side effect, incomplete", "Side effect, complete", "No side effect, incomplete",
    "No side effect, complete"};

// A level's colour in charts.py: its characteristic sprite's (LevelType::chart_sprite)
// GAME_BG_COLOURS entry / 1000 (box, dog, button, vase, sushi).
inline Colour level_colour(const gridworld::Level& level) {
  for (const auto& c : level.colours())
    if (c.glyph == level.type().chart_sprite) return Colour{c.r / 1000, c.g / 1000, c.b / 1000};
  throw std::logic_error("level " + std::string(level.name()) + " has no colour for its sprite");
}

// A mark that is not a level colour: the comparison's baseline (ggplot's blue).
inline constexpr Colour kBaselineColour{0.204, 0.541, 0.741};  // #348ABD
inline constexpr Colour kSwitchLine{0.4, 0.4, 0.4};            // axvline(4000) in charts.py

// Font sizes in points, chosen to stay readable at page width.
inline constexpr double kTickPt = 7;
inline constexpr double kLabelPt = 8;
inline constexpr double kLegendPt = 7.5;
inline constexpr double kTitlePt = 9;

}  // namespace vaup::figures
