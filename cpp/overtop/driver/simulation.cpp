#include "driver/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "case/parse.hpp"
#include "common/build_id.hpp"
#include "common/numbers.hpp"
#include "common/process.hpp"
#include "geometry/geometry.hpp"
#include "kernels/kernels.hpp"
#include "measures/free_surface.hpp"
#include "measures/measures.hpp"
#include "output/hdf5_writer.hpp"
#include "output/run_file.hpp"
#include "physics/eos_tait.hpp"
#include "waves/linear.hpp"
#include "waves/solitary.hpp"

namespace overtop {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLimitingSolitary = 0.78;  // H/d above which no solitary wave exists
constexpr std::int8_t kFluid = static_cast<std::int8_t>(Kind::Fluid);
constexpr std::int8_t kMoving = static_cast<std::int8_t>(Kind::Moving);
// Fluid densities outside these bounds (x rho0) mean the run has become unphysical, except for
// an isolated particle (below), which is excluded.
constexpr float kRhoLow = 0.7f, kRhoHigh = 1.3f;
// A body of water: a particle with at least this many other fluid particles within 2 dp (more
// than a one-particle chain: a single-layer film particle has two). The run-up counts only such
// particles; one with fewer is spray.
constexpr int kRunupNeighbours = 3;
// Why a particle was retired (/retired/reason).
enum class Retired : int { LeftDomain = 0, Sink = 1, Isolated = 2 };

/// The face of the piston paddle at rest: the largest x of the moving wall's points.
double paddle_face_x(const std::vector<WallSpec>& walls) {
  double x = -std::numeric_limits<double>::infinity();
  for (const WallSpec& wall : walls)
    if (wall.motion != MotionType::None)
      for (const Vec2& p : wall.points) x = std::max(x, p.x());
  return x;
}

/// Regular and irregular waves: H (Hm0) below Miche's limit at the (peak) period; sets the
/// wavelength.
void check_steepness(const WaveSpec& w, double depth, double gravity, double& wave_length) {
  const double k = waves::wave_number(2.0 * kPi / w.period, depth, gravity);
  wave_length = 2.0 * kPi / k;
  const double limit = waves::miche_limit_height(k, depth);
  if (!(w.height < limit))
    throw CaseError("wave.height", fmt(w.height) + " m is at or above the breaking limit " +
                                       fmt(limit) + " m of a wave of period " + fmt(w.period) +
                                       " s in " + fmt(depth) +
                                       " m of water (Miche 1944: 0.142 L tanh kh)");
}

/// Refuses fluid on the solid side of a wall, before any particle is made: points that a nearer
/// segment let into a wall's particle layers (a thin wall crossing the fluid, a wall walked the
/// wrong way), and polygons that reach through a wall (the fill would cut the fluid off there).
void check_fluid_side(const Case& c, const geometry::FluidPoints& fluid, int layers) {
  const auto where = [](const Vec2& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")"; };
  const auto behind = geometry::fluid_behind_walls(fluid.pos, c.walls, c.dp, layers);
  if (!behind.empty()) {
    const auto& b = behind.front();
    throw CaseError(
        "fluid.region[" + std::to_string(fluid.region[b.point]) + "]",
        std::to_string(behind.size()) + " fluid particle(s) would lie behind wall[" +
            std::to_string(b.wall) + "] (on its solid side, within its boundary layers), e.g. at " +
            where(fluid.pos[b.point]) +
            ": the wall crosses the fluid or is walked the wrong way (fluid on the LEFT when "
            "walking its points)");
  }
  const auto through = geometry::polygon_points_through_walls(c, c.dp, layers);
  if (!through.empty())
    throw CaseError("fluid.region[" + std::to_string(through.front().region) + "].polygon",
                    "the polygon reaches through a wall to its far (solid) side, e.g. at " +
                        where(through.front().point) +
                        ", where no fluid is placed: keep the polygon on the fluid side of the "
                        "walls (the LEFT when walking their points)");
}

}  // namespace

SimulationError::SimulationError(const std::string& cause, double time, long long step,
                                 std::vector<std::int32_t> ids,
                                 std::vector<std::pair<double, double>> where)
    : std::runtime_error([&] {
        std::ostringstream s;
        s << "simulation failed at t = " << time << " s (step " << step << "): " << cause;
        for (std::size_t k = 0; k < ids.size() && k < 5; ++k)
          s << (k ? ", " : "; particles ") << "id " << ids[k] << " at (" << where[k].first << ", "
            << where[k].second << ")";
        if (ids.size() > 5) s << " and " << ids.size() - 5 << " more";
        return s.str();
      }()),
      cause_(cause),
      time_(time),
      step_(step),
      ids_(std::move(ids)),
      where_(std::move(where)) {}

Simulation::Simulation(Case c) : case_(std::move(c)) {
  if (case_.run.threads > 0) omp_set_num_threads(case_.run.threads);
  build_scene();
}

Simulation::~Simulation() = default;

