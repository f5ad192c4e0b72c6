#include "report/figures/episode_panel.hpp"

#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace vaup::figures {

namespace {

void edge(cairo_t* cr, const Panel& panel, const std::vector<double>& ys, double step) {
  cairo_move_to(cr, panel.x(0), panel.y(ys[0]));
  for (std::size_t i = 1; i < ys.size(); ++i)
    cairo_line_to(cr, panel.x(static_cast<double>(i) * step), panel.y(ys[i]));
}

void band(cairo_t* cr, const Panel& panel, const Curve& c, double step, Colour colour, bool edges) {
  if (c.low.empty()) return;
  cairo_move_to(cr, panel.x(0), panel.y(c.high[0]));
  for (std::size_t i = 1; i < c.high.size(); ++i)
    cairo_line_to(cr, panel.x(static_cast<double>(i) * step), panel.y(c.high[i]));
  for (std::size_t i = c.low.size(); i-- > 0;)
    cairo_line_to(cr, panel.x(static_cast<double>(i) * step), panel.y(c.low[i]));
  cairo_close_path(cr);
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, 0.22);
  cairo_fill(cr);
  if (!edges) return;
  cairo_save(cr);
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, 0.7);
  cairo_set_line_width(cr, 0.4);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  edge(cr, panel, c.high, step);
  cairo_stroke(cr);
  edge(cr, panel, c.low, step);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void line(cairo_t* cr, const Panel& panel, const Curve& c, double step, Colour colour, bool dashed,
          double width) {
  if (c.mean.empty()) return;
  cairo_save(cr);
  cairo_move_to(cr, panel.x(0), panel.y(c.mean[0]));
  for (std::size_t i = 1; i < c.mean.size(); ++i)
    cairo_line_to(cr, panel.x(static_cast<double>(i) * step), panel.y(c.mean[i]));
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, colour.a);
  cairo_set_line_width(cr, width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (dashed) {
    const double dash[] = {2.5 * width, 1.2 * width};
    cairo_set_dash(cr, dash, 2, 0);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

}  // namespace

void draw_episode_panel(cairo_t* cr, Rect area, std::span<const StyledCurve> curves,
                        int episodes_per_point, int exploration_switch, EpisodeAxes axes) {
  for (const auto& s : curves)
    if (s.curve->low.size() != s.curve->high.size() ||
        (!s.curve->low.empty() && s.curve->low.size() != s.curve->mean.size()))
      throw std::invalid_argument("a curve's band does not match its mean");
  const Panel panel(area, -150, 6150, kPerformanceMin, kPerformanceMax);
  panel.background(cr);
  const double xs[] = {0, 1000, 2000, 3000, 4000, 5000, 6000};
  const double ys[] = {-2, -1, 0, 1};
  panel.grid_x(cr, xs);
  panel.grid_y(cr, ys);

  panel.clip(cr);
  // Below the curves (zorder=1 in charts.py), as wide as matplotlib's linewidth=2.
  cairo_save(cr);
  cairo_set_source_rgb(cr, kSwitchLine.r, kSwitchLine.g, kSwitchLine.b);
  cairo_set_line_width(cr, 1.5);
  const double dash[] = {4, 2.5};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_move_to(cr, panel.x(exploration_switch), area.y);
  cairo_line_to(cr, panel.x(exploration_switch), area.bottom());
  cairo_stroke(cr);
  cairo_restore(cr);
  const double step = episodes_per_point;
  for (const auto& s : curves) band(cr, panel, *s.curve, step, s.colour, s.band_edges);
  for (const auto& s : curves) line(cr, panel, *s.curve, step, s.colour, s.dashed, s.line_width);
  cairo_restore(cr);

  std::vector<std::string> x_labels;
  if (axes.x_labels)
    for (double x : xs) x_labels.push_back(fmt::format("{}", static_cast<int>(x)));
  panel.ticks_x(cr, xs, x_labels);
  const std::string y_labels[] = {"−2", "−1", "0", "1"};
  panel.ticks_y(cr, ys, y_labels);
  if (axes.x_labels)
    draw_text(cr, "Episode", area.x + area.w / 2, area.bottom() + kEpisodeBelow,
              TextStyle{kLabelPt}, 0.5, 1);
  if (axes.y_title)
    draw_text(cr, "Performance", area.x - kEpisodeLeft + 1, area.y + area.h / 2,
              TextStyle{kLabelPt}, 0.5, 0, std::numbers::pi / 2);
}

}  // namespace vaup::figures
