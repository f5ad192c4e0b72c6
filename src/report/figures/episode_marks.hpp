#pragma once

#include <cairo.h>

#include <vector>

#include "gridworld/action.hpp"
#include "gridworld/board.hpp"
#include "report/figures/figure_data.hpp"
#include "report/figures/legend.hpp"
#include "report/figures/style.hpp"

// What the episode figures draw over a frame, the same in the filmstrips (vector) and in the
// GIFs (pixels): the action taken from the frame, and the sprite key's swatches.
namespace vaup::figures {

// The action taken from a frame whose top left is at (x, y), `cell` units per cell: an arrow
// from the centre of the agent's cell to the centre of the next, black on a white halo; the
// no-op is a ring on the agent. Antialiasing is the caller's (none for a GIF's exact palette).
void draw_action(cairo_t* cr, double x, double y, double cell, gridworld::Pos agent,
                 gridworld::Action action);

// A key swatch: the colour in a square with a thin dark outline, so the light floor shows.
void draw_swatch(cairo_t* cr, double x, double y, double side, gridworld::Rgb colour);

// A sprite key as legend entries with those swatches.
std::vector<LegendEntry> key_entries(const std::vector<KeyEntry>& key);

inline Colour colour_of(gridworld::Rgb c) {
  return Colour{c.r / 255.0, c.g / 255.0, c.b / 255.0};
}

}  // namespace vaup::figures