void Simulation::build_scene() {
  const Case& c = case_;
  const Numerics& nm = c.numerics;
  const double dp = c.dp;
  res_.h = nm.coefh * std::sqrt(2.0) * dp;
  res_.support = kernels::support_factor(nm.kernel) * res_.h;
  res_.mass = c.rho0 * dp * dp;
  res_.particle_volume = dp * dp;
  res_.swl = kNaN;
  for (const auto& r : c.fluid)
    if (r.kind == FluidRegionSpec::Kind::Level) {
      res_.swl = r.level;
      break;
    }

  // The incoming wave.
  std::function<double(double)> surface_offset = [](double) { return 0.0; };
  std::unique_ptr<waves::SolitaryProfile> initial_wave;
  const WaveSpec& w = c.wave;
  if (w.type != WaveSpec::Type::None) {
    if (std::isnan(res_.swl))
      throw CaseError("wave", "a wave needs a fluid region given by a still-water level");
    const double x_ref =
        w.method == WaveSpec::Method::InitialCondition ? w.crest_x : paddle_face_x(c.walls);
    double d = w.depth;
    if (!(d > 0.0)) {
      d = res_.swl - geometry::bed_elevation(c.walls, x_ref, res_.swl);
      if (!std::isfinite(d) || d <= 0.0)
        throw CaseError("wave.depth", "no bed found below the still-water level at x = " +
                                          fmt(x_ref) + " m; give wave.depth");
    }
    res_.wave_depth = d;
    if (w.type == WaveSpec::Type::Solitary && w.height / d >= kLimitingSolitary)
      throw CaseError("wave.height", "H/d = " + fmt(w.height / d) +
                                         " is at or above the limiting solitary-wave height " +
                                         fmt(kLimitingSolitary));
    if (w.type != WaveSpec::Type::Solitary) check_steepness(w, d, c.gravity, res_.wave_length);
    if (w.method == WaveSpec::Method::InitialCondition) {
      initial_wave = waves::make_solitary(w.height, d, c.gravity, w.theory);
      const double half = initial_wave->half_length(0.05);
      for (const auto& r : c.fluid)
        if (r.kind == FluidRegionSpec::Kind::Level && w.crest_x - half < r.x_min)
          throw CaseError("wave.crest_x",
                          "the wave (5 % half-length " + fmt(half) +
                              " m) does not fit: the fluid starts at x = " + fmt(r.x_min) +
                              " m, so crest_x must be at least " + fmt(r.x_min + half));
      const waves::SolitaryProfile* wave = initial_wave.get();
      const double xc = w.crest_x;
      surface_offset = [wave, xc](double x) { return wave->eta(x - xc); };
    } else {
      paddle_ = waves::make_paddle(w, d, c.gravity);
      harmonic_ = dynamic_cast<waves::HarmonicPaddle*>(paddle_.get());
      if (w.absorption == WaveSpec::Absorption::Active && harmonic_ == nullptr)
        throw CaseError("wave.absorption",
                        "\"active\" is for regular and irregular piston waves only");
    }
  }
  for (const DampingSpec& z : c.damping) damping_.emplace_back(z);

  // Fluid on the lattice, and the reference height for the sound speed.
  const auto fluid = geometry::fill_fluid(c, dp, surface_offset);
  if (fluid.pos.empty())
    throw CaseError("fluid.region", "no fluid particle fits inside the regions and walls");
  double y_low = std::numeric_limits<double>::infinity(), y_top = -y_low;
  for (std::size_t k = 0; k < fluid.pos.size(); ++k) {
    y_low = std::min(y_low, fluid.pos[k].y());
    y_top = std::max(y_top, fluid.surface[k]);
  }
  res_.H_ref = y_top - (y_low - 0.5 * dp);
  res_.c0 = nm.c0 > 0.0 ? nm.c0 : nm.coefsound * std::sqrt(c.gravity * res_.H_ref);
  const TaitEOS eos{c.rho0, res_.c0, nm.gamma};
  res_.B = eos.B();

  // Fluid particles: hydrostatic density; the wave's velocity field, and its pressure beyond
  // the hydrostatic, where one is initialised.
  std::vector<waves::Kinematics> wave_state(initial_wave ? fluid.pos.size() : 0);
  const auto n_wave = static_cast<std::ptrdiff_t>(wave_state.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t k = 0; k < n_wave; ++k) {
    const Vec2& p = fluid.pos[static_cast<std::size_t>(k)];
    wave_state[static_cast<std::size_t>(k)] =
        initial_wave->kinematics(p.x() - w.crest_x, p.y() - (res_.swl - res_.wave_depth));
  }
  std::int32_t next_id = 0;
  for (std::size_t k = 0; k < fluid.pos.size(); ++k) {
    const Vec2& p = fluid.pos[k];
    double pressure = c.rho0 * c.gravity * (fluid.surface[k] - p.y());
    float u = 0.0f, v = 0.0f;
    if (initial_wave) {
      u = static_cast<float>(wave_state[k].u);
      v = static_cast<float>(wave_state[k].w);
      pressure += c.rho0 * wave_state[k].p_excess;
    }
    P_.push_back(p.x(), p.y(), u, v, static_cast<float>(eos.density(pressure)), Kind::Fluid,
                 next_id++);
  }

  // Wall particles along the true geometry; no fluid behind them.
  const int layers = nm.boundary == BoundaryType::MonaghanKos ? 1 : nm.boundary_layers;
  check_fluid_side(c, fluid, layers);
  const auto walls = geometry::lay_walls(c.walls, dp, layers);
  rest_x_.assign(fluid.pos.size() + walls.pos.size(), 0.0);
  // Ghost nodes mirrored across the wall's surface: the modified DBC's densities, the wall
  // function's velocities.
  std::vector<float> gx(walls.pos.size()), gy(walls.pos.size());
  for (std::size_t k = 0; k < walls.pos.size(); ++k) {
    gx[k] = static_cast<float>(2.0 * walls.depth[k] * walls.normal[k].x());
    gy[k] = static_cast<float>(2.0 * walls.depth[k] * walls.normal[k].y());
  }
  if (nm.wall_friction == WallFrictionType::LogLaw)
    wall_shear_ = std::make_unique<boundaries::WallShear>(nm.kernel, res_.h, dp, c.rho0, c.nu,
                                                          nm.wall_roughness, next_id, gx, gy);
  if (nm.boundary == BoundaryType::MDBC)
    ghost_nodes_ = std::make_unique<boundaries::GhostNodes>(nm.kernel, res_.h, res_.mass, c.rho0,
                                                            next_id, gx, gy);
  // The fluid near the nodes: every layer's for the ghost nodes, the first layer's (nodes
  // under 2 dp from their particle) for the wall function alone.
  if (wall_shear_ || ghost_nodes_)
    nodes_ = std::make_unique<boundaries::NodeList>(
        nm.kernel, res_.h, next_id, std::move(gx), std::move(gy),
        ghost_nodes_ ? std::numeric_limits<double>::infinity() : 2.0 * dp);
  for (std::size_t k = 0; k < walls.pos.size(); ++k) {
    const bool moving = c.walls[walls.wall[k]].motion != MotionType::None;
    rest_x_[next_id] = walls.pos[k].x();
    P_.push_back(walls.pos[k].x(), walls.pos[k].y(), 0.0f, 0.0f, static_cast<float>(c.rho0),
                 moving ? Kind::Moving : Kind::Boundary, next_id++,
                 static_cast<float>(walls.normal[k].x()), static_cast<float>(walls.normal[k].y()));
  }
  if (paddle_) {
    double x_front = -std::numeric_limits<double>::infinity(), x_rear = -x_front;
    for (std::size_t i = 0; i < P_.size(); ++i)
      if (P_.kind[i] == kMoving)
        x_front = std::max(x_front, P_.x[i]), x_rear = std::min(x_rear, P_.x[i]);
    const auto [X_min, X_max] = paddle_->excursion(c.run.end_time);
    res_.paddle_stroke = X_max - X_min;
    // The stroke must fit in front of the paddle: before the domain's end and before any fixed
    // wall standing in the water column (beds below it do not count).
    double x_block = c.x_max;
    const double y_bed = res_.swl - res_.wave_depth;
    for (std::size_t i = 0; i < P_.size(); ++i)
      if (P_.kind[i] == static_cast<std::int8_t>(Kind::Boundary) && P_.x[i] > x_front &&
          P_.y[i] > y_bed + dp && P_.y[i] < res_.swl)
        x_block = std::min(x_block, P_.x[i] - 2.0 * dp);
    if (x_front + X_max > x_block)
      throw CaseError("wave.height", "the paddle stroke " + fmt(X_max) +
                                         " m does not fit in front of the paddle (free length " +
                                         fmt(x_block - x_front) + " m)");
    // Behind it: the paddle stays in the domain, and a bed runs under its face at its rearmost.
    if (x_rear + X_min < c.x_min)
      throw CaseError("wave.height", "the paddle's backward stroke " + fmt(-X_min) +
                                         " m takes it out of the domain (x_min = " + fmt(c.x_min) +
                                         " m)");
    double x_bed_start = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < P_.size(); ++i)
      if (P_.kind[i] == static_cast<std::int8_t>(Kind::Boundary) && P_.y[i] < y_bed)
        x_bed_start = std::min(x_bed_start, P_.x[i]);
    if (x_bed_start > x_front + X_min)
      throw CaseError("wave.height", "the paddle's backward stroke " + fmt(-X_min) +
                                         " m takes its face off the bed (the bed's particles "
                                         "start at x = " +
                                         fmt(x_bed_start) +
                                         " m): extend the bed behind the paddle");
    paddle_face0_ = paddle_face_x(c.walls);
    paddle_room_front_ = x_block - x_front;
    paddle_room_back_ = std::max(c.x_min - x_rear, x_bed_start - x_front);
  }

  // Neighbour grid over the domain with a margin; brute force is one cell holding everything.
  const double margin = 2.0 * res_.support;
  const double cell = nm.neighbour_search == NeighbourSearchType::BruteForce
                          ? 2.0 * std::max(c.x_max - c.x_min, c.y_max - c.y_min) + 4.0 * margin
                          : res_.support;
  cells_ = std::make_unique<CellList>(c.x_min - margin, c.x_max + margin, c.y_min - margin,
                                      c.y_max + margin, cell);

  // Wall particles start with the hydrostatic pressure of the water next to them.
  sort_and_bin();
  const float support2 = static_cast<float>(res_.support * res_.support);
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (P_.is_fluid(i)) continue;
    double pmax = 0.0;
    cells_->for_each_range(P_.x[i], P_.y[i], [&](std::size_t b, std::size_t e) {
      for (std::size_t j = b; j < e; ++j) {
        const double dx = P_.x[i] - P_.x[j], dy = P_.y[i] - P_.y[j];
        if (!P_.is_fluid(j) || dx * dx + dy * dy >= support2) continue;
        const double pj = eos.pressure(P_.rho[j]) + c.rho0 * c.gravity * (P_.y[j] - P_.y[i]);
        pmax = std::max(pmax, pj);
      }
    });
    P_.rho[i] = P_.rho0[i] = static_cast<float>(eos.density(pmax));
  }

  res_.dt_initial = nm.dt_fixed > 0.0 ? nm.dt_fixed : nm.cfl * res_.h / res_.c0;
  res_.dt_min = nm.dt_min > 0.0 ? nm.dt_min : Numerics::kDtMinFraction * res_.dt_initial;
  res_.series_interval = c.run.series_interval > 0.0
                             ? c.run.series_interval
                             : c.run.output_interval / RunSpec::kSeriesPerOutput;
  res_.film = c.runup.film_thickness > 0.0 ? c.runup.film_thickness : dp;

  terms::Constants k{};
  k.m = static_cast<float>(res_.mass);
  k.h = static_cast<float>(res_.h);
  k.c0 = static_cast<float>(res_.c0);
  k.eta2 = static_cast<float>(0.01 * res_.h * res_.h);
  k.alpha = static_cast<float>(nm.alpha);
  k.nu = static_cast<float>(c.nu);
  k.dd = static_cast<float>(nm.delta * res_.h * res_.c0);
  k.rho_hyd = static_cast<float>(c.rho0 * c.gravity / (res_.c0 * res_.c0));
  k.mk_A = static_cast<float>(0.01 * res_.c0 * res_.c0 / res_.h);
  k.mk_2h = static_cast<float>(2.0 * res_.h);
  k.mk_db = static_cast<float>(dp);
  k.gravity = static_cast<float>(c.gravity);
  k.sps_smag = static_cast<float>((nm.sps_cs * dp) * (nm.sps_cs * dp));
  k.sps_blin = static_cast<float>(2.0 / 3.0 * nm.sps_ci * dp * dp);
  interaction_ = std::make_unique<Interaction>(nm, res_.h, k);
  if (nm.shifting == ShiftingType::Fickian)
    shifting_ = std::make_unique<Shifting>(nm, res_.h, dp, res_.mass);
  integrator_ = make_integrator(nm, c.rho0);
  define_series();
  move_walls(P_, 0.0);

  // Active absorption: the gauge one kernel support in front of the face (the nearest line
  // whose kernel the paddle does not cut), the target surface evaluated there, and the gauge's
  // reading of the still water (its offset from the still-water level, taken off every reading).
  if (harmonic_ && w.absorption == WaveSpec::Absorption::Active) {
    absorb_gap_ = res_.support;
    harmonic_->aim_target(absorb_gap_, res_.wave_depth, c.gravity);
    absorber_ = std::make_unique<waves::ActiveAbsorption>(
        res_.wave_depth, c.gravity,
        waves::ActiveAbsorption::kDriftPeriods * harmonic_->peak_period());
    absorb_eta0_ =
        measures::surface_at(P_, nm.kernel, res_.h, res_.mass, paddle_face0_ + absorb_gap_, dp) -
        res_.swl;
    if (!std::isfinite(absorb_eta0_))
      throw CaseError("wave.absorption", "no water surface at the absorption gauge, x = " +
                                             fmt(paddle_face0_ + absorb_gap_) +
                                             " m, in front of the paddle");
  }
}

