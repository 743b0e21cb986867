#include "particles/particles.hpp"

namespace overtop {

namespace {

// Applies fn to every per-particle array, so that resize/permute/compact cannot miss one.
template <class P, class Fn>
void for_each_array(P& s, Fn&& fn) {
  fn(s.x), fn(s.y), fn(s.u), fn(s.v), fn(s.rho), fn(s.p), fn(s.kind), fn(s.id), fn(s.nx), fn(s.ny);
  fn(s.ax), fn(s.ay), fn(s.drho), fn(s.x0), fn(s.y0), fn(s.u0), fn(s.v0), fn(s.rho0);
}

}  // namespace

void Particles::resize(std::size_t n) {
  for_each_array(*this, [n](auto& a) { a.resize(n); });
}

void Particles::push_back(double xi, double yi, float ui, float vi, float rhoi, Kind k,
                          std::int32_t idi, float nxi, float nyi) {
  const std::size_t n = size();
  resize(n + 1);
  x[n] = xi, y[n] = yi, u[n] = ui, v[n] = vi, rho[n] = rhoi, p[n] = 0.0f;
  kind[n] = static_cast<std::int8_t>(k), id[n] = idi, nx[n] = nxi, ny[n] = nyi;
  x0[n] = xi, y0[n] = yi, u0[n] = ui, v0[n] = vi, rho0[n] = rhoi;
}

void Particles::permute(const std::vector<std::size_t>& order) {
  for_each_array(*this, [&order](auto& a) {
    auto old = a;
    for (std::size_t i = 0; i < order.size(); ++i) a[i] = old[order[i]];
  });
}

void Particles::compact(const std::vector<char>& keep) {
  for_each_array(*this, [&keep](auto& a) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (keep[i]) a[k++] = a[i];
    a.resize(k);
  });
}

void Particles::save_start() { x0 = x, y0 = y, u0 = u, v0 = v, rho0 = rho; }

}  // namespace overtop
