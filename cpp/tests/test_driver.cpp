// The simulation driver (driver/simulation.hpp): derived quantities and the run loop.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "overtop/case/parameters.hpp"
#include "overtop/case/parse.hpp"
#include "overtop/driver/simulation.hpp"

using namespace overtop;

namespace {

// A small still tank: 0.1 m of water, 0.2 m wide, dp = 0.01 (~200 fluid particles).
std::string tank(const std::string& extra = "") {
  return R"(
[case]
name = "driver_tank"
[[fluid.region]]
level = 0.1
x = [0.0, 0.2]
[resolution]
dp = 0.01
[domain]
x = [-0.05, 0.25]
y = [-0.05, 0.2]
[[wall]]
points = [[0.0, 0.15], [0.0, 0.0], [0.2, 0.0], [0.2, 0.15]]
[run]
end_time = 0.02
output_interval = 0.01
threads = 1
)" + extra;
}

/// The number after "0 = " in a registry description ("...; 0 = 0.001 * initial dt").
double documented_factor(const std::string& key) {
  const std::string d = parameter(key).description;
  const auto at = d.find("0 = ");
  REQUIRE(at != std::string::npos);
  return std::strtod(d.c_str() + at + 4, nullptr);
}

}  // namespace

TEST_CASE("driver: the default dt_min is the fraction of the initial dt the registry documents") {
  const Simulation sim(parse_case_text(tank()));
  const Resolved& r = sim.resolved();
  CHECK(r.dt_min == doctest::Approx(documented_factor("numerics.dt_min") * r.dt_initial));
  CHECK(r.dt_min == doctest::Approx(Numerics::kDtMinFraction * r.dt_initial));
}

TEST_CASE("driver: the default series interval is the one the registry documents") {
  const Simulation sim(parse_case_text(tank()));
  const std::string d = parameter("run.series_interval").description;
  const auto at = d.find("run.output_interval / ");
  REQUIRE(at != std::string::npos);
  const double per = std::strtod(d.c_str() + at + 22, nullptr);
  CHECK(sim.resolved().series_interval == doctest::Approx(0.01 / per));
}
