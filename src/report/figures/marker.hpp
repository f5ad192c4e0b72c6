#pragma once

#include <cairo.h>

#include "report/figures/style.hpp"

// The marks of a statistic in the performance figures' strips: ours a filled circle with its
// interval as a vertical bar, the published a hollow diamond.
namespace vaup::figures {

inline constexpr double kMarkerRadius = 2.6;

void draw_marker(cairo_t* cr, double x, double y, Colour c, bool hollow);
void draw_interval(cairo_t* cr, double x, double y0, double y1, Colour c);

}  // namespace vaup::figures
