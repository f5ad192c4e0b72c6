#pragma once

#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

#include "report/figures/panel.hpp"
#include "report/figures/text.hpp"

namespace vaup::figures {

struct LegendEntry {
  std::string markup;
  std::function<void(cairo_t*, Rect)> swatch;  // draws the key into its box
};

// Swatches for the common keys.
std::function<void(cairo_t*, Rect)> box_swatch(Colour c);
std::function<void(cairo_t*, Rect)> line_swatch(Colour c, bool dashed = false, bool band = false,
                                                double width = 1.5);
// A statistic's marker as the performance figures' strips draw it (marker.hpp).
std::function<void(cairo_t*, Rect)> marker_swatch(Colour c, bool hollow, bool interval);

// Entries laid out left to right in centred rows no wider than `width`, as matplotlib's
// fig.legend(ncol=...) on a white box.
class Legend {
 public:
  Legend(std::vector<LegendEntry> entries, double width, TextStyle style = {kLegendPt},
         double swatch_width = 8);
  double height() const { return static_cast<double>(rows_.size()) * row_height_; }
  // Draws the rows with their top at `top`, centred on `centre_x`.
  void draw(cairo_t* cr, double centre_x, double top) const;

 private:
  struct Row {
    std::vector<std::size_t> entries;
    double width = 0;
  };
  double entry_width(std::size_t i) const;
  std::vector<LegendEntry> entries_;
  std::vector<double> text_widths_;
  TextStyle style_;
  double swatch_width_;
  double row_height_ = 0;
  std::vector<Row> rows_;
  static constexpr double kSwatchGap = 3;  // between a swatch and its text
  static constexpr double kEntryGap = 12;  // between entries
};

}  // namespace vaup::figures
