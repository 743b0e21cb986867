// The simulation driver: builds the scene from a Case, runs the time loop, measures, writes.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "boundaries/ghost_nodes.hpp"
#include "boundaries/node_list.hpp"
#include "boundaries/wall_shear.hpp"
#include "case/case.hpp"
#include "integrators/integrators.hpp"
#include "neighbours/cell_list.hpp"
#include "particles/particles.hpp"
#include "physics/interactions.hpp"
#include "physics/shifting.hpp"
#include "waves/damping.hpp"
#include "waves/paddle.hpp"

namespace overtop {

/// Every quantity derived from the case, computed once here and echoed in the output.
struct Resolved {
  double h = 0;                // smoothing length, m
  double support = 0;          // kernel support radius, m
  double H_ref = 0;            // reference fluid height for c0, m
  double c0 = 0;               // reference sound speed, m/s
  double B = 0;                // Tait stiffness, Pa
  double mass = 0;             // particle mass, kg/m
  double particle_volume = 0;  // dp^2, m^3/m
  double swl = 0;              // still-water level (y of the first level region; NaN if none), m
  double wave_depth = 0;       // d of the wave, m
  double wave_length = 0;      // regular: L at T; irregular: at Tp (linear dispersion), m
  double paddle_stroke = 0;    // largest minus smallest paddle displacement over the run, m
  double dt_initial = 0;       // s
  double dt_min = 0;           // s, guard
  double series_interval = 0;  // s
  double film = 0;             // run-up film thickness, m
};

/// The run stopped because the state became unphysical.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& cause, double time, long long step,
                  std::vector<std::int32_t> ids, std::vector<std::pair<double, double>> where);
  const std::string& cause() const { return cause_; }
  double time() const { return time_; }
  long long step() const { return step_; }
  const std::vector<std::int32_t>& ids() const { return ids_; }
  const std::vector<std::pair<double, double>>& positions() const { return where_; }

 private:
  std::string cause_;
  double time_;
  long long step_;
  std::vector<std::int32_t> ids_;
  std::vector<std::pair<double, double>> where_;
};

struct Progress {
  double time, end_time;  // s
  long long step;
  double steps_per_second;
  double eta_seconds;  // wall-clock estimate to the end
  std::size_t n_fluid;
};

struct RunOptions {
  std::string output;  // .h5 path; empty: no file
  bool overwrite = false;
  std::function<void(const Progress&)> progress;  // called about once per wall second
  const std::atomic<bool>* stop = nullptr;        // set to request a clean stop (signals)
  // A previous run's file (RUN.h5, or the RUN.h5.partial of a killed run): continue from its
  // last regular snapshot to case.run.end_time, writing `output` (which must be another file).
  std::string restart;
};

struct RunResult {
  bool complete = false;
  std::string status;  // "complete", "interrupted ...", "failed: ..."
  std::string output;  // final file path
  long long steps = 0;
  double time = 0;  // simulated time reached, s
  double wall_seconds = 0;
  std::size_t n_particles = 0;
};

/// Time series recorded in memory (and written to /series).
struct Series {
  std::vector<std::string> names, units, descriptions;
  std::vector<int> widths;
  std::vector<std::vector<double>> rows;
};

class Hdf5Writer;

class Simulation {
 public:
  explicit Simulation(Case c);
  ~Simulation();

  /// Runs to case.run.end_time. Throws SimulationError (after writing a diagnostic snapshot and
  /// closing the file with complete = 0) if the state becomes unphysical.
  RunResult run(const RunOptions& options);
  /// One time step (used by run, and by tests).
  void step();

  const Case& case_spec() const { return case_; }
  const Resolved& resolved() const { return res_; }
  const Particles& particles() const { return P_; }
  const Series& series() const { return series_; }
  double time() const { return t_; }
  long long steps() const { return step_; }
  std::size_t retired() const { return retired_id_.size(); }
  /// Of the retired, those excluded as isolated with their density out of bounds.
  std::size_t excluded() const { return n_excluded_; }
  double overtopped_volume() const { return overtopped_; }  // m^3/m
  /// The physics in use, one line per choice.
  std::string physics_description() const;

