// The interaction pass: for every particle, sum the pair terms over its neighbours
// (a gather: each particle writes only its own derivatives, so threads need no atomics).
#pragma once

#include <string>

#include "case/case.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/particles.hpp"
#include "physics/terms.hpp"

namespace overtop {

struct InteractionStats {
  float max_accel = 0.0f;  // max |a| over fluid particles, m/s2
  float max_visc = 0.0f;   // max |dv.dx| / (r^2 + eta2) over pairs, 1/s (time-step control)
};

/// The pair interaction of a run, with its kernel, viscosity, density diffusion and wall model
/// fixed when it is made. `compute` fills P.ax, P.ay (fluid) and P.drho (fluid and, for dynamic
/// boundaries, wall particles); P.p must already hold the pressures.
class Interaction {
 public:
  using Fn = InteractionStats (*)(Particles&, const CellList&, double, const terms::Constants&);
  Interaction(const Numerics& numerics, double h, const terms::Constants& constants);
  InteractionStats compute(Particles& P, const CellList& cells) const;
  /// A human-readable list of the terms in use (written to the log and the output file).
  const std::string& description() const { return description_; }

 private:
  Fn fn_;
  double h_;
  terms::Constants k_;
  std::string description_;
};

}  // namespace overtop