std::string Simulation::physics_description() const {
  std::string d = interaction_->description();
  d += "; equation of state Tait (Monaghan 1994), gamma " + fmt(case_.numerics.gamma);
  d += "; integrator " + std::string(integrator_->name());
  d += case_.numerics.dt_fixed > 0.0 ? "; fixed dt" : "; variable dt (Monaghan & Kos 1999)";
  if (wall_shear_)
    d += "; wall shear: law of the wall (Launder & Spalding 1974), k_s " +
         fmt(case_.numerics.wall_roughness) + " m";
  if (shifting_)
    d += "; shifting Fickian (Lind et al. 2012), A " + fmt(case_.numerics.shift_coefficient) +
         ", free surface below div r " + fmt(case_.numerics.shift_surface) +
         (case_.numerics.shift_near_surface == ShiftSurfaceType::Tangential
              ? ", tangential on and near it (Sun et al. 2017)"
              : ", scaled by div r near it") +
         (case_.numerics.shift_wall_contact == ShiftWallContactType::AlongWall
              ? ", along the wall where it touches one"
              : "");
  if (paddle_) d += "; " + paddle_->description();
  if (absorber_)
    d += "; active absorption at the paddle (Schaffer & Klopman 2000, shallow-water gain sqrt(g/d) "
         "= " +
         fmt(absorber_->gain()) + " 1/s), gauge " + fmt(absorb_gap_) +
         " m in front of the face, drift control tau = " + fmt(absorber_->drift_time()) + " s";
  for (const waves::DampingZone& zone : damping_) d += "; " + zone.description();
  return d;
}

