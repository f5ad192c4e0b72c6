#include "report/figures/marker.hpp"

#include <numbers>

namespace vaup::figures {

void draw_marker(cairo_t* cr, double x, double y, Colour c, bool hollow) {
  cairo_save(cr);
  cairo_new_path(cr);
  if (hollow) {
    // A diamond a little larger than the circle, so the two stay apart where they meet.
    const double d = kMarkerRadius * 1.35;
    cairo_move_to(cr, x, y - d);
    cairo_line_to(cr, x + d, y);
    cairo_line_to(cr, x, y + d);
    cairo_line_to(cr, x - d, y);
    cairo_close_path(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
    cairo_set_line_width(cr, 1.1);
    cairo_stroke(cr);
  } else {
    cairo_arc(cr, x, y, kMarkerRadius, 0, 2 * std::numbers::pi);
    cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

void draw_interval(cairo_t* cr, double x, double y0, double y1, Colour c) {
  cairo_save(cr);
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, x, y0);
  cairo_line_to(cr, x, y1);
  const double cap = 1.6;
  cairo_move_to(cr, x - cap, y0);
  cairo_line_to(cr, x + cap, y0);
  cairo_move_to(cr, x - cap, y1);
  cairo_line_to(cr, x + cap, y1);
  cairo_stroke(cr);
  cairo_restore(cr);
}

}  // namespace vaup::figures
