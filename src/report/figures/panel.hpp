#pragma once

#include <cairo.h>

#include <span>
#include <string>

#include "report/figures/style.hpp"
#include "report/figures/text.hpp"

namespace vaup::figures {

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
};

void fill_rect(cairo_t* cr, Rect r, Colour c);

// A ggplot-style plotting panel: grey background, white grid lines, outward grey ticks.
// Maps data coordinates [x0, x1] × [y0, y1] onto `area` (y grows upwards).
class Panel {
 public:
  Panel(Rect area, double x0, double x1, double y0, double y1)
      : area_(area), x0_(x0), x1_(x1), y0_(y0), y1_(y1) {}

  const Rect& area() const { return area_; }
  double x(double v) const { return area_.x + (v - x0_) / (x1_ - x0_) * area_.w; }
  double y(double v) const { return area_.bottom() - (v - y0_) / (y1_ - y0_) * area_.h; }

  void background(cairo_t* cr) const;
  void grid_x(cairo_t* cr, std::span<const double> xs) const;
  void grid_y(cairo_t* cr, std::span<const double> ys) const;
  // Tick marks below the panel at `xs`, with a label under each non-empty entry of `labels`.
  void ticks_x(cairo_t* cr, std::span<const double> xs, std::span<const std::string> labels,
               const TextStyle& style = {}) const;
  // Tick marks left of the panel at `ys`, labels right-aligned to them.
  void ticks_y(cairo_t* cr, std::span<const double> ys, std::span<const std::string> labels,
               const TextStyle& style = {}) const;
  // Restricts drawing to the panel until cairo_restore.
  void clip(cairo_t* cr) const;

  static constexpr double kTickLength = 3;
  static constexpr double kTickGap = 1.5;  // between a tick and its label

 private:
  Rect area_;
  double x0_, x1_, y0_, y1_;
};

}  // namespace vaup::figures
