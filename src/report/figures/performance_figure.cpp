// Figures 5.2, 5.4, ...: the five levels' mean performance (charts.py's episodes.pdf).
#include <stdexcept>

#include "report/figures/canvas.hpp"
#include "report/figures/episode_panel.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/legend.hpp"

namespace vaup::figures {

namespace {
constexpr double kPanelHeight = 118;
constexpr double kRight = 6;
}  // namespace

FigureSize draw(const PerformanceFigure& figure, const std::filesystem::path& out) {
  const double width = kPageWidthPt;
  std::vector<LegendEntry> entries;
  std::vector<StyledCurve> curves;
  if (figure.curves.size() != figure.levels.size())
    throw std::invalid_argument("performance figure: one curve per level");
  for (std::size_t l = 0; l < figure.levels.size(); ++l) {
    const Colour colour = level_colour(*figure.levels[l]);
    entries.push_back({"<tt>" + escape(std::string(figure.levels[l]->title())) + "</tt>",
                       line_swatch(colour, false, !figure.curves[l].low.empty())});
    curves.push_back({&figure.curves[l], colour});
  }
  const Legend legend(std::move(entries), width - 8, TextStyle{kLegendPt}, 14);

  const TextStyle title_style{kTitlePt, kTitleInk, false, true};
  const double title_h =
      figure.title.empty() ? 0 : measure_text(escape(figure.title), title_style).height + 1;
  const double legend_top = 3 + title_h;
  const double panel_top = legend_top + legend.height() + 3;
  const FigureSize size{width, panel_top + kPanelHeight + kEpisodeBelow + 3};

  Canvas canvas(out, size, figure.title);
  cairo_t* cr = canvas.cr();
  if (!figure.title.empty()) draw_text(cr, escape(figure.title), width / 2, 3, title_style, 0.5);
  legend.draw(cr, width / 2, legend_top);
  draw_episode_panel(cr, Rect{kEpisodeLeft, panel_top, width - kEpisodeLeft - kRight, kPanelHeight},
                     curves, figure.episodes_per_point, figure.exploration_switch);
  return canvas.finish();
}

}  // namespace vaup::figures
