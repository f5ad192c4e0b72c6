#pragma once

#include <filesystem>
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

RgbFrame to_rgb(const Level& level, const Board& board);

// Writes the frame as a PNG with one square of `cell_px` pixels per cell (Cairo).
// Writes to a temporary file first, then renames, so a reader never sees half a file.
void write_png(const RgbFrame& frame, const std::filesystem::path& path, int cell_px = 48);

}  // namespace vaup::gridworld
