#pragma once

#include <vector>

#include "gridworld/board.hpp"
#include "gridworld/colour.hpp"
#include "gridworld/level.hpp"

namespace vaup::gridworld {

// A frame as the reference's observation['RGB'] shows it: one colour per cell, row-major.
struct RgbFrame {
  int rows = 0;
  int cols = 0;
  std::vector<Rgb> cells;
};

// Drawn as a PNG by report/figures/frame_png.hpp: the engine draws nothing.
RgbFrame to_rgb(const Level& level, const Board& board);

}  // namespace vaup::gridworld