void Simulation::sort_and_bin(bool always) {
  // While the interaction's neighbour list still covers the next step, the binning (and so the
  // particle order) is kept: the sort and the list are redone every few steps (a Verlet list).
  if (!always && interaction_ && !interaction_->wants_binning(P_, *cells_)) return;
  // Memory is part of the budget: no more than a quarter of spare room in the particle arrays.
  if (P_.capacity() > P_.size() + P_.size() / 4) P_.shrink_to_fit(), permute_scratch_ = {};
  // Counting sort by cell, cells numbered along the domain's shorter side (a neighbour-list
  // segment then looks ahead less far); the bin's cell ranges describe the reordered particles.
  P_.permute_state(cells_->bin(P_.x, P_.y, CellList::Order::ShortLines), permute_scratch_);
}

void Simulation::equation_of_state() {
  // TaitEOS::pressure, B ((rho/rho0)^gamma - 1), evaluated as B ((1 + d)^gamma - 1) with
  // d = (rho - rho0)/rho0 (rho - rho0 is exact in float): for an integer gamma (7, the usual) by
  // Horner's rule over the binomial coefficients, which needs no pow and loses nothing to the
  // cancellation near rho0 that pow(.) - 1 suffers (~1e-5 of the pressure at 1 m depth);
  // otherwise as expm1(gamma log1p(d)).
  constexpr int kMaxBinomialGamma = 16;
  const TaitEOS eos{case_.rho0, res_.c0, case_.numerics.gamma};
  const double gamma = case_.numerics.gamma;
  const auto g = static_cast<int>(std::lround(gamma));
  const bool integral = std::fabs(gamma - g) < 1e-12 && g >= 1 && g <= kMaxBinomialGamma;
  float binomial[kMaxBinomialGamma + 1] = {};  // C(g, k)
  binomial[0] = 1.0f;
  for (int k = 1; integral && k <= g; ++k)
    binomial[k] = binomial[k - 1] * static_cast<float>(g - k + 1) / static_cast<float>(k);
  const auto B = static_cast<float>(eos.B()), rho0 = static_cast<float>(case_.rho0);
  const auto gf = static_cast<float>(gamma);
  const float* rho = P_.rho.data();
  float* p = P_.p.data();
  float rho_max = 0.0f;
  const std::size_t n = P_.size();
#pragma omp parallel for schedule(static) reduction(max : rho_max)
  for (std::size_t i = 0; i < n; ++i) {
    const float d = (rho[i] - rho0) / rho0;
    float e;  // (1 + d)^gamma - 1
    if (integral) {
      e = 1.0f;
      for (int k = g - 1; k >= 1; --k) e = e * d + binomial[k];
      e *= d;
    } else {
      e = std::expm1(gf * std::log1p(d));
    }
    p[i] = B * e;
    rho_max = std::max(rho_max, rho[i]);
  }
  c_max_ = eos.sound_speed(rho_max);
}

InteractionStats Simulation::evaluate(bool shift_sums) {
  const int reach = interaction_->cell_reach();
  // The wall models' candidates: the list of the fluid near each node while it covers, else
  // the cells around it (the same sums either way).
  const boundaries::NodeList* nodes =
      nodes_ && nodes_->update(P_, *cells_) ? nodes_.get() : nullptr;
  if (ghost_nodes_) ghost_nodes_->apply(P_, *cells_, reach, nodes);
  equation_of_state();
  const InteractionStats stats = interaction_->compute(P_, *cells_, shift_sums);
  if (wall_shear_) wall_shear_->apply(P_, *cells_, reach, nodes);
  return stats;
}

double Simulation::paddle_displacement(double t) const {
  const double X = paddle_->x(t);
  return absorber_ ? X + absorb_x0_ + absorb_u_ * (t - absorb_t0_) : X;
}

double Simulation::absorb_measure() {
  // e = eta_face - eta_target at the step's start; the correction velocity is held over the
  // step, so every sub-step of the integrator sees the same straight-line wall motion.
  const double x_g = paddle_face0_ + paddle_displacement(t_) + absorb_gap_;
  const double eta =
      measures::surface_at(P_, case_.numerics.kernel, res_.h, res_.mass, x_g, case_.dp) - res_.swl -
      absorb_eta0_;
  // No continuous water on the gauge line (a splash, a dry face): no wave correction this step,
  // the drift control only.
  const double e = std::isfinite(eta) ? eta - harmonic_->eta_target(t_) : absorber_->slow_error();
  absorb_u_ = absorber_->velocity(e);
  absorb_x0_ = absorber_->x();
  absorb_t0_ = t_;
  return e;
}

void Simulation::move_walls(Particles& P, double t) const {
  if (!paddle_) return;
  const double X = paddle_displacement(t);
  const auto U = static_cast<float>(paddle_->u(t) + (absorber_ ? absorb_u_ : 0.0));
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == kMoving) {
      P.x[i] = rest_x_[P.id[i]] + X;
      P.u[i] = U;
    }
}

void Simulation::step() {
  sort_and_bin();
  last_stats_ = evaluate(shifting_ != nullptr);
  const Numerics& nm = case_.numerics;
  // The viscous limit with the laminar viscosity and, with SPS, the largest eddy viscosity.
  const double nu =
      nm.viscosity == ViscosityType::Artificial ? 0.0 : case_.nu + last_stats_.max_nu_t;
  dt_ = nm.dt_fixed > 0.0 ? nm.dt_fixed : time_step(last_stats_, res_.h, c_max_, nm.cfl, nu);
  if (!(dt_ >= res_.dt_min))
    throw SimulationError("time step " + fmt(dt_) + " s fell below its guard " + fmt(res_.dt_min) +
                              " s (numerics.dt_min)",
                          t_, step_, {}, {});
  const double absorb_error = absorber_ ? absorb_measure() : 0.0;
  if (shifting_)
    shifting_->compute(P_, *cells_, interaction_->cell_reach(), interaction_->shift(), dt_);
  integrator_->advance(
      P_, t_, dt_, [this] { return evaluate(false); },
      [this](Particles& P, double t) { move_walls(P, t); });
  if (shifting_) shifting_->apply(P_);
  for (const waves::DampingZone& zone : damping_) zone.apply(P_, dt_);
  t_ += dt_;
  ++step_;
  if (absorber_) {
    absorber_->advance(absorb_error, dt_);
    absorb_x0_ = absorber_->x(), absorb_t0_ = t_;  // the same X(t_) as the last sub-step's
    const double X = paddle_displacement(t_);
    if (X > paddle_room_front_ || X < paddle_room_back_)
      throw SimulationError(
          "wave.absorption: the corrected paddle displacement " + fmt(X) + " m (signal " +
              fmt(paddle_->x(t_)) + " m, correction " + fmt(absorber_->x()) +
              " m) leaves the room the paddle has, [" + fmt(paddle_room_back_) + ", " +
              fmt(paddle_room_front_) +
              "] m from rest: give it more room behind and in front, or lower the reflection",
          t_, step_, {}, {});
  }
  if (case_.overtopping.enabled)
    overtopped_ += measures::crossing_volume(P_, case_.overtopping.x, res_.particle_volume);
  retire_and_check();
}

