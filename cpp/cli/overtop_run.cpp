// overtop-run: the compiled command-line program (no Python needed).
//
//   overtop-run case.toml [--output RUN.h5] [--overwrite] [--threads N] [--end-time T] [--quiet]
//                         [--restart OLD.h5]
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "case/parse.hpp"
#include "driver/simulation.hpp"
#include "output/hdf5_writer.hpp"

namespace {

// SIGINT/SIGTERM: the first one asks the run to stop cleanly at the next step (the file keeps
// every snapshot, complete = 0); a second one of the same kind kills the program at once.
std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;  // the first signal received
extern "C" void on_signal(int sig) {
  if (g_signal == sig) {  // the second one: the default action (async-signal-safe calls only)
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  if (g_signal == 0) g_signal = sig;
  g_stop.store(true);
}

const char* signal_name(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal";
}

/// Ends the program now, without the library destructors: after a failed write HDF5's own exit
/// handler can crash on the file it failed to close, and the status must stay 1.
[[noreturn]] void exit_now(int status) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(status);
}

/// Refuses to start a run whose output cannot fit on its disk. The estimate (within ~30 % of the
/// real size, above it): per snapshot 37 B per particle (x, y float64; u, v, rho, p float32; type
/// int8; id int32) and 8 kB of HDF5 metadata; the series rows; 256 kB for the attributes.
std::string size_text(double bytes) {
  char text[32];
  if (bytes >= 1e9)
    std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
  else
    std::snprintf(text, sizeof text, "%.3g MB", bytes / 1e6);
  return text;
}

void check_disk_space(const overtop::Simulation& sim, const std::string& output, bool overwrite) {
  const overtop::Case& c = sim.case_spec();
  const double n = static_cast<double>(sim.particles().size());
  const double snapshots = std::floor(c.run.end_time / c.run.output_interval) + 2.0;
  const double rows = c.run.end_time / sim.resolved().series_interval + 2.0;
  double width = 0.0;
  for (int w : sim.series().widths) width += w;
  const double bytes = snapshots * (37.0 * n + 8192.0) + rows * width * 8.0 + 4.0 * n + 262144.0;
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(output).parent_path();
  std::error_code ec;
  const fs::space_info space = fs::space(parent.empty() ? fs::path(".") : parent, ec);
  // a missing or unwritable directory, or a pseudo file system (/proc: no size), is the
  // writer's to report
  if (ec || space.capacity == 0) return;
  double available = static_cast<double>(space.available);
  if (overwrite) {  // the old file's space comes back
    for (const std::string& old : {output, output + ".partial"}) {
      const auto size = fs::file_size(old, ec);
      if (!ec) available += static_cast<double>(size);
    }
  }
  if (bytes > available) {
    char counts[128];
    std::snprintf(counts, sizeof counts, "%.0f snapshots of %.0f particles", snapshots, n);
    throw overtop::OutputError(output + " would need about " + size_text(bytes) + " (" + counts +
                               "), but only " + size_text(available) + " are free on its disk");
  }
}

const char* kUsage = R"(usage: overtop-run CASE.toml [options]

Runs a 2D SPH case and writes one HDF5 file (+ an XDMF file for ParaView).

options:
  -o, --output PATH   output file (default: runs/<case name>.h5)
      --overwrite     replace an existing output file
  -t, --threads N     OpenMP threads (default: the case's run.threads, else all cores)
      --end-time T    override run.end_time (s)
      --restart OLD   continue the run in OLD (a finished, interrupted or killed run of this
                      case: RUN.h5 or RUN.h5.partial) from its last snapshot to the end time,
                      into a new output file that starts with what OLD held up to there
  -q, --quiet         no progress on stderr
  -h, --help          this help
      --version       print the version

Progress (simulated time, steps/s, ETA) goes to stderr; the result path to stdout.
Exit status: 0 complete, 1 failed (invalid case, output error, unstable run), 130 interrupted.
SIGINT or SIGTERM (Ctrl-C) stops the run at the next step: the file keeps every snapshot written
so far and says complete = 0 (a second Ctrl-C kills the program at once). An unstable run stops
with the cause, time, step and particles, and a diagnostic snapshot in the file.
Set OVERTOP_MEMORY_GB to cap the memory a case may need (default: the memory available).
)";

int fail(const std::string& msg) {
  std::cerr << "overtop-run: error: " << msg << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string case_path, output, restart;
  bool overwrite = false, quiet = false;
  int threads = -1;
  double end_time = -1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(std::string(flag) + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "-h" || a == "--help") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--version") {
        std::cout << "overtop-run " << OVERTOP_VERSION << "\n";
        return 0;
      } else if (a == "-o" || a == "--output") {
        output = value("--output");
      } else if (a == "--restart") {
        restart = value("--restart");
      } else if (a == "--overwrite") {
        overwrite = true;
      } else if (a == "-q" || a == "--quiet") {
        quiet = true;
      } else if (a == "-t" || a == "--threads") {
        const std::string v = value("--threads");
        std::size_t used = 0;
        threads = std::stoi(v, &used);
        if (used != v.size() || threads < 1)
          throw std::invalid_argument("--threads: must be an integer >= 1, got " + v);
      } else if (a == "--end-time") {
        const std::string v = value("--end-time");
        std::size_t used = 0;
        end_time = std::stod(v, &used);
        if (used != v.size() || !(end_time > 0.0))
          throw std::invalid_argument("--end-time: must be a number > 0, got " + v);
      } else if (!a.empty() && a[0] == '-') {
        return fail("unknown option " + a + " (see --help)");
      } else if (case_path.empty()) {
        case_path = a;
      } else {
        return fail("more than one case file given: " + case_path + ", " + a);
      }
    } catch (const std::invalid_argument& e) {
      return fail(std::strchr(e.what(), ':') ? e.what() : (a + ": invalid value"));
    } catch (const std::out_of_range&) {
      return fail(a + ": value out of range");
    }
  }
  if (case_path.empty()) {
    std::cerr << kUsage;
    return fail("no case file given");
  }

  try {
    overtop::Case c = overtop::parse_case_file(case_path);
    if (threads > 0) c.run.threads = threads;
    if (end_time > 0.0) c.run.end_time = end_time;
    if (output.empty()) {
      std::filesystem::create_directories("runs");
      output = "runs/" + c.name + ".h5";
    }
    if (!restart.empty()) {
      std::error_code ec;
      if (std::filesystem::equivalent(restart, output, ec) ||
          std::filesystem::equivalent(restart, output + ".partial", ec))
        return fail("--restart: the output " + output +
                    " must be another file than the run restarted from (give -o)");
    }
    overtop::Simulation sim(c);
    check_disk_space(sim, output, overwrite);
    if (!quiet)
      std::cerr << "overtop-run: " << c.name << ": " << sim.particles().size()
                << " particles, dp = " << c.dp << " m, h = " << sim.resolved().h
                << " m, c0 = " << sim.resolved().c0
                << " m/s\n  physics: " << sim.physics_description() << "\n";
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    overtop::RunOptions opt;
    opt.output = output;
    opt.overwrite = overwrite;
    opt.stop = &g_stop;
    opt.restart = restart;
    if (!quiet)
      opt.progress = [](const overtop::Progress& p) {
        std::fprintf(stderr, "\r  t = %8.4f / %.4f s  step %lld  %7.1f steps/s  ETA %6.0f s ",
                     p.time, p.end_time, p.step, p.steps_per_second, p.eta_seconds);
        std::fflush(stderr);
      };
    const auto r = sim.run(opt);
    if (!quiet)
      std::fprintf(stderr, "\n  %s: %lld steps in %.1f s (%.3f us per particle-step)\n",
                   r.status.c_str(), r.steps, r.wall_seconds,
                   1e6 * r.wall_seconds / std::max(1.0, double(r.steps) * double(r.n_particles)));
    std::cout << r.output << "\n";
    if (!r.complete) {
      std::cerr << "overtop-run: interrupted by " << signal_name(g_signal) << ": " << r.status
                << "; " << r.output << " keeps every snapshot written so far (complete = 0)\n";
      return 130;
    }
    return 0;
  } catch (const overtop::CaseError& e) {
    return fail(std::string("invalid case ") + case_path + ": " + e.what());
  } catch (const overtop::SimulationError& e) {
    std::cerr << "\n";
    return fail(std::string(e.what()) + " (the output file holds a diagnostic snapshot)");
  } catch (const overtop::OutputError& e) {
    exit_now(fail(std::string("output: ") + e.what()));
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
