// overtop-run: the compiled command-line program (no Python needed).
//
//   overtop-run case.toml [--output RUN.h5] [--overwrite] [--threads N] [--end-time T] [--quiet]
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "case/parse.hpp"
#include "driver/simulation.hpp"
#include "output/hdf5_writer.hpp"

namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM: the run stops cleanly at the next step
extern "C" void on_signal(int) { g_stop.store(true); }

const char* kUsage = R"(usage: overtop-run CASE.toml [options]

Runs a 2D SPH case and writes one HDF5 file (+ an XDMF file for ParaView).

options:
  -o, --output PATH   output file (default: runs/<case name>.h5)
      --overwrite     replace an existing output file
  -t, --threads N     OpenMP threads (default: the case's run.threads, else all cores)
      --end-time T    override run.end_time (s)
  -q, --quiet         no progress on stderr
  -h, --help          this help
      --version       print the version

Progress (simulated time, steps/s, ETA) goes to stderr; the result path to stdout.
Exit status: 0 complete, 1 failed (invalid case, output error, unstable run), 130 interrupted.
)";

int fail(const std::string& msg) {
  std::cerr << "overtop-run: error: " << msg << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string case_path, output;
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
    overtop::Simulation sim(c);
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
    return r.complete ? 0 : 130;
  } catch (const overtop::CaseError& e) {
    return fail(std::string("invalid case ") + case_path + ": " + e.what());
  } catch (const overtop::SimulationError& e) {
    std::cerr << "\n";
    return fail(std::string(e.what()) + " (the output file holds a diagnostic snapshot)");
  } catch (const overtop::OutputError& e) {
    return fail(std::string("output: ") + e.what());
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