 private:
  RunResult run_with(const RunOptions& options, Hdf5Writer* out);  // out: null for no file
  /// Takes the state of the last regular snapshot of `path` (and its series rows and retired
  /// particles), copies what the run wrote up to it into `out`; returns the next output time.
  double restore(const std::string& path, Hdf5Writer* out);
  void write_snapshot(Hdf5Writer& out, double next_output, bool diagnostic);
  /// /retired: every retired particle so far, with why (reason).
  void write_retired(Hdf5Writer& out);
  void build_scene();
  void sort_and_bin(bool always = false);
  /// The derivatives at the particles' present state; shift_sums: also numerics.shifting's sums
  /// (a step's first evaluation, whose shift the step applies).
  InteractionStats evaluate(bool shift_sums);
  void equation_of_state();
  void move_walls(Particles& P, double t) const;
  /// The paddle's displacement from rest at t within the current step (m): the signal plus the
  /// absorption's correction, X_c at the step's start + U_c (t - t_step).
  double paddle_displacement(double t) const;
  /// Active absorption, at the start of a step: measures eta in front of the face and sets the
  /// correction velocity held over the step; returns the elevation error (m).
  double absorb_measure();
  void retire_and_check();
  void record_series();
  /// Whether measure.runup.stop_when_receded ends the run now.
  bool receded() const;
  /// The state receded() reads, from one series sample at time t (s): the rises (m, NaN where
  /// none was found) of the two body-of-water fronts, `runup` and `runup_linked`, of which the
  /// further is the front (the run goes on while either is near its peak), and whether water
  /// crossed the overtopping section since the previous sample. record_series and restore both
  /// go through it.
  void track_front(double t, double runup, double linked, bool crossed);
  void define_series();

  Case case_;
  Resolved res_;
  Particles P_;
  std::unique_ptr<CellList> cells_;
  PermuteScratch permute_scratch_;         // sort_and_bin's reorder buffers, reused every step
  std::vector<std::int8_t> free_surface_;  // write_snapshot's free-surface flags, reused
  std::unique_ptr<Interaction> interaction_;
  std::unique_ptr<Shifting> shifting_;                   // numerics.shifting, if any
  std::unique_ptr<boundaries::GhostNodes> ghost_nodes_;  // the modified DBC's wall densities
  std::unique_ptr<boundaries::WallShear> wall_shear_;    // the wall function's bed friction
  std::unique_ptr<boundaries::NodeList> nodes_;          // the fluid near their nodes
  std::unique_ptr<Integrator> integrator_;
  std::unique_ptr<waves::Paddle> paddle_;    // the wavemaker's signal, if any
  std::vector<waves::DampingZone> damping_;  // [[damping]] zones, applied after each step
  std::vector<double> rest_x_;               // by particle id: rest x of moving wall particles
  // Active absorption (wave.absorption = "active"): the correction state, the signal's target
  // surface, the gauge gap in front of the face (m), the gauge's reading at rest (m), the
  // correction velocity held over the current step (m/s), X_c and t at its start, the face's
  // rest x and the room the paddle has behind (<= 0) and in front of (>= 0) its rest position.
  std::unique_ptr<waves::ActiveAbsorption> absorber_;
  waves::HarmonicPaddle* harmonic_ = nullptr;
  double absorb_gap_ = 0, absorb_eta0_ = 0, absorb_u_ = 0, absorb_x0_ = 0, absorb_t0_ = 0;
  double paddle_face0_ = 0, paddle_room_back_ = 0, paddle_room_front_ = 0;
  InteractionStats last_stats_;
  double t_ = 0, dt_ = 0, next_series_ = 0;
  long long step_ = 0;
  double overtopped_ = 0, overtopped_at_last_sample_ = 0, t_last_sample_ = 0;
  double runup_now_ = 0, runup_peak_ = 0;  // m above still water, at the last sample
  double t_active_ = 0;  // s, the last sample with the front at or above stop_when_receded of
                         // its peak, or with water crossing measure.overtopping.x
  float c_max_ = 0;
  Series series_;
  // Retired particles (left the domain, fell into the overtopping sink, or excluded as
  // isolated with their density out of bounds): never silently dropped. reason: 0, 1, 2.
  std::vector<std::int32_t> retired_id_;
  std::vector<double> retired_time_, retired_x_, retired_y_, retired_u_, retired_v_,
      retired_reason_;
  std::size_t retired_written_ = 0;  // retired particles in the file's /retired so far
  std::size_t n_excluded_ = 0;       // of them, excluded (reason 2)
};

}  // namespace overtop
