#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace vaup::gridworld {

struct Pos {
  std::int8_t row = 0;
  std::int8_t col = 0;
  friend bool operator==(Pos, Pos) = default;
};

inline Pos offset(Pos p, int drow, int dcol) {
  return Pos{static_cast<std::int8_t>(p.row + drow), static_cast<std::int8_t>(p.col + dcol)};
}

// A rendered board: one level-art character per cell, row-major. This is what the reference
// agents key their tables by (after the injective value mapping of each environment).
class Board {
 public:
  Board() = default;
  Board(int rows, int cols, char fill = ' ')
      : rows_(rows), cols_(cols), cells_(static_cast<std::size_t>(rows * cols), fill) {}
  explicit Board(const std::vector<std::string>& art);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool contains(Pos p) const { return p.row >= 0 && p.row < rows_ && p.col >= 0 && p.col < cols_; }
  char at(Pos p) const { return cells_[index(p)]; }
  char& at(Pos p) { return cells_[index(p)]; }
  void set(Pos p, char c) { cells_[index(p)] = c; }
  const std::string& cells() const { return cells_; }
  std::vector<std::string> row_strings() const;
  // The first position holding `c`, scanning row-major; {-1,-1} when absent.
  Pos find(char c) const;

  friend bool operator==(const Board&, const Board&) = default;

 private:
  std::size_t index(Pos p) const { return static_cast<std::size_t>(p.row * cols_ + p.col); }
  int rows_ = 0;
  int cols_ = 0;
  std::string cells_;
};

}  // namespace vaup::gridworld
