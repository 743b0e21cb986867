// Cell-linked-list neighbour search (Monaghan & Lattanzio 1985; Hockney & Eastwood 1988).
//
// Particles are binned into square cells of side >= the kernel support and sorted by cell, cells
// numbered line by line (rows of constant y by default), so the particles of the three cells of
// a line next to each other are one contiguous index range: a neighbour query visits three
// ranges, and memory is read in order.
//
// The ranges describe the points as they were binned. Once they have moved (the simulation
// re-bins only every few steps, when its neighbour list asks), a query of radius r around a point
// still finds every point within r as long as r plus the largest displacement since the binning
// is at most cell_size(); the simulation keeps that displacement below half the list's skin, a
// few per cent of the kernel support.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace overtop {

class CellList {
 public:
  /// Cells are made this fraction larger than asked: room for the skin of a neighbour list
  /// (neighbours/neighbour_list.hpp) built from the 3x3 cells with a radius above cell_size.
  static constexpr double kSkin = 0.05;

  /// How the cells are numbered, hence the particles ordered: row by row (x fastest), or line
  /// by line along the shorter side of the grid (columns when the grid is wider than tall), so
  /// that a line holds fewer particles and a pass in index order looks less far ahead.
  enum class Order { Rows, ShortLines };

  /// Grid over [x_min, x_max] x [y_min, y_max] with cells of side cell_size (1 + skin) (m).
  CellList(double x_min, double x_max, double y_min, double y_max, double cell_size,
           double skin = kSkin);

  /// Bins the points and returns the order that sorts them by cell (new i <- old order[i]),
  /// stable inside a cell; the cell ranges then describe the points reordered by it, so no
  /// build_sorted is needed. Points outside the grid are clamped into the border cells. Reuses
  /// its buffers: no allocation once the particle count has been reached.
  const std::vector<std::uint32_t>& bin(const std::vector<double>& x, const std::vector<double>& y,
                                        Order order = Order::Rows);

  /// As bin (rows), returning a copy of the order (for tests).
  std::vector<std::size_t> sort_order(const std::vector<double>& x, const std::vector<double>& y);

  /// Rebuilds cell ranges for points already sorted by `sort_order` (rows).
  void build_sorted(const std::vector<double>& x, const std::vector<double>& y);

  /// Calls fn(begin, end) for the (up to) three contiguous index ranges that cover the 3x3 cells
  /// around point (px, py).
  template <class Fn>
  void for_each_range(double px, double py, Fn&& fn) const {
    for_each_range(px, py, 1, fn);
  }

  /// The same over the (2 reach + 1)^2 cells around (px, py): 2 reach + 1 ranges, one per line.
  template <class Fn>
  void for_each_range(double px, double py, int reach, Fn&& fn) const {
    const int cx = cell_x(px), cy = cell_y(py);
    const int l = columns_ ? cx : cy, p = columns_ ? cy : cx;
    const int l0 = l > reach ? l - reach : 0, l1 = l + reach < nl_ ? l + reach : nl_ - 1;
    const int p0 = p > reach ? p - reach : 0, p1 = p + reach < np_ ? p + reach : np_ - 1;
    for (int line = l0; line <= l1; ++line) {
      const std::size_t b = start_[line * np_ + p0], e = start_[line * np_ + p1 + 1];
      if (b < e) fn(b, e);
    }
  }

  /// For the point of sorted index i, in the cell it was binned into: calls fn(begin, end) for
  /// the ranges of the indices j > i in the (2 reach + 1)^2 cells around it. Every pair of
  /// points binned at most reach cells apart (in x and y) is so visited once, from its lower
  /// index: the half stencil of a pair-symmetric loop.
  template <class Fn>
  void for_each_forward_range(std::size_t i, int reach, Fn&& fn) const {
    const int c = static_cast<int>(sorted_cell_[i]);
    const int l = c / np_, p = c - l * np_;
    const int l1 = l + reach < nl_ ? l + reach : nl_ - 1;
    const int p0 = p > reach ? p - reach : 0, p1 = p + reach < np_ ? p + reach : np_ - 1;
    const std::size_t e = start_[l * np_ + p1 + 1];
    if (i + 1 < e) fn(i + 1, e);
    for (int line = l + 1; line <= l1; ++line) {
      const std::size_t b = start_[line * np_ + p0], f = start_[line * np_ + p1 + 1];
      if (b < f) fn(b, f);
    }
  }

  /// All neighbours j != i within radius (m) of each particle, sorted; for tests and debugging
  /// (from the half stencil of for_each_forward_range, mirrored).
  std::vector<std::vector<std::size_t>> neighbour_lists(const std::vector<double>& x,
                                                        const std::vector<double>& y,
                                                        double radius) const;

  int cell_x(double px) const;
  int cell_y(double py) const;
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell_size() const { return size_; }
  /// Whether the cells are numbered by columns (x-major) in the current binning.
  bool by_columns() const { return columns_; }
  /// Changes every time the points are binned (bin, sort_order, build_sorted): lets a neighbour
  /// list built from these cells tell whether it is still current.
  std::uint64_t stamp() const { return stamp_; }

 private:
  int cell_index(double px, double py) const {
    return columns_ ? cell_x(px) * ny_ + cell_y(py) : cell_y(py) * nx_ + cell_x(px);
  }
  void set_order(Order order);

  double x_min_, y_min_, size_, inv_size_;
  int nx_, ny_;
  bool columns_ = false;  // lines of cells are columns (x-major numbering)
  int nl_ = 0, np_ = 0;   // number of lines, cells per line
  std::uint64_t stamp_ = 0;
  std::vector<std::size_t> start_;  // start_[c] .. start_[c+1]: particles of cell c
  std::vector<std::uint32_t> cell_of_, order_;
  std::vector<std::uint32_t> sorted_cell_;  // cell of each point, in the sorted order
  std::vector<std::size_t> next_;
};

/// O(N^2) reference search: all j != i with |x_i - x_j| < radius, sorted. For tests/debugging.
std::vector<std::vector<std::size_t>> brute_force_neighbours(const std::vector<double>& x,
                                                             const std::vector<double>& y,
                                                             double radius);

}  // namespace overtop
