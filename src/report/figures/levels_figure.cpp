// Figure 4.1: the five levels' first frames side by side, labelled (a) ... (e).
#include <stdexcept>

#include "report/figures/canvas.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/frame_grid.hpp"
#include "report/figures/text.hpp"

namespace vaup::figures {

FigureSize draw(const LevelFrames& levels, const std::filesystem::path& out) {
  if (levels.empty() || levels.size() > 26)
    throw std::invalid_argument("levels figure: needs 1 to 26 levels");
  std::vector<LabelledFrame> items;
  for (std::size_t i = 0; i < levels.size(); ++i)
    items.push_back({&levels[i].second, std::string("(") + static_cast<char>('a' + i) + ") " +
                                            escape(levels[i].first)});
  const double width = kPageWidthPt;
  const FrameGrid grid(std::move(items), width, static_cast<int>(levels.size()), 16);
  const double top = 6;
  const FigureSize size{width, top + grid.height() + 4};
  Canvas canvas(out, size, "Levels");
  grid.draw(canvas.cr(), top);
  return canvas.finish();
}

}  // namespace vaup::figures
