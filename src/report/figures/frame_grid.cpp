#include "report/figures/frame_grid.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "report/figures/style.hpp"
#include "report/figures/text.hpp"

namespace vaup::figures {

void draw_frame(cairo_t* cr, const gridworld::RgbFrame& frame, double x, double y, double cell) {
  if (frame.rows <= 0 || frame.cols <= 0 ||
      frame.cells.size() != static_cast<std::size_t>(frame.rows * frame.cols))
    throw std::invalid_argument("frame has no cells or the wrong number of them");
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> image(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, frame.cols, frame.rows),
      &cairo_surface_destroy);
  cairo_surface_flush(image.get());
  unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  for (int r = 0; r < frame.rows; ++r) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + r * stride);
    for (int c = 0; c < frame.cols; ++c) {
      const auto rgb = frame.cells[static_cast<std::size_t>(r * frame.cols + c)];
      row[c] = (std::uint32_t{rgb.r} << 16) | (std::uint32_t{rgb.g} << 8) | rgb.b;
    }
  }
  cairo_surface_mark_dirty(image.get());
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_scale(cr, cell, cell);
  cairo_set_source_surface(cr, image.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0, 0, frame.cols, frame.rows);
  cairo_fill(cr);
  cairo_restore(cr);
}

FrameGrid::FrameGrid(std::vector<LabelledFrame> items, double width, int columns, double max_cell)
    : items_(std::move(items)), width_(width), cell_(max_cell) {
  if (columns <= 0) throw std::invalid_argument("a frame grid needs a column");
  const auto per_row = static_cast<std::size_t>(columns);
  for (std::size_t first = 0; first < items_.size(); first += per_row)
    rows_.push_back(Row{first, std::min(per_row, items_.size() - first)});
  for (const auto& row : rows_) {
    double cells = 0;
    for (std::size_t i = row.first; i < row.first + row.count; ++i) cells += items_[i].frame->cols;
    const double room = width_ - 8 - kGap * static_cast<double>(row.count - 1);
    cell_ = std::min(cell_, room / cells);
  }
  for (auto& row : rows_) {
    for (std::size_t i = row.first; i < row.first + row.count; ++i) {
      row.frames_height = std::max(row.frames_height, items_[i].frame->rows * cell_);
      const TextStyle style{kLabelPt, kTitleInk, false, false, item_width(i) + kGap - 2};
      row.label_height = std::max(row.label_height, measure_text(items_[i].markup, style).height);
      row.width += item_width(i) + (i == row.first ? 0 : kGap);
    }
  }
}

double FrameGrid::item_width(std::size_t i) const {
  return items_[i].frame->cols * cell_;
}

double FrameGrid::height() const {
  double h = 0;
  for (const auto& row : rows_) h += row.frames_height + kLabelGap + row.label_height;
  return h + kRowGap * static_cast<double>(rows_.empty() ? 0 : rows_.size() - 1);
}

void FrameGrid::draw(cairo_t* cr, double top) const {
  for (const auto& row : rows_) {
    double x = (width_ - row.width) / 2;
    for (std::size_t i = row.first; i < row.first + row.count; ++i) {
      const auto& f = *items_[i].frame;
      draw_frame(cr, f, x, top + (row.frames_height - f.rows * cell_) / 2, cell_);
      const double w = item_width(i);
      const TextStyle style{kLabelPt, kTitleInk, false, false, w + kGap - 2};
      draw_text(cr, items_[i].markup, x + w / 2, top + row.frames_height + kLabelGap, style, 0.5);
      x += w + kGap;
    }
    top += row.frames_height + kLabelGap + row.label_height + kRowGap;
  }
}

}  // namespace vaup::figures
