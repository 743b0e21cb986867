#include "boundaries/node_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "kernels/kernels.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/particles.hpp"

namespace overtop::boundaries {

NodeList::NodeList(KernelType kernel, double h, std::int32_t first_id, std::vector<float> offset_x,
                   std::vector<float> offset_y, double max_offset)
    : first_id_(first_id),
      offset_x_(std::move(offset_x)),
      offset_y_(std::move(offset_y)),
      max_offset2_(max_offset * max_offset) {
  // The support as the wall models test it: the float kernel's support2.
  support_ = kernels::with_kernel(kernel, h, [h](auto k) {
    return std::sqrt(static_cast<double>(kernels::Kernel<typename decltype(k)::shape>(h).support2));
  });
}

void NodeList::build(const Particles& P, const CellList& cells) {
  const std::size_t n = P.size();
  const double side = cells.cell_size(), side2 = side * side;
  skin_ = side - support_ * (1.0 + 1e-5);
  x_ref_.resize(n), y_ref_.resize(n);
  double extent = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    x_ref_[i] = static_cast<float>(P.x[i]), y_ref_[i] = static_cast<float>(P.y[i]);
    extent = std::max({extent, std::fabs(P.x[i]), std::fabs(P.y[i])});
  }
  // Twice a float's relative rounding at the largest coordinate, for both of a pair.
  rounding_ = 4.0 * extent * std::numeric_limits<float>::epsilon();
  start_.assign(n + 1, 0);
  auto scan = [&](std::size_t b, auto&& visit) {
    const auto k = static_cast<std::size_t>(P.id[b] - first_id_);
    const double ox = offset_x_[k], oy = offset_y_[k];
    if (ox * ox + oy * oy > max_offset2_) return;
    const double xg = P.x[b] + ox, yg = P.y[b] + oy;
    cells.for_each_range(xg, yg, 1, [&](std::size_t first, std::size_t last) {
      for (std::size_t j = first; j < last; ++j) {
        if (!P.is_fluid(j)) continue;
        const double dx = P.x[j] - xg, dy = P.y[j] - yg;
        if (dx * dx + dy * dy < side2) visit(j);
      }
    });
  };
  // Two passes over the wall on all threads: the counts, then the entries in place.
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t b = 0; b < n; ++b) {
    if (P.is_fluid(b)) continue;
    std::uint32_t c = 0;
    scan(b, [&c](std::size_t) { ++c; });
    start_[b + 1] = c;
  }
  for (std::size_t b = 0; b < n; ++b) start_[b + 1] += start_[b];
  index_.resize(start_[n]);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t b = 0; b < n; ++b) {
    if (P.is_fluid(b)) continue;
    std::uint32_t* out = index_.data() + start_[b];
    scan(b, [&out](std::size_t j) { *out++ = static_cast<std::uint32_t>(j); });
  }
  stamp_ = cells.stamp();
  built_ = true;
}

bool NodeList::update(const Particles& P, const CellList& cells) {
  if (!(built_ && stamp_ == cells.stamp() && x_ref_.size() == P.size())) {
    build(P, cells);
    return true;
  }
  double moved2 = 0.0;  // the largest displacement since the build, squared
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = P.x[i] - x_ref_[i], dy = P.y[i] - y_ref_[i];
    moved2 = std::max(moved2, dx * dx + dy * dy);
  }
  return 2.0 * std::sqrt(moved2) + rounding_ < skin_;
}

void NodeSupport::gather(const Particles& P, const NodeList* nodes, const CellList& cells,
                         std::size_t b, double xg, double yg, int reach, double support2) {
  // The candidates: the node's list (fluid only), or the fluid of the cells around the node.
  const std::uint32_t* c = nullptr;
  std::size_t count = 0;
  if (nodes) {
    c = nodes->begin(b);
    count = static_cast<std::size_t>(nodes->end(b) - c);
    j.resize(std::max(j.size(), count));
  } else {
    j.clear();
    cells.for_each_range(xg, yg, reach, [&](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i)
        if (P.is_fluid(i)) j.push_back(static_cast<std::uint32_t>(i));
    });
    c = j.data();
    count = j.size();
  }
  if (dx.size() < count) dx.resize(count), dy.resize(count), r2.resize(count);
  const double* x = P.x.data();
  const double* y = P.y.data();
  double* ddx = dx.data();
  double* ddy = dy.data();
  double* dr2 = r2.data();
#pragma omp simd
  for (std::size_t t = 0; t < count; ++t) {
    const double sx = x[c[t]] - xg, sy = y[c[t]] - yg;
    ddx[t] = sx, ddy[t] = sy, dr2[t] = sx * sx + sy * sy;
  }
  // In place: entry k <= t is written after entry t is read.
  std::uint32_t* out = j.data();
  std::size_t k = 0;
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t index = c[t];
    const double sx = ddx[t], sy = ddy[t], s2 = dr2[t];
    out[k] = index, ddx[k] = sx, ddy[k] = sy, dr2[k] = s2;
    k += s2 < support2 ? 1 : 0;
  }
  size = k;
}

}  // namespace overtop::boundaries
