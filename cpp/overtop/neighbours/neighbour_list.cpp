#include "neighbours/neighbour_list.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace overtop {

namespace {

// Particles per segment, and the most segments: enough of them for dynamic load balance on a
// few threads, few enough that their look-ahead past their end stays small.
constexpr std::size_t kSegment = 2048, kMaxSegments = 4096;

}  // namespace

void NeighbourList::build(const CellList& cells, const std::vector<double>& x,
                          const std::vector<double>& y, const std::vector<std::int8_t>& kind,
                          double radius, Pairs which, int reach) {
  n_ = x.size();
  if (n_ > kIndex) throw std::length_error("NeighbourList: more than 2^31 - 1 particles");
  radius_ = radius;
  const std::size_t nseg = std::clamp<std::size_t>(n_ / kSegment, 1, kMaxSegments);
  seg_.resize(nseg);
  for (std::size_t s = 0; s < nseg; ++s) {
    seg_[s].first = n_ * s / nseg;
    seg_[s].last = n_ * (s + 1) / nseg;
  }
  x_ref_.resize(n_);
  y_ref_.resize(n_);
  const double r2max = radius * radius;
  const bool all = which == Pairs::All;
  const double* px = x.data();
  const double* py = y.data();
  const std::int8_t* pk = kind.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t s = 0; s < nseg; ++s) {
    Segment& g = seg_[s];
    g.start.resize(g.last - g.first + 1);
    g.span_end = g.last;
    std::size_t count = 0;
    for (std::size_t i = g.first; i < g.last; ++i) {
      x_ref_[i] = px[i], y_ref_[i] = py[i];
      g.start[i - g.first] = static_cast<std::uint32_t>(count);
      const double xi = px[i], yi = py[i];
      const bool fluid_i = pk[i] == 0;
      // Room for every candidate, so the loop below stores without a branch.
      std::size_t candidates = 0;
      cells.for_each_forward_range(i, reach,
                                   [&](std::size_t b, std::size_t e) { candidates += e - b; });
      if (g.index.size() < count + candidates)  // grow by a quarter: memory is the budget here
        g.index.resize(std::max(count + candidates, g.index.size() + g.index.size() / 4));
      std::uint32_t* out = g.index.data();
      const std::size_t first = count;
      const bool any = all | fluid_i;  // else only fluid partners
      cells.for_each_forward_range(i, reach, [&](std::size_t b, std::size_t e) {
        if (any) {
          for (std::size_t j = b; j < e; ++j) {
            const double dx = xi - px[j], dy = yi - py[j];
            out[count] = static_cast<std::uint32_t>(j) | (pk[j] != 0 ? kNotFluid : 0u);
            count += dx * dx + dy * dy < r2max;
          }
        } else {
          for (std::size_t j = b; j < e; ++j) {
            const double dx = xi - px[j], dy = yi - py[j];
            out[count] = static_cast<std::uint32_t>(j);
            count += (dx * dx + dy * dy < r2max) & (pk[j] == 0);
          }
        }
      });
      // Entries come in increasing index order: the last is the furthest ahead.
      if (count > first)
        g.span_end = std::max<std::size_t>(g.span_end, (out[count - 1] & kIndex) + 1);
    }
    g.start[g.last - g.first] = static_cast<std::uint32_t>(count);
    // The kPad entries after the last row (particle 0: any valid index).
    if (g.index.size() < count + kPad) g.index.resize(count + kPad);
    std::fill_n(g.index.data() + count, kPad, 0u);
  }
  // Largest first: a thread's last segment is then a short one, and the threads finish the
  // loop closer together (longest-processing-time order; the entries stand for the work).
  schedule_.resize(nseg);
  std::iota(schedule_.begin(), schedule_.end(), 0u);
  std::stable_sort(schedule_.begin(), schedule_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return seg_[a].start.back() > seg_[b].start.back();
  });
}

std::size_t NeighbourList::pairs() const {
  std::size_t e = 0;
  for (const auto& g : seg_) e += g.start.empty() ? 0 : g.start.back();
  return e;
}

std::size_t NeighbourList::bytes() const {
  std::size_t b = (x_ref_.capacity() + y_ref_.capacity()) * sizeof(double);
  for (const auto& g : seg_) b += (g.start.capacity() + g.index.capacity()) * sizeof(std::uint32_t);
  b += schedule_.capacity() * sizeof(std::uint32_t);
  return b;
}

}  // namespace overtop
