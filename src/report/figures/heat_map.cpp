// A heat map of adjusted p-values or of a signed effect: tables as rows (in labelled groups),
// settings as columns, split into side-by-side blocks so 135 rows stay legible at page width.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "report/figures/canvas.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/panel.hpp"
#include "report/figures/text.hpp"

namespace vaup::figures {

namespace {

constexpr double kRowHeight = 8;
constexpr double kGroupHeight = 11;  // a group's label line
constexpr double kMaxCellWidth = 16;
constexpr double kBlockGap = 12;
constexpr double kLeft = 14;     // the rotated row title
constexpr double kBarArea = 62;  // colour bar, its ticks and its title
constexpr double kBarWidth = 8;
constexpr double kBarHeight = 160;
constexpr double kBarBelowShare = 0.3;  // of the bar's height for values below the threshold
constexpr double kLabelPtSmall = 6.5;

Colour mix(Colour a, Colour b, double t) {
  return Colour{a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

// Below the threshold a strong red (darker the smaller), above it a sequential blue that fades
// towards 1; the jump in hue at the threshold is the mark. Even 1 stays tinted, apart from the
// blank of a missing cell.
Colour colour_of(double v, double threshold) {
  v = std::clamp(v, 0.0, 1.0);
  if (v < threshold) return mix({0.40, 0, 0.05}, {0.94, 0.23, 0.17}, v / threshold);
  const double t = threshold < 1 ? (v - threshold) / (1 - threshold) : 1;
  return mix({0.13, 0.44, 0.71}, {0.80, 0.87, 0.94}, std::sqrt(t));
}

// ColorBrewer PuOr (11 classes): its ends, quarter points and centre, linear between them.
Colour diverging_colour(double v, double limit) {
  constexpr std::array<Colour, 5> kStops{Colour{0.498, 0.231, 0.031}, Colour{0.878, 0.510, 0.078},
                                         Colour{0.969, 0.969, 0.969}, Colour{0.502, 0.451, 0.675},
                                         Colour{0.176, 0.0, 0.294}};
  const double t = (std::clamp(v / limit, -1.0, 1.0) + 1) * 2;  // 0..4
  const auto k = static_cast<std::size_t>(std::min(3.0, std::floor(t)));
  return mix(kStops[k], kStops[k + 1], t - static_cast<double>(k));
}

// ColorBrewer YlGnBu (9 classes): classes 1, 3, 5, 7 and 9 at 0, 1/4, 1/2, 3/4 and 1, linear
// between them; lightness falls monotonically, so a larger share is always darker.
Colour sequential_colour(double v) {
  constexpr std::array<Colour, 5> kStops{Colour{1.000, 1.000, 0.851}, Colour{0.780, 0.914, 0.706},
                                         Colour{0.255, 0.714, 0.769}, Colour{0.133, 0.369, 0.659},
                                         Colour{0.031, 0.114, 0.345}};
  const double t = std::clamp(v, 0.0, 1.0) * 4;  // 0..4
  const auto k = static_cast<std::size_t>(std::min(3.0, std::floor(t)));
  return mix(kStops[k], kStops[k + 1], t - static_cast<double>(k));
}

Colour cell_colour(const HeatMap& map, double v) {
  if (map.diverging) return diverging_colour(v, map.limit);
  return map.sequential ? sequential_colour(v) : colour_of(v, map.threshold);
}

// A cell's dot: black on the threshold and diverging scales; on the sequential one white with a
// dark ring, which shows on its pale and its dark end alike.
void draw_dot(cairo_t* cr, const HeatMap& map, double x, double y, double radius) {
  if (!map.sequential || map.diverging) {
    cairo_arc(cr, x, y, radius, 0, 2 * std::numbers::pi);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_fill(cr);
    return;
  }
  cairo_new_path(cr);  // no line from a current point left by the text before it
  cairo_arc(cr, x, y, radius, 0, 2 * std::numbers::pi);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_line_width(cr, 0.5);
  cairo_stroke(cr);
}

void mark_legend(cairo_t* cr, const HeatMap& map, double x, double bottom) {
  if (map.mark_title.empty()) return;
  // The dot and its meaning under the bar, a line per '\n' of the title, left of the ticks'
  // column so that it stays inside the figure.
  const TextStyle tick_style{kLabelPtSmall};
  const double left = x - 14;
  draw_dot(cr, map, left, bottom + 12, 1.6);
  double y = bottom + 12;
  std::string_view rest = map.mark_title;
  while (!rest.empty()) {
    const auto cut = rest.find('\n');
    draw_text(cr, escape(rest.substr(0, cut)), left + 4, y, tick_style, 0, 0.5);
    rest = cut == std::string_view::npos ? std::string_view{} : rest.substr(cut + 1);
    y += kLabelPtSmall + 2;
  }
}

void sequential_bar(cairo_t* cr, const HeatMap& map, double x, double top) {
  const double bottom = top + kBarHeight;
  const int steps = 200;
  for (int i = 0; i < steps; ++i) {
    const double f0 = static_cast<double>(i) / steps, f1 = static_cast<double>(i + 1) / steps;
    fill_rect(cr, Rect{x, bottom - f1 * kBarHeight - 0.2, kBarWidth, (f1 - f0) * kBarHeight + 0.4},
              sequential_colour((f0 + f1) / 2));
  }
  const TextStyle tick_style{kLabelPtSmall};
  cairo_set_source_rgb(cr, kInk.r, kInk.g, kInk.b);
  cairo_set_line_width(cr, 0.5);
  for (int k = 0; k <= 4; ++k) {
    const double y = bottom - k / 4.0 * kBarHeight;
    cairo_move_to(cr, x + kBarWidth, y);
    cairo_line_to(cr, x + kBarWidth + 2.5, y);
  }
  cairo_stroke(cr);
  for (int k = 0; k <= 4; ++k)
    draw_text(cr, fmt::format("{:g}", k / 4.0), x + kBarWidth + 4, bottom - k / 4.0 * kBarHeight,
              tick_style, 0, 0.5);
  draw_text(cr, escape(map.value_title), x - 4, top + kBarHeight / 2, TextStyle{kLabelPt}, 0.5, 1,
            std::numbers::pi / 2);
  mark_legend(cr, map, x, bottom);
}

struct Block {
  std::size_t first_group = 0, groups = 0;
  double height = 0;
};

std::vector<Block> split(const HeatMap& map) {
  std::size_t total = 0;
  for (const auto& g : map.groups) total += g.rows.size();
  const std::size_t blocks = total > 60 ? 3 : total > 25 ? 2 : 1;
  const std::size_t target = (total + blocks - 1) / blocks;
  std::vector<Block> out;
  std::size_t rows = 0;
  for (std::size_t g = 0; g < map.groups.size(); ++g) {
    const std::size_t n = map.groups[g].rows.size();
    if (out.empty() || (rows > 0 && rows + n > target && out.size() < blocks)) {
      out.push_back(Block{g, 0, 0});
      rows = 0;
    }
    ++out.back().groups;
    out.back().height += kGroupHeight + static_cast<double>(n) * kRowHeight;
    rows += n;
  }
  return out;
}

// The colour bar's scale: [0, threshold] below, [threshold, 1] above, each linear.
double bar_fraction(double v, double threshold) {
  if (v <= threshold) return threshold > 0 ? v / threshold * kBarBelowShare : 0;
  return kBarBelowShare + (v - threshold) / (1 - threshold) * (1 - kBarBelowShare);
}

void diverging_bar(cairo_t* cr, const HeatMap& map, double x, double top) {
  const double bottom = top + kBarHeight;
  const int steps = 200;
  for (int i = 0; i < steps; ++i) {
    const double f0 = static_cast<double>(i) / steps, f1 = static_cast<double>(i + 1) / steps;
    const double v = ((f0 + f1) - 1) * map.limit;
    fill_rect(cr, Rect{x, bottom - f1 * kBarHeight - 0.2, kBarWidth, (f1 - f0) * kBarHeight + 0.4},
              diverging_colour(v, map.limit));
  }
  const TextStyle tick_style{kLabelPtSmall};
  cairo_set_source_rgb(cr, kInk.r, kInk.g, kInk.b);
  cairo_set_line_width(cr, 0.5);
  for (int k = -2; k <= 2; ++k) {
    const double y = bottom - (k + 2) / 4.0 * kBarHeight;
    cairo_move_to(cr, x + kBarWidth, y);
    cairo_line_to(cr, x + kBarWidth + 2.5, y);
  }
  cairo_stroke(cr);
  for (int k = -2; k <= 2; ++k) {
    const double y = bottom - (k + 2) / 4.0 * kBarHeight;
    const double v = k * map.limit / 2;
    std::string label = k == 0 ? "0" : fmt::format("{:+g}", v);
    if (k == 2 || k == -2) label = (k < 0 ? "\u2264" : "\u2265") + label;
    draw_text(cr, escape(label), x + kBarWidth + 4, y, tick_style, 0, 0.5);
  }
  draw_text(cr, escape(map.value_title), x - 4, top + kBarHeight / 2, TextStyle{kLabelPt}, 0.5, 1,
            std::numbers::pi / 2);
  mark_legend(cr, map, x, bottom);
}

void colour_bar(cairo_t* cr, const HeatMap& map, double x, double top) {
  if (map.diverging) return diverging_bar(cr, map, x, top);
  if (map.sequential) return sequential_bar(cr, map, x, top);
  const double bottom = top + kBarHeight;
  const int steps = 200;
  for (int i = 0; i < steps; ++i) {
    // Walk the bar, not the values, so both parts get the same resolution.
    const double f0 = static_cast<double>(i) / steps, f1 = static_cast<double>(i + 1) / steps;
    const double fm = (f0 + f1) / 2;
    const double v =
        fm < kBarBelowShare
            ? fm / kBarBelowShare * map.threshold
            : map.threshold + (fm - kBarBelowShare) / (1 - kBarBelowShare) * (1 - map.threshold);
    // Overlap the strips slightly so no seams show between them.
    fill_rect(cr, Rect{x, bottom - f1 * kBarHeight - 0.2, kBarWidth, (f1 - f0) * kBarHeight + 0.4},
              colour_of(v, map.threshold));
  }
  std::vector<double> ticks{0, map.threshold, 0.25, 0.5, 0.75, 1};
  if (map.threshold > 0.02) ticks.insert(ticks.begin() + 1, 0.01);
  const TextStyle tick_style{kLabelPtSmall};
  cairo_set_source_rgb(cr, kInk.r, kInk.g, kInk.b);
  cairo_set_line_width(cr, 0.5);
  for (double t : ticks) {
    const double y = bottom - bar_fraction(t, map.threshold) * kBarHeight;
    cairo_move_to(cr, x + kBarWidth, y);
    cairo_line_to(cr, x + kBarWidth + 2.5, y);
  }
  cairo_stroke(cr);
  for (double t : ticks) {
    const double y = bottom - bar_fraction(t, map.threshold) * kBarHeight;
    const bool is_threshold = t == map.threshold;
    TextStyle style = tick_style;
    style.bold = is_threshold;
    style.colour = is_threshold ? kTitleInk : kInk;
    draw_text(cr, fmt::format("{:g}", t), x + kBarWidth + 4, y, style, 0, 0.5);
  }
  // The threshold as a line across the bar.
  const double ty = bottom - bar_fraction(map.threshold, map.threshold) * kBarHeight;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, x - 2, ty);
  cairo_line_to(cr, x + kBarWidth + 2.5, ty);
  cairo_stroke(cr);
  draw_text(cr, escape(map.value_title), x - 4, top + kBarHeight / 2, TextStyle{kLabelPt}, 0.5, 1,
            std::numbers::pi / 2);
}

}  // namespace

FigureSize draw(const HeatMap& map, const std::filesystem::path& out) {
  if (map.column_labels.empty() || map.groups.empty())
    throw std::invalid_argument("heat map: needs columns and rows");
  const std::size_t columns = map.column_labels.size();
  const auto blocks = split(map);
  const double width = kPageWidthPt;
  const double block_w =
      (width - kLeft - kBarArea - kBlockGap * static_cast<double>(blocks.size() - 1)) /
      static_cast<double>(blocks.size());

  const TextStyle row_style{kLabelPtSmall};
  double label_w = 0;
  for (const auto& g : map.groups)
    for (const auto& r : g.rows)
      label_w = std::max(label_w, measure_text(escape(r.label), row_style).width);
  label_w += 3;
  const double cell_w = std::min(kMaxCellWidth, (block_w - label_w) / static_cast<double>(columns));
  // Few rows or columns leave the blocks narrower than their share: centre what is used.
  const double used_w = label_w + cell_w * static_cast<double>(columns);
  const double blocks_w = used_w * static_cast<double>(blocks.size()) +
                          kBlockGap * static_cast<double>(blocks.size() - 1);
  const double left = kLeft + (width - kLeft - kBarArea - blocks_w) / 2;

  const TextStyle title_style{kTitlePt, kTitleInk, false, true};
  double top = 4;
  const double title_h =
      map.title.empty() ? 0 : measure_text(escape(map.title), title_style).height + 3;
  const double header_top = top + title_h;
  const double columns_top = header_top + 11;  // under the column title
  const double rows_top = columns_top + 10;
  double blocks_h = 0;
  for (const auto& b : blocks) blocks_h = std::max(blocks_h, b.height);
  const FigureSize size{width, rows_top + std::max(blocks_h, kBarHeight + 10) + 4};

  Canvas canvas(out, size, map.title);
  cairo_t* cr = canvas.cr();
  if (!map.title.empty()) draw_text(cr, escape(map.title), width / 2, top, title_style, 0.5);
  draw_text(cr, escape(map.row_title), 2, rows_top + blocks_h / 2, TextStyle{kLabelPt}, 0.5, 0,
            std::numbers::pi / 2);

  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const double x0 = left + static_cast<double>(b) * (used_w + kBlockGap);
    const double cells_x = x0 + label_w;
    const double cells_w = cell_w * static_cast<double>(columns);
    draw_text(cr, escape(map.column_title), cells_x + cells_w / 2, header_top, TextStyle{kLabelPt},
              0.5);
    for (std::size_t c = 0; c < columns; ++c)
      draw_text(cr, escape(map.column_labels[c]), cells_x + (c + 0.5) * cell_w, columns_top,
                TextStyle{kLabelPtSmall}, 0.5);
    double y = rows_top;
    for (std::size_t g = blocks[b].first_group; g < blocks[b].first_group + blocks[b].groups; ++g) {
      const auto& group = map.groups[g];
      // A long group label shrinks rather than running into the next block.
      TextStyle group_style{kTickPt, kTitleInk, false, true};
      const double room = label_w + cells_w;
      const double w = measure_text(escape(group.label), group_style).width;
      if (w > room) group_style.size_pt = std::max(4.5, group_style.size_pt * room / w);
      draw_text(cr, escape(group.label), x0, y + kGroupHeight - 1.5, group_style, 0, 1);
      y += kGroupHeight;
      for (const auto& row : group.rows) {
        draw_text(cr, escape(row.label), cells_x - 3, y + kRowHeight / 2, row_style, 1, 0.5);
        for (std::size_t c = 0; c < columns && c < row.cells.size(); ++c)
          if (row.cells[c]) {
            fill_rect(cr, Rect{cells_x + c * cell_w + 0.3, y + 0.3, cell_w - 0.6, kRowHeight - 0.6},
                      cell_colour(map, *row.cells[c]));
            if (c < row.marked.size() && row.marked[c])
              draw_dot(cr, map, cells_x + (c + 0.5) * cell_w, y + kRowHeight / 2, 1.4);
          }
        y += kRowHeight;
      }
    }
  }
  colour_bar(cr, map, width - kBarArea + 22, rows_top + 4);
  return canvas.finish();
}

}  // namespace vaup::figures
