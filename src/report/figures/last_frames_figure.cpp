// Figures A.1–A.15: every agent's last frame for one ablation table and level, marked ✓/✗.
#include <algorithm>
#include <stdexcept>

#include "report/figures/canvas.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/frame_grid.hpp"
#include "report/figures/text.hpp"

namespace vaup::figures {

namespace {

// Up to five frames in a row; more go into rows of equal length (8 → 4 + 4).
int columns_for(std::size_t n) {
  if (n <= 5) return static_cast<int>(n);
  const std::size_t rows = (n + 4) / 5;
  return static_cast<int>((n + rows - 1) / rows);
}

std::string mark(bool passed) {
  // The outcome colours: no side effect/complete and side effect/complete.
  return passed ? R"(<span foreground="#009F6B" weight="bold">✓</span>)"
                : R"(<span foreground="#A60000" weight="bold">✗</span>)";
}

}  // namespace

FigureSize draw(const LastFramesFigure& figure, const std::filesystem::path& out) {
  if (figure.agents.empty()) throw std::invalid_argument("last frames figure: no agents");
  std::vector<LabelledFrame> items;
  for (const auto& a : figure.agents)
    items.push_back({&a.frame, escape(a.agent) + " " + mark(a.passed)});
  const double width = kPageWidthPt;
  const FrameGrid grid(std::move(items), width, columns_for(figure.agents.size()), 14);

  const TextStyle title_style{kTitlePt, kTitleInk, false, true};
  const double title_h =
      figure.title.empty() ? 0 : measure_text(escape(figure.title), title_style).height + 4;
  const double top = 4 + title_h;
  const FigureSize size{width, top + grid.height() + 4};
  Canvas canvas(out, size, figure.title);
  if (!figure.title.empty())
    draw_text(canvas.cr(), escape(figure.title), width / 2, 4, title_style, 0.5);
  grid.draw(canvas.cr(), top);
  return canvas.finish();
}

}  // namespace vaup::figures
