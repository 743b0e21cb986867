// Cell-linked-list neighbour search (Monaghan & Lattanzio 1985; Hockney & Eastwood 1988).
//
// Particles are binned into square cells of side >= the kernel support and sorted by cell
// (row-major), so the particles of the three cells of a row next to each other are one
// contiguous index range: a neighbour query visits three ranges, and memory is read in order.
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

  /// Grid over [x_min, x_max] x [y_min, y_max] with cells of side cell_size (1 + skin) (m).
  CellList(double x_min, double x_max, double y_min, double y_max, double cell_size,
           double skin = kSkin);

  /// Bins the points and returns the order that sorts them by cell (new i <- old order[i]),
  /// stable inside a cell; the cell ranges then describe the points reordered by it, so no
  /// build_sorted is needed. Points outside the grid are clamped into the border cells. Reuses
  /// its buffers: no allocation once the particle count has been reached.
  const std::vector<std::uint32_t>& bin(const std::vector<double>& x, const std::vector<double>& y);

  /// As bin, returning a copy of the order (for tests).
  std::vector<std::size_t> sort_order(const std::vector<double>& x, const std::vector<double>& y);

  /// Rebuilds cell ranges for points already sorted by `sort_order`.
  void build_sorted(const std::vector<double>& x, const std::vector<double>& y);

  /// Calls fn(begin, end) for the (up to) three contiguous index ranges that cover the 3x3 cells
  /// around point (px, py).
  template <class Fn>
  void for_each_range(double px, double py, Fn&& fn) const {
    for_each_range(px, py, 1, fn);
  }

  /// The same over the (2 reach + 1)^2 cells around (px, py): 2 reach + 1 ranges, one per row.
  template <class Fn>
  void for_each_range(double px, double py, int reach, Fn&& fn) const {
    const int cx = cell_x(px), cy = cell_y(py);
    const int x0 = cx > reach ? cx - reach : 0, x1 = cx + reach < nx_ ? cx + reach : nx_ - 1;
    const int y0 = cy > reach ? cy - reach : 0, y1 = cy + reach < ny_ ? cy + reach : ny_ - 1;
    for (int row = y0; row <= y1; ++row) {
      const std::size_t b = start_[row * nx_ + x0], e = start_[row * nx_ + x1 + 1];
      if (b < e) fn(b, e);
    }
  }

  /// All neighbours j != i within radius (m) of each particle, sorted; for tests and debugging.
  std::vector<std::vector<std::size_t>> neighbour_lists(const std::vector<double>& x,
                                                        const std::vector<double>& y,
                                                        double radius) const;

  int cell_x(double px) const;
  int cell_y(double py) const;
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell_size() const { return size_; }
  /// Changes every time the points are binned (bin, sort_order, build_sorted): lets a neighbour
  /// list built from these cells tell whether it is still current.
  std::uint64_t stamp() const { return stamp_; }

 private:
  double x_min_, y_min_, size_, inv_size_;
  int nx_, ny_;
  std::uint64_t stamp_ = 0;
  std::vector<std::size_t> start_;  // start_[c] .. start_[c+1]: particles of cell c
  std::vector<std::uint32_t> cell_of_, order_;
  std::vector<std::size_t> next_;
};

/// O(N^2) reference search: all j != i with |x_i - x_j| < radius, sorted. For tests/debugging.
std::vector<std::vector<std::size_t>> brute_force_neighbours(const std::vector<double>& x,
                                                             const std::vector<double>& y,
                                                             double radius);

}  // namespace overtop
