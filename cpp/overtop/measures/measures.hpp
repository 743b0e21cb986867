// What users read from a run: wave gauges, run-up on a slope, overtopping at a crest.
#pragma once

#include <vector>

#include "case/case.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/particles.hpp"

namespace overtop::measures {

/// Free-surface elevation at a vertical line x = x_g: scanning up from the lowest fluid particle
/// near the line, the first height where the kernel-interpolated fluid fraction
/// sum_j (m / rho_j) W(|x - x_j|) falls below 1/2. Spray above the continuous column is ignored.
/// Returns the surface y (m), or NaN where the line is dry.
double surface_at(const Particles& P, KernelType kernel, double h, double mass, double x_g,
                  double dp);

/// Run-up on a plane slope: particles are projected onto the slope line (s along it, n normal
/// to it into the fluid) and binned along s in bins of width dp. A bin is wet when the water in
/// it is at least `film` thick (particle count x dp^2 / bin width). From the still-water
/// shoreline the front advances over wet bins, bridging single dry bins; the tip is the
/// furthest particle in the last wet bin, and R is its elevation on the slope above still water.
struct RunupResult {
  double film_tip;          // R by the film criterion (m above still water)
  double highest_particle;  // R of the highest fluid particle over the slope (m)
};
RunupResult runup(const Particles& P, const RunupSpec& slope, double swl, double dp, double film);

/// Net volume per metre of crest width that crossed x = x_c in +x during a step
/// (m^3/m; +1 particle volume per left-to-right crossing, -1 per return).
double crossing_volume(const Particles& P, double x_c, double particle_volume);

}  // namespace overtop::measures
