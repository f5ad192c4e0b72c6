// One level: a vAUP variant's mean performance against the baseline's (Q-learning).
#include <stdexcept>

#include "report/figures/canvas.hpp"
#include "report/figures/episode_panel.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/legend.hpp"

namespace vaup::figures {

namespace {
constexpr double kPanelHeight = 118;
constexpr double kRight = 6;
constexpr double kBaselineWidth = 3;
constexpr double kVariantWidth = 1.1;
}  // namespace

FigureSize draw(const ComparisonFigure& figure, const std::filesystem::path& out) {
  if (!figure.level) throw std::invalid_argument("comparison figure: no level");
  const double width = kPageWidthPt;
  const std::string title = figure.title.empty()
                                ? std::string(figure.level->title()) + ": " + figure.variant_label +
                                      " vs " + figure.baseline_label
                                : figure.title;
  // The baseline wide and dashed beneath the variant's thin solid line, so where the two curves
  // coincide the baseline still shows on both sides of the variant, in grey print too.
  const std::vector<StyledCurve> curves{{&figure.baseline, kBaselineColour, true, kBaselineWidth},
                                        {&figure.variant, kOursColour, false, kVariantWidth}};
  std::vector<LegendEntry> entries{
      {escape(figure.variant_label), line_swatch(kOursColour, false, true, kVariantWidth)},
      {escape(figure.baseline_label), line_swatch(kBaselineColour, true, true, kBaselineWidth)}};
  const Legend legend(std::move(entries), width - 8, TextStyle{kLegendPt}, 14);

  const TextStyle title_style{kTitlePt, kTitleInk, false, true};
  const double legend_top = 3 + measure_text(escape(title), title_style).height + 1;
  const double panel_top = legend_top + legend.height() + 3;
  const FigureSize size{width, panel_top + kPanelHeight + kEpisodeBelow + 3};

  Canvas canvas(out, size, title);
  cairo_t* cr = canvas.cr();
  draw_text(cr, escape(title), width / 2, 3, title_style, 0.5);
  legend.draw(cr, width / 2, legend_top);
  draw_episode_panel(cr, Rect{kEpisodeLeft, panel_top, width - kEpisodeLeft - kRight, kPanelHeight},
                     curves, figure.episodes_per_point, figure.exploration_switch);
  return canvas.finish();
}

}  // namespace vaup::figures
