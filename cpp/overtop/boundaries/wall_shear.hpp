// Bed shear stress from a wall function: the friction of a boundary layer thinner than a particle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "boundaries/node_list.hpp"
#include "case/case.hpp"

namespace overtop {

class CellList;
struct Particles;

namespace boundaries {

/// Wall shear stress from the law of the wall (Launder & Spalding 1974, Comput. Methods Appl.
/// Mech. Eng. 3, 269-289), for walls whose boundary layer the particles cannot resolve (a swash
/// film a few spacings thick). For each wall particle of the first layer (its depth behind the
/// surface under 1 dp) the fluid's velocity is interpolated (Shepard) at its ghost node, a
/// distance y = d_b in front of the surface, and the tangential part u_t relative to the wall
/// gives the friction velocity u* from
///   u_t / u* = y u* / nu                     (viscous sublayer, y+ = y u* / nu < 11.06),
///   u_t / u* = ln(y / y0) / kappa,  y0 = nu / (9 u*) + k_s / 30   (smooth to fully rough),
/// with kappa = 0.41 and k_s the equivalent sand roughness (Christoffersen & Jonsson 1985). The
/// shear force tau ds = rho0 u*^2 ds on the wall's length ds (the particle spacing along it) acts
/// against u_t on the fluid particles around the ghost node, shared by their kernel weights: the
/// total force on the fluid is the wall's shear stress times its wetted length, at any spacing
/// (a wall segment is wetted when a fluid particle lies within 1 dp of its node: a film one
/// particle thick is held back as much as a deep flow at the same speed).
class WallShear {
 public:
  static constexpr double kKappa = 0.41, kSublayerPlus = 11.06;

  /// For the wall particles with id first_id + k: offset_x/y the ghost-node offsets (m, as
  /// GhostNodes), spacing ds (m) and roughness k_s (m); only those less than 1 dp deep take part.
  WallShear(KernelType kernel, double h, double dp, double rho0, double nu, double roughness,
            std::int32_t first_id, const std::vector<float>& offset_x,
            const std::vector<float>& offset_y);

  /// Adds the shear accelerations to P.ax, P.ay of the fluid particles (after the pair loop), on
  /// all threads, with the same result on any number of them. The fluid near each node is
  /// taken from `nodes` (built with the same offsets, and covering: NodeList::update) or, if
  /// null, from the `reach` cells around it, with the same result.
  void apply(Particles& P, const CellList& cells, int reach = 1, const NodeList* nodes = nullptr);

  /// u* (m/s) for the tangential speed u_t (m/s) at distance y (m) from the wall.
  double friction_velocity(double u_t, double y) const;

 private:
  template <class Shape>
  static void apply_with(WallShear& s, Particles& P, const CellList& cells, int reach,
                         const NodeList* nodes);

  using Fn = void (*)(WallShear&, Particles&, const CellList&, int, const NodeList*);
  Fn fn_;
  double h_, dp_, rho0_, nu_, roughness_;
  std::int32_t first_id_;
  std::vector<float> offset_x_, offset_y_;  // by id - first_id; 0 for deeper particles
  /// One acceleration (m/s2) that a wall segment's shear adds to fluid particle j.
  struct Push {
    std::uint32_t j;
    float ax, ay;
  };
  /// Per thread, kept between steps: the accelerations of its wall block, and the fluid
  /// particles near one ghost node with their kernel weights W V_j.
  struct Scratch {
    std::vector<Push> pushes;
    NodeSupport near;
    std::vector<double> w;
  };
  std::vector<Scratch> scratch_;
  /// Per chunk of kChunk particle indices, in this evaluation: the thread that took it and its
  /// part [begin, end) of that thread's pushes.
  static constexpr std::size_t kChunk = 1024;
  struct ChunkPushes {
    std::uint32_t thread, begin, end;
  };
  std::vector<ChunkPushes> chunk_pushes_;
};

}  // namespace boundaries
}  // namespace overtop
