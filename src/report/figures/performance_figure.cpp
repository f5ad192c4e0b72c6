// Figures 5.2, 5.4, ...: each level's mean performance in a panel of its own (small multiples,
// so no curve hides another), with a strip at its right edge: the published statistics of the
// curve (Tables A.136-A.144) beside ours with their intervals. The thesis code's own trials, where
// given, lie beneath ours in its colour: a light band with traced edges and a thin dashed mean.
#include <stdexcept>

#include "report/figures/canvas.hpp"
#include "report/figures/episode_panel.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/legend.hpp"
#include "report/figures/marker.hpp"

namespace vaup::figures {

namespace {

constexpr double kRowTitle = 11;  // the level's name above its panel
constexpr double kPanelHeight = 58;
constexpr double kRowGap = 3;
constexpr double kRight = 4;
constexpr double kStripWidth = 104;
constexpr double kStripGap = 8;
constexpr double kStripOffset = 0.2;  // ours left, the published right of a column's centre
constexpr double kPublishedCurveWidth = 0.9;

void draw_strip(cairo_t* cr, Rect area, const CurveSummary& s, bool labels) {
  const Panel panel(area, 0, static_cast<double>(kCurveStatKeys.size()), kPerformanceMin,
                    kPerformanceMax);
  panel.background(cr);
  const double ys[] = {-2, -1, 0, 1};
  panel.grid_y(cr, ys);
  std::vector<double> xs;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < kCurveStatKeys.size(); ++k) {
    const double centre = static_cast<double>(k) + 0.5;
    xs.push_back(centre);
    if (labels) names.push_back(std::string(kCurveStatLabels[k]));
    if (const auto& o = s.ours[k]) {
      const double x = panel.x(centre - kStripOffset);
      if (o->low && o->high) draw_interval(cr, x, panel.y(*o->high), panel.y(*o->low), kOursColour);
      draw_marker(cr, x, panel.y(o->value), kOursColour, false);
    }
    if (const auto& p = s.published[k])
      draw_marker(cr, panel.x(centre + kStripOffset), panel.y(*p), kPublishedColour, true);
  }
  panel.ticks_x(cr, xs, names, TextStyle{kTickPt - 0.5});
  const std::vector<std::string> none;
  panel.ticks_y(cr, ys, none);
}

}  // namespace

FigureSize draw(const PerformanceFigure& figure, const std::filesystem::path& out) {
  const double width = kPageWidthPt;
  if (figure.curves.size() != figure.levels.size())
    throw std::invalid_argument("performance figure: one curve per level");
  if (!figure.summaries.empty() && figure.summaries.size() != figure.levels.size())
    throw std::invalid_argument("performance figure: one summary per level, or none");
  const bool strips = !figure.summaries.empty();
  if (!figure.published_curves.empty() && figure.published_curves.size() != figure.levels.size())
    throw std::invalid_argument("performance figure: one published curve per level, or none");
  bool published_curves = false;
  for (const auto& c : figure.published_curves) published_curves |= !c.mean.empty();

  std::vector<LegendEntry> entries{
      {escape(figure.curves_label), line_swatch(kOursColour, false, true)}};
  if (published_curves)
    entries.push_back({escape(figure.published_curves_label),
                       line_swatch(kPublishedColour, true, true, kPublishedCurveWidth)});
  if (strips) {
    entries.push_back(
        {"ours: statistic with its interval", marker_swatch(kOursColour, false, true)});
    entries.push_back(
        {escape(figure.published_label), marker_swatch(kPublishedColour, true, false)});
  }
  const Legend legend(std::move(entries), width - 8, TextStyle{kLegendPt}, 14);

  const TextStyle title_style{kTitlePt, kTitleInk, false, true};
  const double title_h =
      figure.title.empty() ? 0 : measure_text(escape(figure.title), title_style).height + 1;
  const double legend_top = 3 + title_h;
  const double rows_top = legend_top + legend.height() + 2;
  const double row_h = kRowTitle + kPanelHeight + kRowGap;
  const auto n = static_cast<double>(figure.levels.size());
  const FigureSize size{width, rows_top + n * row_h - kRowGap + kEpisodeBelow + 3};
  const double curve_right = width - kRight - (strips ? kStripWidth + kStripGap : 0);

  Canvas canvas(out, size, figure.title);
  cairo_t* cr = canvas.cr();
  if (!figure.title.empty()) draw_text(cr, escape(figure.title), width / 2, 3, title_style, 0.5);
  legend.draw(cr, width / 2, legend_top);
  const TextStyle row_title{kLabelPt, kTitleInk, false, true};
  for (std::size_t l = 0; l < figure.levels.size(); ++l) {
    const double top = rows_top + static_cast<double>(l) * row_h;
    const bool last = l + 1 == figure.levels.size();
    draw_text(cr, escape(std::string(figure.levels[l]->title())), kEpisodeLeft,
              top + kRowTitle - 1.5, row_title, 0, 1);
    const Rect area{kEpisodeLeft, top + kRowTitle, curve_right - kEpisodeLeft, kPanelHeight};
    // The published trials beneath ours (the first curve lies lowest), thin and dashed, so
    // ours stays legible where the two coincide; the band's edges traced, so it does too.
    std::vector<StyledCurve> curves;
    if (published_curves && !figure.published_curves[l].mean.empty())
      curves.push_back(
          {&figure.published_curves[l], kPublishedColour, true, kPublishedCurveWidth, true});
    curves.push_back({&figure.curves[l], kOursColour});
    draw_episode_panel(cr, area, curves, figure.episodes_per_point, figure.exploration_switch,
                       EpisodeAxes{last, l == figure.levels.size() / 2});
    if (strips) {
      const Rect strip{curve_right + kStripGap, area.y, kStripWidth, kPanelHeight};
      if (l == 0)
        draw_text(cr, "statistics of the curve", strip.x + strip.w / 2, top + kRowTitle - 1.5,
                  TextStyle{kTickPt, kTitleInk}, 0.5, 1);
      draw_strip(cr, strip, figure.summaries[l], last);
    }
  }
  return canvas.finish();
}

}  // namespace vaup::figures