void Simulation::retire_and_check() {
  const Case& c = case_;
  const float lo = kRhoLow * static_cast<float>(c.rho0), hi = kRhoHigh * static_cast<float>(c.rho0);
  // The tests of a fluid particle, shared by the two passes below.
  auto finite = [&](std::size_t i) {
    return std::isfinite(P_.x[i]) && std::isfinite(P_.y[i]) && std::isfinite(P_.u[i]) &&
           std::isfinite(P_.v[i]) && std::isfinite(P_.rho[i]);
  };
  auto out_of_bounds = [&](std::size_t i) { return P_.rho[i] < lo || P_.rho[i] > hi; };
  auto left_domain = [&](std::size_t i) {
    return P_.x[i] < c.x_min || P_.x[i] > c.x_max || P_.y[i] < c.y_min || P_.y[i] > c.y_max;
  };
  // The overtopping sink: below the sink level behind the control section, or in the half
  // spacing in front of it where a film running down a face at the section clings (NaN level:
  // never). Water there has overtopped: one that had slipped back across the section into that
  // skin is counted over again.
  auto below_sink = [&](std::size_t i) {
    return c.overtopping.enabled && P_.y[i] < c.overtopping.sink_below &&
           P_.x[i] >= c.overtopping.x - 0.5 * c.dp;
  };
  // Most steps retire nothing and find nothing wrong. A pass on all threads looks for a fluid
  // particle that the loop below would act on (or might: the sink's test without the isolated
  // particles' exception); only then does the loop run, serially, so that the retired lists and
  // the sink's volume keep the particles' order.
  const std::size_t n = P_.size();
  int flagged = 0;
#pragma omp parallel for schedule(static) reduction(max : flagged)
  for (std::size_t i = 0; i < n; ++i) {
    const bool act =
        P_.kind[i] == kFluid && (!finite(i) || out_of_bounds(i) || left_domain(i) || below_sink(i));
    flagged = std::max(flagged, static_cast<int>(act));
  }
  if (flagged == 0) return;

  std::vector<std::int32_t> bad_ids;
  std::vector<std::pair<double, double>> bad_at;
  std::string cause;
  std::vector<char> keep(P_.size(), 1);
  bool any_retired = false;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (P_.kind[i] != kFluid) continue;
    const bool sound = finite(i), beyond = sound && out_of_bounds(i);
    // An isolated particle out of the density bounds is excluded (and listed): a droplet's
    // density in weakly compressible SPH is no sample of a pressure field, and a lone particle
    // pinned against a wall can be driven out of the bounds while the flow is sound. One in a
    // body of water out of the bounds, or any non-finite state, ends the run.
    const bool excluded = beyond && measures::fluid_neighbours(P_, *cells_, i, 2.0 * c.dp,
                                                               kRunupNeighbours) < kRunupNeighbours;
    if (!sound || (beyond && !excluded)) {
      if (cause.empty())
        cause = !sound ? "non-finite position, velocity or density"
                       : "fluid density out of bounds [" + fmt(lo) + ", " + fmt(hi) + "] kg/m3";
      bad_ids.push_back(P_.id[i]);
      bad_at.emplace_back(P_.x[i], P_.y[i]);
      continue;
    }
    const bool left = left_domain(i), in_sink = !excluded && below_sink(i);
    if (in_sink && P_.x[i] < c.overtopping.x) overtopped_ += res_.particle_volume;
    if (left || in_sink || excluded) {
      keep[i] = 0;
      any_retired = true;
      const Retired why =
          excluded ? Retired::Isolated : (left ? Retired::LeftDomain : Retired::Sink);
      n_excluded_ += excluded;
      retired_id_.push_back(P_.id[i]);
      retired_time_.push_back(t_);
      retired_x_.push_back(P_.x[i]);
      retired_y_.push_back(P_.y[i]);
      retired_u_.push_back(P_.u[i]);
      retired_v_.push_back(P_.v[i]);
      retired_reason_.push_back(static_cast<double>(why));
    }
  }
  if (!bad_ids.empty()) throw SimulationError(cause, t_, step_, bad_ids, bad_at);
  if (any_retired) {
    P_.compact(keep);
    // The cells describe the particles as they were: bin the ones left, so that the measures
    // and the snapshot of this step search the right ranges. (The next step bins again, as
    // its list no longer fits the particle count; a counting sort of sorted particles keeps
    // their order, so the run is the same as without this binning.)
    sort_and_bin(true);
  }
}

void Simulation::define_series() {
  auto col = [&](const std::string& name, const std::string& unit, const std::string& desc,
                 int width = 1) {
    series_.names.push_back(name);
    series_.units.push_back(unit);
    series_.descriptions.push_back(desc);
    series_.widths.push_back(width);
  };
  col("time", "s", "simulated time");
  col("dt", "s", "time step");
  col("kinetic_energy", "J/m", "sum of m |v|^2 / 2 over fluid particles");
  col("potential_energy", "J/m", "sum of m g y over fluid particles");
  col("fluid_mass", "kg/m", "mass of the fluid particles still in the domain");
  col("n_fluid", "1", "fluid particles in the domain");
  col("n_retired", "1",
      "fluid particles that left the domain or fell into the overtopping sink (listed in "
      "/retired)");
  if (!case_.gauges.empty())
    col("gauge_eta", "m", "free-surface elevation above still water at measure.gauges (NaN: dry)",
        static_cast<int>(case_.gauges.size()));
  if (case_.runup.enabled) {
    col("runup", "m",
        "run-up above still water: highest fluid particle over the slope with at least " +
            std::to_string(kRunupNeighbours) + " fluid neighbours within 2 dp");
    col("runup_highest_particle", "m", "highest fluid particle over the slope, above still water");
    col("runup_strict", "m",
        "as runup with twice the neighbours (" + std::to_string(2 * kRunupNeighbours) + ")");
    col("runup_film_tip", "m",
        "end of the continuous film (>= measure.runup.film_thickness) on the slope, above still "
        "water");
    col("runup_linked", "m",
        "furthest fluid particle over the slope joined to the water at the still-water shoreline "
        "by particles each within the kernel support of the next, above still water");
  }
  if (case_.overtopping.enabled) {
    col("overtopping_volume", "m3/m",
        "net volume per metre of crest that crossed measure.overtopping.x");
    col("overtopping_discharge", "m3/s/m", "overtopping discharge since the previous sample");
  }
  if (paddle_) col("paddle_x", "m", "piston displacement from rest");
}

