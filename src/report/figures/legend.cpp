#include "report/figures/legend.hpp"

#include <algorithm>

#include "report/figures/marker.hpp"

namespace vaup::figures {

std::function<void(cairo_t*, Rect)> box_swatch(Colour c) {
  return [c](cairo_t* cr, Rect r) {
    const double side = std::min(r.w, r.h);
    fill_rect(cr, Rect{r.x + (r.w - side) / 2, r.y + (r.h - side) / 2, side, side}, c);
  };
}

std::function<void(cairo_t*, Rect)> line_swatch(Colour c, bool dashed, bool band, double width) {
  return [c, dashed, band, width](cairo_t* cr, Rect r) {
    const double mid = r.y + r.h / 2;
    if (band) fill_rect(cr, Rect{r.x, mid - r.h * 0.35, r.w, r.h * 0.7}, with_alpha(c, 0.25));
    cairo_save(cr);
    cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
    cairo_set_line_width(cr, width);
    if (dashed) {
      const double dash[] = {2.5 * width, 1.2 * width};
      cairo_set_dash(cr, dash, 2, 0);
    }
    cairo_move_to(cr, r.x, mid);
    cairo_line_to(cr, r.right(), mid);
    cairo_stroke(cr);
    cairo_restore(cr);
  };
}

std::function<void(cairo_t*, Rect)> marker_swatch(Colour c, bool hollow, bool interval) {
  return [c, hollow, interval](cairo_t* cr, Rect r) {
    const double cx = r.x + r.w / 2, cy = r.y + r.h / 2;
    if (interval) draw_interval(cr, cx, r.y - 1, r.bottom() + 1, c);
    draw_marker(cr, cx, cy, c, hollow);
  };
}

Legend::Legend(std::vector<LegendEntry> entries, double width, TextStyle style, double swatch_width)
    : entries_(std::move(entries)), style_(style), swatch_width_(swatch_width) {
  for (const auto& e : entries_) {
    const auto extent = measure_text(e.markup, style_);
    text_widths_.push_back(extent.width);
    row_height_ = std::max(row_height_, extent.height * 1.35);
  }
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const double w = entry_width(i);
    if (rows_.empty() || rows_.back().width + kEntryGap + w > width) rows_.push_back(Row{});
    Row& row = rows_.back();
    row.width += (row.entries.empty() ? 0 : kEntryGap) + w;
    row.entries.push_back(i);
  }
}

double Legend::entry_width(std::size_t i) const {
  return swatch_width_ + kSwatchGap + text_widths_[i];
}

void Legend::draw(cairo_t* cr, double centre_x, double top) const {
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const double mid = top + (static_cast<double>(r) + 0.5) * row_height_;
    double x = centre_x - rows_[r].width / 2;
    for (std::size_t i : rows_[r].entries) {
      const double key_h = style_.size_pt * 0.95;
      entries_[i].swatch(cr, Rect{x, mid - key_h / 2, swatch_width_, key_h});
      draw_text(cr, entries_[i].markup, x + swatch_width_ + kSwatchGap, mid, style_, 0, 0.5);
      x += entry_width(i) + kEntryGap;
    }
  }
}

}  // namespace vaup::figures
