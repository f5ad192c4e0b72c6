// Figures A.1–A.15: for one ablation table and level, every agent's evaluation episode as a
// filmstrip, a frame per step with the action's arrow, under the level's sprite key.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "report/figures/canvas.hpp"
#include "report/figures/episode_marks.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/frame_grid.hpp"
#include "report/figures/legend.hpp"
#include "report/figures/text.hpp"

namespace vaup::figures {

namespace {

constexpr double kMargin = 4;
constexpr double kFrameGap = 5;    // between the frames of a strip
constexpr double kEpisodeGap = 7;  // between one strip's step numbers and the next label
constexpr double kLabelGap = 2;    // between a label and its frames
constexpr double kMaxCell = 9;     // points per cell at most
constexpr double kMinCell = 4;     // below this a strip breaks into rows
constexpr double kStepPt = 6;

// A mark in the outcome colours (green ✓, red ✗), or a dash where there is none; a no-break
// space ties it to its word so no line can end between them.
std::string mark(std::string_view who, std::optional<bool> passed) {
  const std::string sign = !passed   ? R"(<span foreground="#4D4D4D">—</span>)"
                           : *passed ? R"(<span foreground="#009F6B" weight="bold">✓</span>)"
                                     : R"(<span foreground="#A60000" weight="bold">✗</span>)";
  return fmt::format("{}\u00a0{}", who, sign);
}

std::string lower_first(std::string_view s) {
  std::string out(s);
  if (!out.empty() && out[0] >= 'A' && out[0] <= 'Z')
    out[0] = static_cast<char>(out[0] - 'A' + 'a');
  return out;
}

std::string label_of(const EpisodeFilm& e) {
  const std::size_t steps = e.actions.size();
  return fmt::format(
      "<b>{}</b>\u2003{}\u2003{}\u2003<span foreground=\"#4D4D4D\">{} step{}, {}</span>",
      escape(e.agent), mark("ours", e.ours), mark("thesis", e.published), steps,
      steps == 1 ? "" : "s", escape(lower_first(kOutcomeLabels.at(e.outcome))));
}

void check(const EpisodeFilm& e) {
  if (e.frames.empty()) throw std::invalid_argument("filmstrip: an episode without frames");
  if (e.actions.size() + 1 != e.frames.size() || e.agent_cells.size() != e.frames.size())
    throw std::invalid_argument("filmstrip: " + e.agent +
                                ": frames, actions and agent cells do not match");
  if (e.outcome < 0 || e.outcome >= static_cast<int>(kOutcomeLabels.size()))
    throw std::invalid_argument("filmstrip: " + e.agent + ": no such outcome");
}

// One cell size for the figure, so that its strips compare; a strip too long for it breaks into
// rows of equal length.
struct StripLayout {
  std::size_t per_row = 0;
  double cell = 0;
  double frame_w = 0, frame_h = 0;
};

StripLayout layout_of(const FilmstripFigure& figure, double width) {
  std::size_t most_frames = 0;
  int rows = 0, cols = 0;
  for (const auto& e : figure.episodes) {
    check(e);
    most_frames = std::max(most_frames, e.frames.size());
    for (const auto& f : e.frames) rows = std::max(rows, f.rows), cols = std::max(cols, f.cols);
  }
  std::size_t per_row = most_frames;
  const auto cell_for = [&](std::size_t n) {
    return (width - 2 * kMargin - kFrameGap * static_cast<double>(n - 1)) /
           (static_cast<double>(n) * cols);
  };
  while (per_row > 1 && cell_for(per_row) < kMinCell) per_row = (per_row + 1) / 2;
  const double cell = std::min(kMaxCell, cell_for(per_row));
  return {per_row, cell, cols * cell, rows * cell};
}

// The last frame is framed in its outcome's colour.
void frame_outcome(cairo_t* cr, const EpisodeFilm& e, const gridworld::RgbFrame& frame, double x,
                   double y, double cell) {
  const Colour c = kOutcomeColours.at(static_cast<std::size_t>(e.outcome));
  cairo_save(cr);
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
  cairo_set_line_width(cr, 1.6);
  cairo_rectangle(cr, x - 0.8, y - 0.8, frame.cols * cell + 1.6, frame.rows * cell + 1.6);
  cairo_stroke(cr);
  cairo_restore(cr);
}

// One episode's frames from `y` on, each with its step number and the action taken from it;
// returns the y below its last row.
double draw_strip(cairo_t* cr, const EpisodeFilm& e, const StripLayout& layout, double row_h,
                  const TextStyle& step_style, double y) {
  const double cell = layout.cell;
  for (std::size_t f = 0; f < e.frames.size(); ++f) {
    const std::size_t col = f % layout.per_row;
    if (f > 0 && col == 0) y += row_h;
    const double x = kMargin + static_cast<double>(col) * (layout.frame_w + kFrameGap);
    draw_frame(cr, e.frames[f], x, y, cell);
    if (f + 1 < e.frames.size() && e.agent_cells[f])
      draw_action(cr, x, y, cell, *e.agent_cells[f], e.actions[f]);
    if (f + 1 == e.frames.size()) frame_outcome(cr, e, e.frames[f], x, y, cell);
    draw_text(cr, std::to_string(f), x + e.frames[f].cols * cell / 2, y + layout.frame_h + 2.5,
              step_style, 0.5);
  }
  return y;
}

}  // namespace

FigureSize draw(const FilmstripFigure& figure, const std::filesystem::path& out) {
  if (figure.episodes.empty()) throw std::invalid_argument("filmstrip figure: no episodes");
  const double width = kPageWidthPt;
  const StripLayout layout = layout_of(figure, width);

  const TextStyle title_style{kTitlePt, kTitleInk, false, true};
  const TextStyle label_style{kLabelPt, kTitleInk};
  const TextStyle step_style{kStepPt, kInk};
  const double title_h =
      figure.title.empty() ? 0 : measure_text(escape(figure.title), title_style).height + 4;

  const Legend key(key_entries(figure.key), width - 2 * kMargin, TextStyle{kLegendPt});
  const double key_h = figure.key.empty() ? 0 : key.height() + 4;

  std::vector<std::string> labels;
  double label_h = 0;
  for (const auto& e : figure.episodes) {
    labels.push_back(label_of(e));
    const auto extent = measure_text(labels.back(), label_style);
    if (extent.width > width - 2 * kMargin)
      throw std::invalid_argument("filmstrip: the label of " + e.agent + " is wider than the page");
    label_h = std::max(label_h, extent.height);
  }
  const double step_h = measure_text("0", step_style).height;
  const double row_h = layout.frame_h + 2.5 + step_h;

  double height = kMargin + title_h + key_h;
  for (const auto& e : figure.episodes) {
    const auto strip_rows = (e.frames.size() + layout.per_row - 1) / layout.per_row;
    height += label_h + kLabelGap + static_cast<double>(strip_rows) * row_h + kEpisodeGap;
  }
  height += kMargin - kEpisodeGap;

  Canvas canvas(out, FigureSize{width, height}, figure.title);
  cairo_t* cr = canvas.cr();
  double y = kMargin;
  if (!figure.title.empty()) {
    draw_text(cr, escape(figure.title), width / 2, y, title_style, 0.5);
    y += title_h;
  }
  if (!figure.key.empty()) {
    key.draw(cr, width / 2, y);
    y += key_h;
  }
  for (std::size_t i = 0; i < figure.episodes.size(); ++i) {
    draw_text(cr, labels[i], kMargin, y, label_style);
    y += label_h + kLabelGap;
    y = draw_strip(cr, figure.episodes[i], layout, row_h, step_style, y);
    y += row_h + kEpisodeGap;
  }
  return canvas.finish();
}

}  // namespace vaup::figures