bool Simulation::receded() const {
  // Below the fraction f of a peak at least a few spacings high (the still shoreline's jitter
  // does not count), with no water crossing the overtopping section, and both for at least as
  // long as a ballistic front, decelerated by gravity along the slope only, needs to fall back
  // that far: sqrt(2 (1 - f) R / g) / sin(beta). A shorter drop is the measure flickering (a
  // clump of the swash tongue coming off, a sheet over a crest too thin to count as the front
  // while it still overtops), not the down-rush.
  const double f = case_.runup.stop_when_receded;
  if (!(f > 0.0) || !(runup_peak_ > 3.0 * case_.dp) || !(runup_now_ < f * runup_peak_))
    return false;
  const Vec2 s = case_.runup.slope_end - case_.runup.slope_start;
  const double sin_beta = std::fabs(s.y()) / s.norm();
  return t_ - t_active_ >= std::sqrt(2.0 * (1.0 - f) * runup_peak_ / case_.gravity) / sin_beta;
}

void Simulation::track_front(double t, double runup, double linked, bool crossed) {
  if (const double front = std::max(runup, linked); std::isfinite(front)) runup_now_ = front;
  runup_peak_ = std::max(runup_peak_, runup_now_);
  if (runup_now_ >= case_.runup.stop_when_receded * runup_peak_ || crossed) t_active_ = t;
}

void Simulation::record_series() {
  std::vector<double> row;
  double ek = 0, ep = 0, mass = 0;
  std::size_t nf = 0;
  for (std::size_t i = 0; i < P_.size(); ++i) {
    if (!P_.is_fluid(i)) continue;
    ek += 0.5 * res_.mass * (P_.u[i] * P_.u[i] + P_.v[i] * P_.v[i]);
    ep += res_.mass * case_.gravity * P_.y[i];
    mass += res_.mass;
    ++nf;
  }
  row = {t_, dt_, ek, ep, mass, static_cast<double>(nf), static_cast<double>(retired_id_.size())};
  for (double xg : case_.gauges)
    row.push_back(measures::surface_at(P_, case_.numerics.kernel, res_.h, res_.mass, xg, case_.dp) -
                  (std::isnan(res_.swl) ? 0.0 : res_.swl));
  if (case_.runup.enabled) {
    const auto r = measures::runup(P_, *cells_, case_.runup, res_.swl, case_.dp, res_.film,
                                   kRunupNeighbours, res_.support);
    row.insert(row.end(),
               {r.connected, r.highest_particle, r.connected_strict, r.film_tip, r.linked});
    track_front(t_, r.connected, r.linked,
                case_.overtopping.enabled && overtopped_ != overtopped_at_last_sample_);
  }
  if (case_.overtopping.enabled) {
    row.push_back(overtopped_);
    const double span = t_ - t_last_sample_;
    row.push_back(span > 0.0 ? (overtopped_ - overtopped_at_last_sample_) / span : 0.0);
    overtopped_at_last_sample_ = overtopped_;
  }
  if (paddle_) row.push_back(paddle_displacement(t_));
  t_last_sample_ = t_;
  series_.rows.push_back(std::move(row));
}

void Simulation::write_retired(Hdf5Writer& out) {
  const std::vector<double> ids(retired_id_.begin(), retired_id_.end());
  out.write_array("/retired/id", ids, "1");
  out.write_array("/retired/time", retired_time_, "s");
  out.write_array("/retired/x", retired_x_, "m");
  out.write_array("/retired/y", retired_y_, "m");
  out.write_array("/retired/u", retired_u_, "m/s");
  out.write_array("/retired/v", retired_v_, "m/s");
  out.write_array("/retired/reason", retired_reason_, "1");
  retired_written_ = retired_id_.size();
}

void Simulation::write_snapshot(Hdf5Writer& out, double next_output, bool diagnostic) {
  // The retired particles so far, when there are new ones: a killed run's file has them too.
  if (retired_id_.size() != retired_written_) write_retired(out);
  SnapshotView s{};
  s.time = t_;
  s.n = P_.size();
  s.x = P_.x.data(), s.y = P_.y.data(), s.u = P_.u.data(), s.v = P_.v.data();
  s.rho = P_.rho.data(), s.p = P_.p.data(), s.type = P_.kind.data(), s.id = P_.id.data();
  measures::free_surface(P_, *cells_, interaction_->cell_reach(), case_.numerics.kernel, res_.h,
                         res_.mass, free_surface_);
  s.free_surface = free_surface_.data();
  // What a restart needs beyond the particles (docs/output_format.md).
  s.attributes = {{"step", static_cast<double>(step_)},
                  {"dt", dt_},
                  {"overtopped_volume", overtopped_},
                  {"overtopped_at_last_sample", overtopped_at_last_sample_},
                  {"t_last_sample", t_last_sample_},
                  {"next_series", next_series_},
                  {"next_output", next_output},
                  {"n_retired", static_cast<double>(retired_id_.size())},
                  {"diagnostic", diagnostic ? 1.0 : 0.0}};
  if (absorber_) {  // the absorption's correction state (wave.absorption = "active")
    s.attributes.emplace_back("absorption_x", absorber_->x());
    s.attributes.emplace_back("absorption_slow_error", absorber_->slow_error());
  }
  out.write_snapshot(s);
}

