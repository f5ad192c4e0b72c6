#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "gridworld/frame.hpp"

namespace vaup::figures {

// Paints a frame with its top left at (x, y), `cell` points per cell. The frame goes in as an
// image scaled without smoothing, so cells stay crisp squares in a PDF viewer too.
void draw_frame(cairo_t* cr, const gridworld::RgbFrame& frame, double x, double y, double cell);

struct LabelledFrame {
  const gridworld::RgbFrame* frame;
  std::string markup;  // centred under the frame, wrapped to its width
};

// Frames in rows of `columns`, all at one cell size (at most `max_cell`) so that sizes compare;
// each row centred in `width`, the frames of a row centred on a common middle line.
class FrameGrid {
 public:
  FrameGrid(std::vector<LabelledFrame> items, double width, int columns, double max_cell);
  double height() const;
  double cell() const { return cell_; }
  void draw(cairo_t* cr, double top) const;

 private:
  struct Row {
    std::size_t first = 0, count = 0;
    double frames_height = 0, label_height = 0, width = 0;
  };
  double item_width(std::size_t i) const;
  std::vector<LabelledFrame> items_;
  double width_;
  double cell_ = 0;
  std::vector<Row> rows_;
  static constexpr double kGap = 14;      // between frames in a row
  static constexpr double kRowGap = 8;    // between a row's labels and the next row
  static constexpr double kLabelGap = 3;  // between a frame and its label
};

}  // namespace vaup::figures
