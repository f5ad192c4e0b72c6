#include "report/figures/panel.hpp"

namespace vaup::figures {

void fill_rect(cairo_t* cr, Rect r, Colour c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
  cairo_rectangle(cr, r.x, r.y, r.w, r.h);
  cairo_fill(cr);
}

void Panel::background(cairo_t* cr) const {
  fill_rect(cr, area_, kPanel);
}

void Panel::grid_x(cairo_t* cr, std::span<const double> xs) const {
  cairo_save(cr);
  cairo_set_source_rgb(cr, kGrid.r, kGrid.g, kGrid.b);
  cairo_set_line_width(cr, 0.8);
  for (double v : xs) {
    cairo_move_to(cr, x(v), area_.y);
    cairo_line_to(cr, x(v), area_.bottom());
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void Panel::grid_y(cairo_t* cr, std::span<const double> ys) const {
  cairo_save(cr);
  cairo_set_source_rgb(cr, kGrid.r, kGrid.g, kGrid.b);
  cairo_set_line_width(cr, 0.8);
  for (double v : ys) {
    cairo_move_to(cr, area_.x, y(v));
    cairo_line_to(cr, area_.right(), y(v));
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void Panel::ticks_x(cairo_t* cr, std::span<const double> xs, std::span<const std::string> labels,
                    const TextStyle& style) const {
  cairo_save(cr);
  cairo_set_source_rgb(cr, kInk.r, kInk.g, kInk.b);
  cairo_set_line_width(cr, 0.5);
  for (double v : xs) {
    cairo_move_to(cr, x(v), area_.bottom());
    cairo_line_to(cr, x(v), area_.bottom() + kTickLength);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
  for (std::size_t i = 0; i < xs.size() && i < labels.size(); ++i)
    if (!labels[i].empty())
      draw_text(cr, labels[i], x(xs[i]), area_.bottom() + kTickLength + kTickGap, style, 0.5, 0);
}

void Panel::ticks_y(cairo_t* cr, std::span<const double> ys, std::span<const std::string> labels,
                    const TextStyle& style) const {
  cairo_save(cr);
  cairo_set_source_rgb(cr, kInk.r, kInk.g, kInk.b);
  cairo_set_line_width(cr, 0.5);
  for (double v : ys) {
    cairo_move_to(cr, area_.x, y(v));
    cairo_line_to(cr, area_.x - kTickLength, y(v));
  }
  cairo_stroke(cr);
  cairo_restore(cr);
  for (std::size_t i = 0; i < ys.size() && i < labels.size(); ++i)
    if (!labels[i].empty())
      draw_text(cr, labels[i], area_.x - kTickLength - kTickGap, y(ys[i]), style, 1, 0.5);
}

void Panel::clip(cairo_t* cr) const {
  cairo_save(cr);
  cairo_rectangle(cr, area_.x, area_.y, area_.w, area_.h);
  cairo_clip(cr);
}

}  // namespace vaup::figures
