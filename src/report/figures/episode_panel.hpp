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
  double line_width = 1.2;
  // The band's edges traced in a thin line of its colour, so a band stays legible where another
  // lies over it.
  bool band_edges = false;
};

// Which of the panel's labels to draw: small multiples label their x axis once, below the last.
struct EpisodeAxes {
  bool x_labels = true;  // tick labels and "Episode"
  bool y_title = true;   // "Performance"
};

// Performance lies in -2..1; the panels show a little more.
inline constexpr double kPerformanceMin = -2.15, kPerformanceMax = 1.15;

// charts.py's episodes.pdf panel: episodes 0..6000 (x limits -150..6150), performance with
// ticks -2, -1, 0, 1, a dashed line where exploration changes, the curves over their 95% bands
// (in the order given: the first lies lowest). `area` is the panel itself; its tick labels and
// axis titles are drawn around it.
void draw_episode_panel(cairo_t* cr, Rect area, std::span<const StyledCurve> curves,
                        int episodes_per_point, int exploration_switch, EpisodeAxes axes = {});

// Room the episode panel's labels need outside `area`.
inline constexpr double kEpisodeLeft = 34;
inline constexpr double kEpisodeBelow = 25;

}  // namespace vaup::figures
