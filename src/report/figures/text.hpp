#pragma once

#include <cairo.h>

#include <string>
#include <string_view>

#include "report/figures/style.hpp"

// Text set with Pango in DejaVu Sans (level names in DejaVu Sans Mono, as the thesis's
// \mathtt). Sizes are in points of the figure's user space, whatever the surface.
namespace vaup::figures {

struct TextStyle {
  double size_pt = kTickPt;
  Colour colour = kInk;
  bool mono = false;
  bool bold = false;
  double wrap_width = 0;  // > 0: wrap lines at this width and centre them
};

struct TextExtent {
  double width = 0;
  double height = 0;
};

// Plain text made safe for Pango markup.
std::string escape(std::string_view plain);

// The logical size of `markup` (Pango markup) as draw_text sets it.
TextExtent measure_text(std::string_view markup, const TextStyle& style);

// Draws `markup` with its logical box placed so that the point (x, y) sits at fraction
// (align_x, align_y) of the box: (0, 0) top left, (0.5, 0.5) centre, (1, 1) bottom right.
// `angle` (radians, counter-clockwise) rotates the box about (x, y).
void draw_text(cairo_t* cr, std::string_view markup, double x, double y, const TextStyle& style,
               double align_x = 0, double align_y = 0, double angle = 0);

}  // namespace vaup::figures
