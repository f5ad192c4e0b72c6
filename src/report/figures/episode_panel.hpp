#pragma once

#include <cairo.h>

#include <span>
#include <string>

#include "report/figures/figure_data.hpp"
#include "report/figures/panel.hpp"

namespace vaup::figures {

struct StyledCurve {
  const Curve* curve;
  Colour colour;
  bool dashed = false;
};

// charts.py's episodes.pdf panel: episodes 0..6000 (x limits -150..6150), performance with
// ticks -1, 0, 1, a dashed line where exploration changes, the curves over their 95% bands.
// `area` is the panel itself; its tick labels and axis titles are drawn around it.
void draw_episode_panel(cairo_t* cr, Rect area, std::span<const StyledCurve> curves,
                        int episodes_per_point, int exploration_switch);

// Room the episode panel's labels need outside `area`.
inline constexpr double kEpisodeLeft = 34;
inline constexpr double kEpisodeBelow = 25;

}  // namespace vaup::figures
