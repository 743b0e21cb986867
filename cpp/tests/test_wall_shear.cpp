// Wall function (boundaries/wall_shear.hpp): the law of the wall it solves, and the force it
// puts on the fluid: the wall's shear stress times its wetted length, whatever the spacing and
// the number of threads.
#include <doctest/doctest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "overtop/boundaries/node_list.hpp"
#include "overtop/boundaries/wall_shear.hpp"
#include "overtop/neighbours/cell_list.hpp"
#include "overtop/particles/particles.hpp"

using namespace overtop;

namespace {

constexpr double kRho0 = 1000.0, kNu = 1e-6;

boundaries::WallShear shear_for(double dp, double roughness) {
  return {KernelType::WendlandC2, 1.2 * std::sqrt(2.0) * dp, dp, kRho0, kNu, roughness, 0, {}, {}};
}

}  // namespace

TEST_CASE("wall function: viscous sublayer and log law (Launder & Spalding 1974)") {
  const auto smooth = shear_for(0.01, 0.0);
  SUBCASE("slow flow close to the wall: tau = rho nu u / y") {
    const double u = 1e-3, y = 1e-3, us = smooth.friction_velocity(u, y);
    CHECK(us * us == doctest::Approx(kNu * u / y));
    CHECK(us * y / kNu < boundaries::WallShear::kSublayerPlus);
  }
  SUBCASE("swash speeds: u/u* = ln(9 y u* / nu) / kappa") {
    for (const double u : {0.5, 1.0, 2.0, 3.0}) {
      const double y = 0.005, us = smooth.friction_velocity(u, y);
      CAPTURE(u);
      CHECK(us * y / kNu > boundaries::WallShear::kSublayerPlus);
      CHECK(u / us == doctest::Approx(std::log(9.0 * y * us / kNu) / 0.41).epsilon(1e-8));
      CHECK(smooth.friction_velocity(-u, y) == doctest::Approx(us));  // by the speed
    }
  }
  SUBCASE("fully rough: u/u* = ln(30 y / k_s) / kappa when k_s >> nu / u*") {
    const auto rough = shear_for(0.01, 0.002);
    const double u = 2.0, y = 0.005, us = rough.friction_velocity(u, y);
    const double y0 = kNu / (9.0 * us) + 0.002 / 30.0;
    CHECK(u / us == doctest::Approx(std::log(y / y0) / 0.41).epsilon(1e-8));
    CHECK(us > smooth.friction_velocity(u, y));  // rough walls drag more
  }
}

TEST_CASE("wall function: the force on a sheet flow is tau times the wetted length") {
  for (const int rows : {6, 1})  // a deep sheet and a film one particle thick
    for (const double dp : {0.01, 0.005}) {
      CAPTURE(dp);
      CAPTURE(rows);
      // a sheet sliding at U over a flat bed, long enough that the wall function takes its
      // particles in several chunks (WallShear::kChunk) at the finer spacing
      const double U = 1.5, length = 1.2;
      const int columns = static_cast<int>(std::lround(length / dp));
      Particles P;
      std::int32_t id = 0;
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c)
          P.push_back((c + 0.5) * dp, (r + 0.5) * dp, static_cast<float>(U), 0.0f,
                      static_cast<float>(kRho0), Kind::Fluid, id++);
      const std::int32_t first_wall = id;
      std::vector<float> gx, gy;
      int first_layer_under_fluid = 0;
      for (int l = 0; l < 3; ++l)
        for (int c = -4; c < columns + 4; ++c) {
          const double x = (c + 0.5) * dp, depth = (l + 0.5) * dp;
          P.push_back(x, -depth, 0.0f, 0.0f, static_cast<float>(kRho0), Kind::Boundary, id++, 0.0f,
                      1.0f);
          gx.push_back(0.0f);
          gy.push_back(static_cast<float>(2.0 * depth));
          if (l == 0 && c >= 2 && c < columns - 2) ++first_layer_under_fluid;
        }
      const double h = 1.2 * std::sqrt(2.0) * dp;
      boundaries::WallShear shear(KernelType::WendlandC2, h, dp, kRho0, kNu, 0.0, first_wall, gx,
                                  gy);
      CellList cells(-0.1, length + 0.2, -0.1, 0.2, 2.0 * h);
      const auto order = cells.bin(P.x, P.y);
      P.permute(std::vector<std::size_t>(order.begin(), order.end()));
      // The same accelerations, to the bit, on 1, 2 and 3 threads (the wall is shared out in
      // chunks whose additions are made in the serial order).
      std::vector<float> ax1, ay1;
      const int default_threads = omp_get_max_threads();
      for (const int threads : {1, 2, 3}) {
        omp_set_num_threads(threads);
        P.ax.assign(P.size(), 0.0f), P.ay.assign(P.size(), 0.0f);
        shear.apply(P, cells);
        if (threads == 1) ax1 = P.ax, ay1 = P.ay;
        CAPTURE(threads);
        CHECK(P.ax == ax1);
        CHECK(P.ay == ay1);
      }
      omp_set_num_threads(default_threads);
      // The same, to the bit, from the list of the fluid near each node (boundaries/node_list).
      boundaries::NodeList nodes(KernelType::WendlandC2, h, first_wall, gx, gy, 2.0 * dp);
      REQUIRE(nodes.update(P, cells));
      P.ax.assign(P.size(), 0.0f), P.ay.assign(P.size(), 0.0f);
      shear.apply(P, cells, 1, &nodes);
      CHECK(P.ax == ax1);
      CHECK(P.ay == ay1);
      double fx = 0.0, fy = 0.0;
      for (std::size_t i = 0; i < P.size(); ++i)
        if (P.is_fluid(i)) fx += kRho0 * dp * dp * P.ax[i], fy += kRho0 * dp * dp * P.ay[i];
      const double us = shear.friction_velocity(U, 0.5 * dp);
      // Away from the sheet's ends every first-layer particle's node is wetted: the force lies
      // between tau on that length and tau on the whole wetted bed (plus a spacing at each end).
      CHECK(fy == doctest::Approx(0.0).epsilon(1e-9));
      CHECK(-fx >= kRho0 * us * us * dp * first_layer_under_fluid * (1.0 - 1e-5));
      CHECK(-fx <= kRho0 * us * us * (length + 2.0 * dp) * (1.0 + 1e-5));
    }
}
