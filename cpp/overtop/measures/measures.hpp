// What users read from a run: wave gauges, run-up on a slope, overtopping at a crest.
#pragma once

#include <vector>

#include "case/case.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/particles.hpp"

namespace overtop::measures {

/// Free-surface elevation at a vertical line x = x_g: scanning up from the lowest fluid particle
/// near the line, the kernel-interpolated fraction sum_j (m / rho_j) W(|x - x_j|) over fluid and
/// wall particles first rises above 1/2 (in the water) and then falls below it: that height is
/// the surface. Spray above the continuous column is ignored. NaN where the line is dry.
double surface_at(const Particles& P, KernelType kernel, double h, double mass, double x_g,
                  double dp);

/// The other fluid particles within `radius` (m) of particle i, counted up to `enough` (the
/// count stops there), over the 3x3 cells of `cells` around it (binned at the step's start;
/// radius at most the cell size less the particles' drift since): the run-up's test of a body of
/// water against spray, and the driver's of an isolated particle.
int fluid_neighbours(const Particles& P, const CellList& cells, std::size_t i, double radius,
                     int enough);

/// Run-up on a plane slope: the elevation above still water of the wetted line, i.e. of the slope
/// surface at the furthest point s along the slope that the water reaches. Particles over the
/// slope are those whose projection s on the slope line lies between the still-water shoreline
/// and the slope's end and whose normal distance above it is at most max(4 dp, 4 film).
///  - connected: the furthest such particle with at least `min_neighbours` fluid particles within
///    2 dp, i.e. part of a body of water more than a one-particle chain; isolated droplets,
///    pairs and single-particle filaments do not count (the default run-up);
///  - highest_particle: the furthest such particle, whatever its neighbours;
///  - connected_strict: as `connected` with twice the neighbours (sensitivity);
///  - film_tip: the slope elevation at the end of the continuous film: bins of width dp along
///    s are wet when they hold at least film/dp particles (film thickness x bin width / dp^2),
///    the front advances over wet bins from the shoreline, bridging single dry bins;
///  - linked: the furthest such particle joined to the water at the still-water shoreline by a
///    chain of such particles, each closer than `link` (m) to the next. With `link` the kernel's
///    support, that is the water the model holds together: a particle feels every particle
///    within the support, so a chain of them is one body of water, however thin it has been
///    spread along the bed, and a particle or clump further than the support from all of it is
///    ballistic, i.e. spray. The seeds are the particles within `link` of the shoreline.
struct RunupResult {
  double connected, highest_particle, connected_strict, film_tip, linked;  // m above still water
};
RunupResult runup(const Particles& P, const CellList& cells, const RunupSpec& slope, double swl,
                  double dp, double film, int min_neighbours, double link);

/// Net volume per metre of crest width that crossed x = x_c in +x during a step
/// (m^3/m; +1 particle volume per left-to-right crossing, -1 per return).
double crossing_volume(const Particles& P, double x_c, double particle_volume);

}  // namespace overtop::measures
