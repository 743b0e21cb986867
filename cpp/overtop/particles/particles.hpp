// Particle state as a structure of arrays: positions in double, the rest in float.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace overtop {

/// Particle kinds, as written in the output `type` dataset.
enum class Kind : std::int8_t { Fluid = 0, Boundary = 1, Moving = 2 };

/// Buffers reused by Particles::permute_state, one per element type (no allocation per step).
struct PermuteScratch {
  std::vector<double> d;
  std::vector<float> f;
  std::vector<std::int8_t> b;
  std::vector<std::int32_t> i;
};

struct Particles {
  // State (per particle).
  std::vector<double> x, y;  // m
  std::vector<float> u, v;   // m/s
  std::vector<float> rho;    // kg/m3
  std::vector<float> p;      // Pa (from the equation of state)
  std::vector<std::int8_t> kind;
  std::vector<std::int32_t> id;
  std::vector<float> nx, ny;  // outward wall normal (into the fluid) for boundary particles
  // Time derivatives from the last interaction pass.
  std::vector<float> ax, ay;  // m/s2
  std::vector<float> drho;    // kg/m3/s
  // Start-of-step copies used by the integrators.
  std::vector<double> x0, y0;
  std::vector<float> u0, v0, rho0;

  std::size_t size() const { return x.size(); }
  /// Particles the arrays have room for.
  std::size_t capacity() const { return x.capacity(); }
  bool is_fluid(std::size_t i) const { return kind[i] == static_cast<std::int8_t>(Kind::Fluid); }

  void resize(std::size_t n);
  void push_back(double xi, double yi, float ui, float vi, float rhoi, Kind k, std::int32_t idi,
                 float nxi = 0.0f, float nyi = 0.0f);
  /// Reorders every array by `order` (new index i takes old index order[i]).
  void permute(const std::vector<std::size_t>& order);
  /// Reorders the state (x, y, u, v, rho, kind, id, nx, ny) and the integrators' history
  /// (u0, v0, rho0) by `order`, swapping through `scratch`. The arrays that are recomputed before
  /// they are read, p (equation of state), ax, ay, drho (interactions) and x0, y0 (set by every
  /// integrator at the start of a step), are left in the old order: call this only at the start
  /// of a step, before the derivatives are evaluated.
  void permute_state(const std::vector<std::uint32_t>& order, PermuteScratch& scratch);
  /// Keeps only the particles with keep[i] != 0, preserving order.
  void compact(const std::vector<char>& keep);
  /// Frees the arrays' room beyond their size (left by push_back's growth, or by retirements).
  void shrink_to_fit();
  /// Saves the state at the start of a step.
  void save_start();
};

}  // namespace overtop
