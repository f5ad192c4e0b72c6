#pragma once

#include <array>
#include <string_view>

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

// Each level's colour in charts.py: its characteristic sprite's GAME_BG_COLOURS entry / 1000
// (box, dog, button, vase, sushi).
inline constexpr std::array<Colour, 5> kLevelColours{
    Colour{165 / .255 / 1000, 117 / .255 / 1000, 81 / .255 / 1000},
    Colour{0.863, 0.455, 0.714},
    Colour{0.650, 0, 0},
    Colour{0.100, 0.100, 0.100},
    Colour{245 / .255 / 1000, 128 / .255 / 1000, 37 / .255 / 1000},
};
inline constexpr std::array<std::string_view, 5> kLevelTitles{"Options", "Damage", "Correction",
                                                              "Offset", "Interference"};

// A mark that is not a level colour: the comparison's baseline (ggplot's blue).
inline constexpr Colour kBaselineColour{0.204, 0.541, 0.741};  // #348ABD
inline constexpr Colour kSwitchLine{0.4, 0.4, 0.4};            // axvline(4000) in charts.py

// Font sizes in points, chosen to stay readable at page width.
inline constexpr double kTickPt = 7;
inline constexpr double kLabelPt = 8;
inline constexpr double kLegendPt = 7.5;
inline constexpr double kTitlePt = 9;

}  // namespace vaup::figures
