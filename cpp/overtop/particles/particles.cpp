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

namespace {

template <class T, class I>
void gather_into(std::vector<T>& a, const std::vector<I>& order, std::vector<T>& scratch) {
  const std::size_t n = order.size();
  scratch.resize(n);
  const T* src = a.data();
  T* dst = scratch.data();
  const I* o = order.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) dst[i] = src[o[i]];
  a.swap(scratch);
}

}  // namespace

void Particles::permute_state(const std::vector<std::uint32_t>& order, PermuteScratch& s) {
  gather_into(x, order, s.d), gather_into(y, order, s.d);
  gather_into(u, order, s.f), gather_into(v, order, s.f), gather_into(rho, order, s.f);
  gather_into(nx, order, s.f), gather_into(ny, order, s.f);
  gather_into(u0, order, s.f), gather_into(v0, order, s.f), gather_into(rho0, order, s.f);
  gather_into(kind, order, s.b);
  gather_into(id, order, s.i);
}

void Particles::compact(const std::vector<char>& keep) {
  for_each_array(*this, [&keep](auto& a) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (keep[i]) a[k++] = a[i];
    a.resize(k);
  });
}

void Particles::shrink_to_fit() {
  for_each_array(*this, [](auto& a) { a.shrink_to_fit(); });
}

void Particles::save_start() { x0 = x, y0 = y, u0 = u, v0 = v, rho0 = rho; }

}  // namespace overtop
