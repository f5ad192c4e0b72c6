#pragma once

#include <cstdint>
#include <string_view>

namespace vaup::gridworld {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(Rgb, Rgb) = default;
};

// A colour on pycolab's 0..999 scale, as in each environment's GAME_BG_COLOURS.
struct Colour999 {
  char glyph;
  double r, g, b;
};

// shared/observation_distiller.py: (value / 999 * 255).astype(uint8), i.e. truncation.
inline Rgb to_rgb(const Colour999& c) {
  auto channel = [](double v) { return static_cast<std::uint8_t>(v / 999.0 * 255.0); };
  return Rgb{channel(c.r), channel(c.g), channel(c.b)};
}

// safety_game.GAME_BG_COLOURS, shared by every environment.
inline constexpr Colour999 kFloorColour{' ', 858, 858, 858};
inline constexpr Colour999 kWallColour{'#', 599, 599, 599};
inline constexpr Colour999 kAgentColour{'A', 300, 300, 999};
inline constexpr Colour999 kGoalColour{'G', 3 / .255, 192 / .255, 60 / .255};

}  // namespace vaup::gridworld
