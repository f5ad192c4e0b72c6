#pragma once

#include <filesystem>

#include "gridworld/frame.hpp"

namespace vaup::figures {

// Writes the frame as a PNG with one square of `cell_px` pixels per cell (Cairo).
// Writes to a temporary file first, then renames, so a reader never sees half a file.
void write_png(const gridworld::RgbFrame& frame, const std::filesystem::path& path,
               int cell_px = 48);

}  // namespace vaup::figures
