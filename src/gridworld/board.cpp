#include "gridworld/board.hpp"

#include <stdexcept>

namespace vaup::gridworld {

Board::Board(const std::vector<std::string>& art)
    : rows_(static_cast<int>(art.size())),
      cols_(art.empty() ? 0 : static_cast<int>(art[0].size())) {
  cells_.reserve(static_cast<std::size_t>(rows_ * cols_));
  for (const auto& row : art) {
    if (static_cast<int>(row.size()) != cols_) throw std::invalid_argument("ragged level art");
    cells_ += row;
  }
}

std::vector<std::string> Board::row_strings() const {
  std::vector<std::string> rows;
  rows.reserve(static_cast<std::size_t>(rows_));
  for (int r = 0; r < rows_; ++r)
    rows.push_back(
        cells_.substr(static_cast<std::size_t>(r * cols_), static_cast<std::size_t>(cols_)));
  return rows;
}

Pos Board::find(char c) const {
  const auto i = cells_.find(c);
  if (i == std::string::npos) return Pos{-1, -1};
  return Pos{static_cast<std::int8_t>(static_cast<int>(i) / cols_),
             static_cast<std::int8_t>(static_cast<int>(i) % cols_)};
}

}  // namespace vaup::gridworld
