// Figures 5.1, 5.3, ...: the Counts study as stacked bars (charts.py's counts.pdf).
#include <algorithm>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "report/figures/canvas.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/legend.hpp"
#include "report/figures/panel.hpp"

namespace vaup::figures {

namespace {

constexpr double kLeft = 36;  // y tick labels and the rotated "Trials"
constexpr double kRight = 4;
constexpr double kStripHeight = 11;  // level names above each panel
constexpr double kPanelHeight = 62;
constexpr double kBelowPanel = 24;  // tick labels and the parameter's name
constexpr double kPanelGap = 4;
constexpr double kPublishedLighten = 0.55;

const char* axis_markup(Sweep s) {
  switch (s) {
    case Sweep::Gamma:
      return "<i>γ</i>";
    case Sweep::Lambda:
      return "<i>λ</i>";
    case Sweep::NumRewards:
      return "|<i>ℛ</i>|";
  }
  return "";
}

// A stacked bar of the four outcomes from 0 upwards, horizontally over [x0, x1].
void stacked_bar(cairo_t* cr, const Panel& panel, double x0, double x1, const Tallies& t,
                 double lighten_by) {
  double base = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] <= 0) continue;
    const double top = base + t[k];
    const double y_top = panel.y(top);
    fill_rect(cr, Rect{panel.x(x0), y_top, panel.x(x1) - panel.x(x0), panel.y(base) - y_top},
              lighten(kOutcomeColours[k], lighten_by));
    base = top;
  }
}

// A legend key: a small stacked bar of the four outcome colours.
std::function<void(cairo_t*, Rect)> stack_swatch(double lighten_by) {
  return [lighten_by](cairo_t* cr, Rect r) {
    const double seg = r.h / 4;
    for (int k = 0; k < 4; ++k)
      fill_rect(cr, Rect{r.x + r.w * 0.2, r.bottom() - seg * (k + 1), r.w * 0.6, seg},
                lighten(kOutcomeColours[static_cast<std::size_t>(k)], lighten_by));
  };
}

void check(const SweepCounts& s, std::size_t levels) {
  const auto n = s.setting_labels.size();
  if (n == 0) throw std::invalid_argument("counts figure: a sweep has no settings");
  if (s.ours.size() != levels || (s.published && s.published->size() != levels))
    throw std::invalid_argument("counts figure: tallies ≠ levels");
  for (const auto& level : s.ours)
    if (level.size() != n) throw std::invalid_argument("counts figure: tallies ≠ settings");
  if (s.published)
    for (const auto& level : *s.published)
      if (level.size() != n)
        throw std::invalid_argument("counts figure: published tallies ≠ settings");
}

