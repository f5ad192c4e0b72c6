// Figure 4.1: the five levels' first frames side by side, labelled (a) ... (e), over the key of
// their sprites.
#include <stdexcept>

#include "report/figures/canvas.hpp"
#include "report/figures/episode_marks.hpp"
#include "report/figures/figures.hpp"
#include "report/figures/frame_grid.hpp"
#include "report/figures/legend.hpp"
#include "report/figures/text.hpp"

namespace vaup::figures {

FigureSize draw(const LevelFrames& figure, const std::filesystem::path& out) {
  const auto& levels = figure.levels;
  if (levels.empty() || levels.size() > 26)
    throw std::invalid_argument("levels figure: needs 1 to 26 levels");
  std::vector<LabelledFrame> items;
  for (std::size_t i = 0; i < levels.size(); ++i)
    items.push_back({&levels[i].second, std::string("(") + static_cast<char>('a' + i) + ") " +
                                            escape(levels[i].first)});
  const double width = kPageWidthPt;
  const FrameGrid grid(std::move(items), width, static_cast<int>(levels.size()), 16);
  const Legend key(key_entries(figure.key), width - 8, TextStyle{kLegendPt});
  const double top = 6;
  const double key_top = top + grid.height() + 6;
  const FigureSize size{width,
                        (figure.key.empty() ? top + grid.height() : key_top + key.height()) + 4};
  Canvas canvas(out, size, "Levels");
  grid.draw(canvas.cr(), top);
  if (!figure.key.empty()) key.draw(canvas.cr(), width / 2, key_top);
  return canvas.finish();
}

}  // namespace vaup::figures
