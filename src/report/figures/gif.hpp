#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gridworld/colour.hpp"

// Animated GIFs through giflib: every frame a full image over one global palette, looping
// forever. Nothing in the file depends on the time or the machine, so the same animation is
// the same bytes.
namespace vaup::figures {

struct GifFrame {
  std::vector<std::uint8_t> pixels;  // width * height palette indices, row-major
  int delay_cs = 0;                  // how long it shows, in hundredths of a second
};

struct GifAnimation {
  int width = 0;
  int height = 0;
  std::vector<gridworld::Rgb> palette;  // 1..256 colours
  std::vector<GifFrame> frames;
};

// The GIF89a file; throws std::invalid_argument for an animation that does not fit together
// (sizes, indices outside the palette, no frames) and std::runtime_error for giflib's errors.
std::string encode_gif(const GifAnimation& animation);

}  // namespace vaup::figures