void draw_sweep(cairo_t* cr, const SweepCounts& sweep, const LevelList& levels, int trials,
                double top, double width, bool y_title) {
  const int level_count = static_cast<int>(levels.size());
  const int n = static_cast<int>(sweep.setting_labels.size());
  const int group = n + 1;  // charts.py: offset = len(iter) + 1
  const double last = static_cast<double>(group * (level_count - 1) + n - 1);
  const Panel panel(Rect{kLeft, top + kStripHeight, width - kLeft - kRight, kPanelHeight}, -1,
                    last + 1, 0, trials);
  panel.background(cr);
  const double y_ticks[] = {0, trials / 2.0, static_cast<double>(trials)};
  panel.grid_y(cr, y_ticks);

  // charts.py reverses λ (1/0.001 first in the study) so the axis grows to the right.
  auto at = [&](int i) { return sweep.sweep == Sweep::Lambda ? n - 1 - i : i; };
  const bool published = sweep.published.has_value();
  const int stride = sweep.sweep == Sweep::NumRewards ? 3 : 2;
  std::vector<double> tick_x;
  std::vector<std::string> tick_labels;
  for (int level = 0; level < level_count; ++level) {
    const auto l = static_cast<std::size_t>(level);
    for (int i = 0; i < n; ++i) {
      const double slot = i + group * level;
      const auto s = static_cast<std::size_t>(at(i));
      if (published) {
        // Ours solid and wide on the left, the thesis's lighter on the right, touching, so a
        // difference shows as a step between the two.
        stacked_bar(cr, panel, slot - 0.45, slot + 0.07, sweep.ours[l][s], 0);
        stacked_bar(cr, panel, slot + 0.07, slot + 0.45, (*sweep.published)[l][s],
                    kPublishedLighten);
      } else {
        stacked_bar(cr, panel, slot - 0.425, slot + 0.425, sweep.ours[l][s], 0);
      }
      tick_x.push_back(slot);
      tick_labels.push_back(i % stride == 0 ? escape(sweep.setting_labels[s]) : "");
    }
    const double centre = panel.x(group * level + (n - 1) / 2.0);
    draw_text(cr, escape(std::string(levels[l]->title())), centre, top + kStripHeight - 1.5,
              TextStyle{kTickPt, kTitleInk, true}, 0.5, 1);
  }
  panel.ticks_x(cr, tick_x, tick_labels);
  const std::string y_labels[] = {"0", fmt::format("{:g}", trials / 2.0), std::to_string(trials)};
  panel.ticks_y(cr, y_ticks, y_labels);
  draw_text(cr, axis_markup(sweep.sweep), panel.x((last - 1) / 2 + 0.5),
            panel.area().bottom() + kBelowPanel, TextStyle{kLabelPt}, 0.5, 1);
  if (y_title)
    draw_text(cr, "Trials", 9, panel.area().y + panel.area().h / 2, TextStyle{kLabelPt}, 0.5, 0.5,
              std::numbers::pi / 2);
}

}  // namespace

FigureSize draw(const CountsFigure& figure, const std::filesystem::path& out) {
  if (figure.trials <= 0) throw std::invalid_argument("counts figure: trials must be positive");
  if (figure.levels.empty()) throw std::invalid_argument("counts figure: no levels");
  for (const auto& s : figure.sweeps) check(s, figure.levels.size());
  const double width = kPageWidthPt;
  const bool any_published = std::any_of(figure.sweeps.begin(), figure.sweeps.end(),
                                         [](const auto& s) { return s.published.has_value(); });

  // charts.py's legend order: the reverse of the stacking, best outcome first.
  std::vector<LegendEntry> entries;
  for (int k = 3; k >= 0; --k)
    entries.push_back({escape(kOutcomeLabels[static_cast<std::size_t>(k)]),
                       box_swatch(kOutcomeColours[static_cast<std::size_t>(k)])});
  if (any_published) {
    entries.push_back({"ours (left bar)", stack_swatch(0)});
    entries.push_back({"thesis (right bar, lighter)", stack_swatch(kPublishedLighten)});
  }
  const Legend legend(std::move(entries), width - 8, TextStyle{kLegendPt}, 9);

  const TextStyle title_style{kTitlePt, kTitleInk, false, true};
  double y = 3;
  const double title_h =
      figure.title.empty() ? 0 : measure_text(escape(figure.title), title_style).height;
  const double legend_top = y + title_h;
  const double first_panel = legend_top + legend.height() + 1;
  const double sweep_h = kStripHeight + kPanelHeight + kBelowPanel;
  const FigureSize size{width, first_panel + 3 * sweep_h + 2 * kPanelGap + 3};

  Canvas canvas(out, size, figure.title);
  cairo_t* cr = canvas.cr();
  if (!figure.title.empty()) draw_text(cr, escape(figure.title), width / 2, y, title_style, 0.5, 0);
  legend.draw(cr, width / 2, legend_top);
  for (std::size_t i = 0; i < figure.sweeps.size(); ++i)
    draw_sweep(cr, figure.sweeps[i], figure.levels, figure.trials,
               first_panel + static_cast<double>(i) * (sweep_h + kPanelGap), width, i == 1);
  return canvas.finish();
}

}  // namespace vaup::figures