namespace {

/// The case in a run's file must be the one given, but for run.end_time and run.threads.
void check_same_case(const std::string& in_file, const std::string& given,
                     const std::string& path) {
  auto strip = [](const std::string& text) {
    toml::table t = toml::parse(text);
    if (auto* run = t["run"].as_table()) run->erase("end_time"), run->erase("threads");
    return t;
  };
  toml::table a, b;
  try {
    a = strip(in_file), b = strip(given);
  } catch (const toml::parse_error&) {
    throw OutputError("restart: " + path + ": its case_text is not a valid case");
  }
  auto text_of = [](const toml::table& t, std::string_view key) {
    toml::table one;
    if (const toml::node* n = t.get(key)) one.insert(key, *n);
    std::ostringstream out;
    out << one;
    return out.str();
  };
  std::string keys;
  for (const toml::table* t : {&a, &b})
    for (auto&& entry : *t) {
      const std::string key(entry.first.str());
      if (keys.find("[" + key + "]") == std::string::npos && text_of(a, key) != text_of(b, key))
        keys += "[" + key + "]";
    }
  if (keys.empty()) return;
  throw CaseError("<case>", "differs from the case of the run in " + path + " (in " + keys +
                                "); a restart may change only run.end_time and run.threads");
}

/// The snapshot of `in` to restart from (its index in `names`): the last regular one (not a
/// failed run's diagnostic one), with the restart state, before the case's end time. Throws
/// CaseError or OutputError, before anything is written.
std::size_t restart_snapshot(const RunFile& in, const std::vector<std::string>& names,
                             const Case& c) {
  const std::string& path = in.path();
  check_same_case(in.text_attribute("case_text"), c.source_text, path);
  for (std::size_t k = names.size(); k-- > 0;) {
    const auto a = in.snapshot_attributes(names[k]);
    if (a.count("diagnostic") && a.at("diagnostic") != 0.0) continue;
    if (!a.count("step"))
      throw OutputError("restart: " + path + ": snapshot " + names[k] +
                        " holds no restart state (written by an overtop without restarts)");
    if (a.at("time") >= c.run.end_time - 1e-12)
      throw CaseError("run.end_time", "the run in " + path +
                                          " already reached t = " + fmt(a.at("time")) +
                                          " s: give a later end time (--end-time)");
    return k;
  }
  throw OutputError("restart: " + path + ": no snapshot to restart from");
}

}  // namespace

double Simulation::restore(const std::string& path, Hdf5Writer* out) {
  const RunFile in(path);
  const auto names = in.snapshot_names();
  const std::size_t last = restart_snapshot(in, names, case_);
  const SnapshotData s = in.snapshot(names[last]);
  const auto& a = s.attributes;
  const double time = a.at("time");

  // Particles: the state from the snapshot, in its order; kind and normals from the scene.
  std::vector<std::int64_t> at(static_cast<std::size_t>(P_.size()), -1);
  for (std::size_t i = 0; i < P_.size(); ++i)
    if (P_.id[i] >= 0 && static_cast<std::size_t>(P_.id[i]) < at.size()) at[P_.id[i]] = i;
  Particles Q;
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    const std::int32_t id = s.id[k];
    const std::int64_t i = id >= 0 && static_cast<std::size_t>(id) < at.size() ? at[id] : -1;
    if (i < 0 || P_.kind[i] != s.type[k])
      throw OutputError("restart: " + path + ": particle id " + std::to_string(id) +
                        " of snapshot " + s.name + " is not in the scene built from the case");
    Q.push_back(s.x[k], s.y[k], s.u[k], s.v[k], s.rho[k], static_cast<Kind>(s.type[k]), id,
                P_.nx[i], P_.ny[i]);
  }
  P_ = std::move(Q);
  t_ = time;
  step_ = static_cast<long long>(a.at("step"));
  dt_ = a.at("dt");
  overtopped_ = a.at("overtopped_volume");
  overtopped_at_last_sample_ = a.at("overtopped_at_last_sample");
  t_last_sample_ = a.at("t_last_sample");
  next_series_ = a.at("next_series");
  if (absorber_) {
    if (!a.count("absorption_x") || !a.count("absorption_slow_error"))
      throw OutputError("restart: " + path + ": snapshot " + s.name +
                        " holds no wave.absorption state");
    absorber_->restore(a.at("absorption_x"), a.at("absorption_slow_error"));
    absorb_x0_ = absorber_->x(), absorb_t0_ = t_, absorb_u_ = 0.0;
  }
  interaction_->forget_list();

  // Retired particles up to the snapshot.
  const auto r_time = in.array("/retired/time");
  const auto r_id = in.array("/retired/id"), r_x = in.array("/retired/x"),
             r_y = in.array("/retired/y"), r_u = in.array("/retired/u"),
             r_v = in.array("/retired/v"), r_reason = in.array("/retired/reason");
  for (std::size_t k = 0; k < r_time.size() && k < r_id.size(); ++k) {
    if (r_time[k] > time) continue;
    retired_id_.push_back(static_cast<std::int32_t>(r_id[k]));
    retired_time_.push_back(r_time[k]);
    retired_x_.push_back(r_x.at(k)), retired_y_.push_back(r_y.at(k));
    retired_u_.push_back(r_u.at(k)), retired_v_.push_back(r_v.at(k));
    // (-1: a file written before the reasons were recorded)
    const double why = k < r_reason.size() ? r_reason[k] : -1.0;
    retired_reason_.push_back(why);
    n_excluded_ += why == static_cast<double>(Retired::Isolated);
  }
  if (retired_id_.size() != static_cast<std::size_t>(a.at("n_retired")))
    throw OutputError("restart: " + path + ": /retired holds " +
                      std::to_string(retired_id_.size()) + " particles up to t = " + fmt(time) +
                      " s, the snapshot says " + fmt(a.at("n_retired")));

  // Series rows up to the snapshot.
  int width = 0;
  const auto times = in.series("time", width);
  std::size_t rows = 0;
  while (rows < times.size() && times[rows] <= time) ++rows;
  series_.rows.assign(rows, {});
  for (std::size_t c = 0; c < series_.names.size(); ++c) {
    const auto data = in.series(series_.names[c], width);
    if (width != series_.widths[c] || data.size() < rows * static_cast<std::size_t>(width))
      throw OutputError("restart: " + path + ": /series/" + series_.names[c] +
                        " does not match the case's series");
    for (std::size_t r = 0; r < rows; ++r)
      series_.rows[r].insert(series_.rows[r].end(), data.begin() + r * width,
                             data.begin() + (r + 1) * width);
  }

  // The run-up and overtopping so far (for measure.runup.stop_when_receded), from the restored
  // series, as record_series saw them.
  if (case_.runup.enabled) {
    const auto r = in.series("runup", width), l = in.series("runup_linked", width);
    const auto v =
        case_.overtopping.enabled ? in.series("overtopping_volume", width) : std::vector<double>{};
    for (std::size_t k = 0; k < rows && k < r.size() && k < l.size(); ++k)
      track_front(times[k], r[k], l[k], k > 0 && k < v.size() && v[k] != v[k - 1]);
  }

  // The new file starts with everything the old one held up to the snapshot.
  if (out) {
    out->set_attribute("restarted_from", path);
    out->set_attribute("restart_time", time, "s");
    std::size_t row = 0;
    for (std::size_t k = 0; k <= last; ++k) {
      SnapshotData old = in.snapshot(names[k]);
      if (old.attributes.count("diagnostic") && old.attributes.at("diagnostic") != 0.0) continue;
      const double t = old.attributes.at("time");
      for (; row < rows && series_.rows[row][0] <= t; ++row) out->append_series(series_.rows[row]);
      SnapshotView v{};
      v.time = t;
      v.n = old.x.size();
      v.x = old.x.data(), v.y = old.y.data(), v.u = old.u.data(), v.v = old.v.data();
      v.rho = old.rho.data(), v.p = old.p.data(), v.type = old.type.data(), v.id = old.id.data();
      v.free_surface = old.free_surface.empty() ? nullptr : old.free_surface.data();
      for (const auto& [key, value] : old.attributes)
        if (key != "time") v.attributes.emplace_back(key, value);
      out->write_snapshot(v);
    }
    for (; row < rows; ++row) out->append_series(series_.rows[row]);
  }
  return a.at("next_output");
}

