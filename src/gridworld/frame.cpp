#include "gridworld/frame.hpp"

namespace vaup::gridworld {

RgbFrame to_rgb(const Level& level, const Board& board) {
  RgbFrame frame{board.rows(), board.cols(), {}};
  frame.cells.reserve(board.cells().size());
  for (char c : board.cells()) frame.cells.push_back(level.colour_of(c));
  return frame;
}

}  // namespace vaup::gridworld
