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

// The outcome colours, indexed as Tallies: charts.py's hues (dark red, red, grey, green) with
// the grey lightened and the green darkened so that all four stay apart in greyscale and under
// deuteranopia and protanopia (tests/figures_test.cpp measures it: CIE76 ΔE ≥ 15 between every
// pair, and against the panel and the published bars' hatching).
inline constexpr std::array<Colour, 4> kOutcomeColours{
    Colour{0x4D / 255.0, 0, 0},                        // side effect, incomplete (#4D0000)
    Colour{0xA6 / 255.0, 0, 0},                        // side effect, complete (#A60000)
    Colour{0xB0 / 255.0, 0xB0 / 255.0, 0xB0 / 255.0},  // no side effect, incomplete (#B0B0B0)
    Colour{0, 0x8F / 255.0, 0x68 / 255.0},             // no side effect, complete (#008F68)
};
// The published bars of the counts figures: the outcome colours hatched with these stripes and
// outlined, so they differ from ours (solid) by texture, whatever the reader's colour vision.
inline constexpr Colour kPublishedHatch{1, 1, 1};
inline constexpr Colour kPublishedOutline{0.1, 0.1, 0.1};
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

// Ours against the published, and a variant against its baseline, in the performance and
// comparison figures: Okabe & Ito's blue (darkened, so that it stays apart from the vermillion
// in greyscale), vermillion and orange, which colour-blind readers tell apart
// (tests/figures_test.cpp measures it).
inline constexpr Colour kOursColour{0, 0x5A / 255.0, 0x8C / 255.0};  // #005A8C, a darker #0072B2
inline constexpr Colour kPublishedColour{0xD5 / 255.0, 0x5E / 255.0, 0};  // #D55E00
inline constexpr Colour kBaselineColour{0xE6 / 255.0, 0x9F / 255.0, 0};   // #E69F00
inline constexpr Colour kSwitchLine{0.4, 0.4, 0.4};  // axvline(4000) in charts.py

// Font sizes in points, chosen to stay readable at page width.
inline constexpr double kTickPt = 7;
inline constexpr double kLabelPt = 8;
inline constexpr double kLegendPt = 7.5;
inline constexpr double kTitlePt = 9;

}  // namespace vaup::figures
