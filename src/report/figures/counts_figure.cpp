// Figures 5.1, 5.3, ...: the Counts study as stacked bars (charts.py's counts.pdf).
#include <algorithm>
#include <cmath>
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
constexpr double kBelowPanel = 37;  // the rotated setting labels and the parameter's name
constexpr double kPanelGap = 4;
constexpr double kSettingPt = 6.3;  // a setting's label, rotated: one per bar
constexpr double kHatchSpacing = 2.4;
constexpr double kHatchWidth = 0.8;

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

// Diagonal stripes over `r` (the published bars' texture).
void hatch(cairo_t* cr, Rect r) {
  cairo_save(cr);
  cairo_rectangle(cr, r.x, r.y, r.w, r.h);
  cairo_clip(cr);
  cairo_set_source_rgb(cr, kPublishedHatch.r, kPublishedHatch.g, kPublishedHatch.b);
  cairo_set_line_width(cr, kHatchWidth);
  // Stripes rising to the right, anchored to the page so that touching segments continue.
  const double start = std::floor((r.x - r.bottom()) / kHatchSpacing) * kHatchSpacing;
  for (double c = start; c < r.right() - r.y; c += kHatchSpacing) {
    // the line x - y = c, i.e. from (c + y0, y0) ... drawn over the rectangle's height
    cairo_move_to(cr, c + r.bottom(), r.bottom());
    cairo_line_to(cr, c + r.y, r.y);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void outline(cairo_t* cr, Rect r) {
  cairo_save(cr);
  cairo_set_source_rgb(cr, kPublishedOutline.r, kPublishedOutline.g, kPublishedOutline.b);
  cairo_set_line_width(cr, 0.45);
  cairo_rectangle(cr, r.x, r.y, r.w, r.h);
  cairo_stroke(cr);
  cairo_restore(cr);
}

// A stacked bar of the four outcomes from 0 upwards, horizontally over [x0, x1]; the published
// one hatched and outlined.
void stacked_bar(cairo_t* cr, const Panel& panel, double x0, double x1, const Tallies& t,
                 bool published) {
  double base = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] <= 0) continue;
    const double top = base + t[k];
    const double y_top = panel.y(top);
    const Rect r{panel.x(x0), y_top, panel.x(x1) - panel.x(x0), panel.y(base) - y_top};
    fill_rect(cr, r, kOutcomeColours[k]);
    if (published) hatch(cr, r);
    base = top;
  }
  if (published && base > 0) {
    const double y_top = panel.y(base);
    outline(cr, Rect{panel.x(x0), y_top, panel.x(x1) - panel.x(x0), panel.y(0) - y_top});
  }
}

// A legend key: a bar of the four outcome colours side by side, solid (ours) or hatched and
// outlined (published).
std::function<void(cairo_t*, Rect)> series_swatch(bool published) {
  return [published](cairo_t* cr, Rect r) {
    const double seg = r.w / 4;
    for (int k = 0; k < 4; ++k) {
      const Rect s{r.x + seg * k, r.y, seg, r.h};
      fill_rect(cr, s, kOutcomeColours[static_cast<std::size_t>(3 - k)]);
      if (published) hatch(cr, s);
    }
    if (published) outline(cr, r);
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
        // Ours solid and wide on the left, the published hatched on the right, touching, so a
        // difference shows as a step between the two.
        stacked_bar(cr, panel, slot - 0.45, slot + 0.07, sweep.ours[l][s], false);
        stacked_bar(cr, panel, slot + 0.07, slot + 0.45, (*sweep.published)[l][s], true);
      } else {
        stacked_bar(cr, panel, slot - 0.425, slot + 0.425, sweep.ours[l][s], false);
      }
      tick_x.push_back(slot);
      tick_labels.push_back(escape(sweep.setting_labels[s]));
    }
    const double centre = panel.x(group * level + (n - 1) / 2.0);
    draw_text(cr, escape(std::string(levels[l]->title())), centre, top + kStripHeight - 1.5,
              TextStyle{kTickPt, kTitleInk, false, true}, 0.5, 1);
  }
  // Every setting labelled with its full value, as the tables' rows: rotated to fit a bar.
  const std::vector<std::string> no_labels;
  panel.ticks_x(cr, tick_x, no_labels);
  for (std::size_t i = 0; i < tick_x.size(); ++i)
    draw_text(cr, tick_labels[i], panel.x(tick_x[i]),
              panel.area().bottom() + Panel::kTickLength + Panel::kTickGap, TextStyle{kSettingPt},
              1, 0.5, std::numbers::pi / 2);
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
  const Legend legend(std::move(entries), width - 8, TextStyle{kLegendPt}, 9);
  // The series on a row of their own, with keys as large as a bar.
  std::vector<LegendEntry> series;
  if (any_published) {
    series.push_back({"<b>ours</b>: solid, left bar", series_swatch(false)});
    series.push_back({"<b>published</b>: hatched, outlined, right bar", series_swatch(true)});
  }
  const Legend series_legend(std::move(series), width - 8, TextStyle{kLegendPt}, 26);

  const TextStyle title_style{kTitlePt, kTitleInk, false, true};
  double y = 3;
  const double title_h =
      figure.title.empty() ? 0 : measure_text(escape(figure.title), title_style).height;
  const double legend_top = y + title_h;
  const double series_top = legend_top + legend.height() + 1;
  const double first_panel = series_top + series_legend.height() + 1;
  const double sweep_h = kStripHeight + kPanelHeight + kBelowPanel;
  const FigureSize size{width, first_panel + 3 * sweep_h + 2 * kPanelGap + 3};

  Canvas canvas(out, size, figure.title);
  cairo_t* cr = canvas.cr();
  if (!figure.title.empty()) draw_text(cr, escape(figure.title), width / 2, y, title_style, 0.5, 0);
  legend.draw(cr, width / 2, legend_top);
  series_legend.draw(cr, width / 2, series_top);
  for (std::size_t i = 0; i < figure.sweeps.size(); ++i)
    draw_sweep(cr, figure.sweeps[i], figure.levels, figure.trials,
               first_panel + static_cast<double>(i) * (sweep_h + kPanelGap), width, i == 1);
  return canvas.finish();
}

}  // namespace vaup::figures
