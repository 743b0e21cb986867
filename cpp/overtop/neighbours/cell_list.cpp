#include "neighbours/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace overtop {

CellList::CellList(double x_min, double x_max, double y_min, double y_max, double cell_size,
                   double skin)
    : x_min_(x_min),
      y_min_(y_min),
      size_(cell_size * (1.0 + skin)),
      inv_size_(1.0 / (cell_size * (1.0 + skin))) {
  if (!(cell_size > 0.0) || !(x_max > x_min) || !(y_max > y_min))
    throw std::invalid_argument("CellList: empty grid or non-positive cell size");
  if (!(skin >= 0.0)) throw std::invalid_argument("CellList: negative skin");
  nx_ = std::max(1, static_cast<int>(std::floor((x_max - x_min) * inv_size_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::floor((y_max - y_min) * inv_size_)) + 1);
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  set_order(Order::Rows);
}

void CellList::set_order(Order order) {
  columns_ = order == Order::ShortLines && nx_ > ny_;
  nl_ = columns_ ? nx_ : ny_;
  np_ = columns_ ? ny_ : nx_;
}

int CellList::cell_x(double px) const {
  const int c = static_cast<int>(std::floor((px - x_min_) * inv_size_));
  return std::clamp(c, 0, nx_ - 1);
}

int CellList::cell_y(double py) const {
  const int c = static_cast<int>(std::floor((py - y_min_) * inv_size_));
  return std::clamp(c, 0, ny_ - 1);
}

const std::vector<std::uint32_t>& CellList::bin(const std::vector<double>& x,
                                                const std::vector<double>& y, Order order) {
  set_order(order);
  const std::size_t n = x.size(), ncell = start_.size() - 1;
  ++stamp_;
  cell_of_.resize(n);
  order_.resize(n);
  sorted_cell_.resize(n);
  std::uint32_t* cell = cell_of_.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) cell[i] = static_cast<std::uint32_t>(cell_index(x[i], y[i]));
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) ++start_[cell[i] + 1];
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  // Counting sort, stable: particles keep their relative order inside a cell.
  next_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = next_[cell_of_[i]]++;
    order_[k] = static_cast<std::uint32_t>(i);
    sorted_cell_[k] = cell_of_[i];
  }
  return order_;
}

std::vector<std::size_t> CellList::sort_order(const std::vector<double>& x,
                                              const std::vector<double>& y) {
  const auto& o = bin(x, y);
  return std::vector<std::size_t>(o.begin(), o.end());
}

void CellList::build_sorted(const std::vector<double>& x, const std::vector<double>& y) {
  set_order(Order::Rows);
  ++stamp_;
  sorted_cell_.resize(x.size());
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    sorted_cell_[i] = static_cast<std::uint32_t>(cell_index(x[i], y[i]));
    ++start_[sorted_cell_[i] + 1];
  }
  for (std::size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
}

std::vector<std::vector<std::size_t>> CellList::neighbour_lists(const std::vector<double>& x,
                                                                const std::vector<double>& y,
                                                                double radius) const {
  std::vector<std::vector<std::size_t>> out(x.size());
  const double r2 = radius * radius;
  const int reach = std::max(1, static_cast<int>(std::ceil(radius * inv_size_)));
  for (std::size_t i = 0; i < x.size(); ++i) {
    for_each_forward_range(i, reach, [&](std::size_t b, std::size_t e) {
      for (std::size_t j = b; j < e; ++j) {
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        if (dx * dx + dy * dy < r2) out[i].push_back(j), out[j].push_back(i);
      }
    });
  }
  for (auto& l : out) std::sort(l.begin(), l.end());
  return out;
}

std::vector<std::vector<std::size_t>> brute_force_neighbours(const std::vector<double>& x,
                                                             const std::vector<double>& y,
                                                             double radius) {
  std::vector<std::vector<std::size_t>> out(x.size());
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (j != i && dx * dx + dy * dy < r2) out[i].push_back(j);
    }
  return out;
}

}  // namespace overtop