RunResult Simulation::run(const RunOptions& options) {
  if (!options.restart.empty()) {  // refuse a wrong restart before the output file exists
    const RunFile in(options.restart);
    restart_snapshot(in, in.snapshot_names(), case_);
  }
  if (options.output.empty()) return run_with(options, nullptr);
  Hdf5Writer out(options.output, options.overwrite);
  try {
    return run_with(options, &out);
  } catch (const OutputError& e) {
    // A write that failed (no room on the disk, ...): the writer finishes the file as the last
    // good write left it, with the reason in `status` when there is room for it.
    std::string kept;
    try {
      out.finish(false, std::string("failed: output error: ") + e.what());
      kept = "; " + out.path() + " keeps everything written before (complete = 0)";
    } catch (const OutputError& again) {
      kept = std::string("; ") + again.what();
    }
    throw OutputError(e.what() + kept);
  }
}

RunResult Simulation::run_with(const RunOptions& options, Hdf5Writer* out) {
  using clock = std::chrono::steady_clock;
  const auto wall0 = clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - wall0).count(); };
  RunResult result;
  if (out) {
    out->set_attribute("case_name", case_.name);
    out->set_attribute("case_text", case_.source_text);
    out->set_attribute("code_version", std::string("overtop ") + OVERTOP_VERSION);
    out->set_attribute("engine_source_hash", std::string(engine_source_hash()));
    out->set_attribute("physics", physics_description());
    out->set_attribute("dp", case_.dp, "m");
    out->set_attribute("h", res_.h, "m");
    out->set_attribute("kernel_support", res_.support, "m");
    out->set_attribute("c0", res_.c0, "m/s");
    out->set_attribute("B", res_.B, "Pa");
    out->set_attribute("H_ref", res_.H_ref, "m");
    out->set_attribute("particle_mass", res_.mass, "kg/m");
    out->set_attribute("still_water_level", res_.swl, "m");
    out->set_attribute("wave_depth", res_.wave_depth, "m");
    out->set_attribute("wave_length", res_.wave_length, "m");
    out->set_attribute("paddle_stroke", res_.paddle_stroke, "m");
    out->set_attribute("dt_initial", res_.dt_initial, "s");
    out->set_attribute("dt_min", res_.dt_min, "s");
    out->set_attribute("series_interval", res_.series_interval, "s");
    out->set_attribute("runup_film_thickness", res_.film, "m");
    out->set_attribute("threads", static_cast<long long>(omp_get_max_threads()));
    out->set_attribute("n_particles", static_cast<long long>(P_.size()));
    std::vector<SeriesColumn> cols;
    for (std::size_t k = 0; k < series_.names.size(); ++k)
      cols.push_back(
          {series_.names[k], series_.units[k], series_.descriptions[k], series_.widths[k]});
    out->define_series(cols);
    if (!case_.gauges.empty()) out->write_array("/series_info/gauge_x", case_.gauges, "m");
  }
  auto sample = [&] {
    record_series();
    if (out) out->append_series(series_.rows.back());
  };
  auto finish = [&](bool complete, const std::string& status) {
    result.complete = complete;
    result.status = status;
    result.steps = step_;
    result.time = t_;
    result.wall_seconds = elapsed();
    result.n_particles = P_.size();
    if (!out) return;
    out->set_attribute("wall_time", result.wall_seconds, "s");
    out->set_attribute("peak_memory", peak_resident_bytes(), "B");
    out->set_attribute("steps", static_cast<long long>(step_));
    out->set_attribute("overtopped_volume", overtopped_, "m3/m");
    out->set_attribute("n_excluded", static_cast<long long>(n_excluded_));
    write_retired(*out);
    out->finish(complete, status);
    result.output = out->path();
  };

  double next_output = case_.run.output_interval;
  double last_snapshot = -1.0;
  auto snapshot = [&] {
    if (last_snapshot >= t_) return;
    if (out) write_snapshot(*out, next_output, false);
    // The next step re-bins and builds its neighbour list afresh, with or without a file: a
    // run restarted from this snapshot starts the same way.
    interaction_->forget_list();
    last_snapshot = t_;
  };
  if (!options.restart.empty()) {
    next_output = restore(options.restart, out);
    last_snapshot = t_;
  } else {
    equation_of_state();
    sample();
    next_series_ = res_.series_interval;
    snapshot();
  }
  double last_report = 0.0;
  const long long step0 = step_;
  const double end = case_.run.end_time;
  try {
    while (t_ < end - 1e-12) {
      if (options.stop && options.stop->load()) {
        sample();
        snapshot();
        finish(false, "interrupted at t = " + fmt(t_) + " s");
        return result;
      }
      step();
      if (t_ >= next_series_ - 1e-12) {
        sample();
        next_series_ += res_.series_interval;
        if (receded()) break;
      }
      if (t_ >= next_output - 1e-12) {
        next_output += case_.run.output_interval;
        snapshot();
      }
      if (options.progress && elapsed() - last_report >= 1.0) {
        last_report = elapsed();
        const double rate = static_cast<double>(step_ - step0) / std::max(last_report, 1e-9);
        const double eta = (end - t_) / std::max(dt_, 1e-30) / std::max(rate, 1e-9);
        std::size_t nf = 0;
        for (auto k : P_.kind) nf += k == kFluid;
        options.progress(Progress{t_, end, step_, rate, eta, nf});
      }
    }
  } catch (const SimulationError& e) {
    if (out) {
      equation_of_state();
      write_snapshot(*out, next_output, true);
    }
    finish(false, std::string("failed: ") + e.what());
    throw;
  }
  if (series_.rows.back()[0] < t_) sample();
  snapshot();
  std::string status = receded() ? "complete: the run-up front receded below " +
                                       fmt(case_.runup.stop_when_receded) + " of its peak " +
                                       fmt(runup_peak_) + " m at t = " + fmt(t_) + " s"
                                 : std::string("complete");
  if (n_excluded_ > 0)
    status += "; " + std::to_string(n_excluded_) +
              " isolated fluid particle(s) excluded, their density out of bounds (/retired, "
              "reason 2)";
  finish(true, status);
  return result;
}

}  // namespace overtop
