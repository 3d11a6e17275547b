// Shared grid-world mechanics for the book's 4-action grid domains
// (docs/domains.md, "Grid-world conventions"). Header-only, SDK headers only;
// not a plugin. Several env plugins include it: only ever ADD to it.
//
// Coordinates are (ROW, COL) with ROW 0 the south row: NORTH = ROW+1,
// SOUTH = ROW-1, EAST = COL+1, WEST = COL-1. Interior walls are thin walls
// between neighbouring cells; the outer boundary always blocks. A blocked
// move leaves the agent in place (it still costs the normal step reward).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "texplore/sdk.hpp"

namespace txenv {
namespace grid {

enum Dir : uint8_t { NORTH = 0, SOUTH = 1, EAST = 2, WEST = 3 };

inline int d_row(Dir d) { return d == NORTH ? 1 : d == SOUTH ? -1 : 0; }
inline int d_col(Dir d) { return d == EAST ? 1 : d == WEST ? -1 : 0; }

// The two directions at right angles to `d` (first, second).
inline Dir perpendicular(Dir d, bool second) {
  if (d == NORTH || d == SOUTH) return second ? WEST : EAST;
  return second ? SOUTH : NORTH;
}

// Movement noise of the code's grid worlds: the intended move with
// probability 1 - p_slip, otherwise one of the two perpendicular moves with
// equal probability. Drawn as the code does: one Bernoulli(p_slip) "slip",
// then a 50/50 choice (two draws on a slip, one otherwise). The default
// p_slip = 0.2 gives the book's 0.8 / 0.1 / 0.1.
inline Dir noisy(Dir intended, tx::Rng& rng, double p_slip = 0.2) {
  if (!rng.bernoulli(p_slip)) return intended;
  return perpendicular(intended, rng.bernoulli(0.5));
}

// Thin-wall tables of a rows x cols grid.
class Walls {
 public:
  Walls(int rows, int cols)
      : rows_(rows), cols_(cols),
        ns_(static_cast<size_t>(rows > 1 ? (rows - 1) * cols : 0), 0),
        ew_(static_cast<size_t>(cols > 1 ? rows * (cols - 1) : 0), 0) {
    if (rows < 1 || cols < 1) throw std::invalid_argument("grid::Walls: empty grid");
  }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool inside(int r, int c) const { return r >= 0 && r < rows_ && c >= 0 && c < cols_; }

  // Wall between (r, c) and (r+1, c): the "north-south" table, indexed by
  // column and by the gap between row r and r+1.
  void wall_north_of(int r, int c) { ns_.at(static_cast<size_t>(c * (rows_ - 1) + r)) = 1; }
  // Wall between (r, c) and (r, c+1): the "east-west" table.
  void wall_east_of(int r, int c) { ew_.at(static_cast<size_t>(r * (cols_ - 1) + c)) = 1; }
  // Walls on every side of (r, c), so no move enters or leaves it.
  void block_cell(int r, int c) {
    if (r + 1 < rows_) wall_north_of(r, c);
    if (r > 0) wall_north_of(r - 1, c);
    if (c + 1 < cols_) wall_east_of(r, c);
    if (c > 0) wall_east_of(r, c - 1);
  }

  bool blocked(int r, int c, Dir d) const {
    const int nr = r + d_row(d), nc = c + d_col(d);
    if (!inside(r, c) || !inside(nr, nc)) return true;
    switch (d) {
      case NORTH: return ns_[static_cast<size_t>(c * (rows_ - 1) + r)] != 0;
      case SOUTH: return ns_[static_cast<size_t>(c * (rows_ - 1) + nr)] != 0;
      case EAST: return ew_[static_cast<size_t>(r * (cols_ - 1) + c)] != 0;
      case WEST: return ew_[static_cast<size_t>(r * (cols_ - 1) + nc)] != 0;
    }
    return true;
  }
  // Applies a move; returns false (and leaves r, c) when it is blocked.
  bool move(int& r, int& c, Dir d) const {
    if (blocked(r, c, d)) return false;
    r += d_row(d);
    c += d_col(d);
    return true;
  }

 private:
  int rows_, cols_;
  std::vector<uint8_t> ns_, ew_;
};

// A grid drawn in YAML (a `layout` parameter): one string per row, the north
// row (the highest ROW) first; '.' floor, '#' wall cell, and each character
// of `marks` a floor cell whose positions are collected (goals, starts).
struct DrawnGrid {
  int rows = 0, cols = 0;
  std::vector<uint8_t> wall;                              // row-major, ROW 0 = south
  std::vector<std::vector<std::pair<int, int>>> marked;  // per character of `marks`

  bool walkable(int r, int c) const {
    return r >= 0 && r < rows && c >= 0 && c < cols && !wall[static_cast<size_t>(r * cols + c)];
  }
  // Wall cells blocked on every side.
  Walls walls() const {
    Walls w(rows, cols);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
        if (wall[static_cast<size_t>(r * cols + c)]) w.block_cell(r, c);
    return w;
  }
  // Every floor cell that carries none of the marks in `except`.
  std::vector<std::pair<int, int>> floor_cells(const std::string& marks, const std::string& except) const {
    std::vector<std::pair<int, int>> out;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        if (!walkable(r, c)) continue;
        bool excluded = false;
        for (char m : except)
          for (const auto& cell : marked[marks.find(m)]) excluded = excluded || (cell.first == r && cell.second == c);
        if (!excluded) out.push_back({r, c});
      }
    return out;
  }
};

// Reads `key` (an empty list gives rows = 0: not drawn); refuses ragged rows
// and unknown characters, naming the key, the row and the column.
inline DrawnGrid read_drawn_grid(const tx::Params& p, const std::string& key, const std::string& marks) {
  DrawnGrid g;
  g.marked.resize(marks.size());
  const std::vector<std::string> lines = p.get_string_list(key);
  if (lines.empty()) return g;
  g.rows = static_cast<int>(lines.size());
  g.cols = static_cast<int>(lines[0].size());
  if (g.cols == 0) p.fail(key, "row 0 is empty");
  g.wall.assign(static_cast<size_t>(g.rows * g.cols), 0);
  for (int i = 0; i < g.rows; ++i) {
    const std::string& line = lines[static_cast<size_t>(i)];
    if (static_cast<int>(line.size()) != g.cols)
      p.fail(key, "row " + std::to_string(i) + " has " + std::to_string(line.size()) + " cells, row 0 has " +
                      std::to_string(g.cols) + " (every row needs as many)");
    const int r = g.rows - 1 - i;  // the first string is the north row
    for (int c = 0; c < g.cols; ++c) {
      const char ch = line[static_cast<size_t>(c)];
      const size_t m = marks.find(ch);
      if (ch == '#') g.wall[static_cast<size_t>(r * g.cols + c)] = 1;
      else if (m != std::string::npos) g.marked[m].push_back({r, c});
      else if (ch != '.')
        p.fail(key, "row " + std::to_string(i) + ", column " + std::to_string(c) + ": unknown cell '" +
                        std::string(1, ch) + "' (expected '.', '#' or one of '" + marks + "')");
    }
  }
  return g;
}

// EpisodeClock lives in episode_clock.hpp (the continuous envs use it too);
// this keeps the grid worlds' tx::EpisodeClock spelling working.
using tx::EpisodeClock;

}  // namespace grid
}  // namespace txenv
