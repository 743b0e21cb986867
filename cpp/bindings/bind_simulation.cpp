#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <sstream>

#include "bindings/bindings.hpp"
#include "case/parse.hpp"
#include "driver/simulation.hpp"
#include "output/hdf5_writer.hpp"

namespace py = pybind11;

namespace overtop::bindings {

namespace {

Case case_from(const py::object& spec) {
  if (py::isinstance<py::str>(spec)) return parse_case_text(spec.cast<std::string>());
  if (py::isinstance<py::dict>(spec)) {
    const toml::table t = to_table(spec.cast<py::dict>());
    std::ostringstream text;
    text << t;
    return parse_case_table(t, text.str());
  }
  throw CaseError("<case>", "expected TOML text or a dict");
}

py::dict series_dict(const Series& s) {
  py::dict out;
  std::size_t col = 0;
  for (std::size_t k = 0; k < s.names.size(); ++k) {
    const auto w = static_cast<py::ssize_t>(s.widths[k]);
    const auto n = static_cast<py::ssize_t>(s.rows.size());
    py::array_t<double> a(w == 1 ? std::vector<py::ssize_t>{n} : std::vector<py::ssize_t>{n, w});
    double* d = a.mutable_data();
    for (py::ssize_t r = 0; r < n; ++r)
      for (py::ssize_t c = 0; c < w; ++c) d[r * w + c] = s.rows[r][col + c];
    out[py::str(s.names[k])] = a;
    col += s.widths[k];
  }
  return out;
}

}  // namespace

void add_simulation_bindings(py::module_& m) {
  static py::exception<SimulationError> sim_error(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SimulationError& e) {
      py::object inst = py::reinterpret_borrow<py::object>(sim_error)(e.what());
      inst.attr("cause") = e.cause();
      inst.attr("time") = e.time();
      inst.attr("step") = e.step();
      inst.attr("ids") = e.ids();
      inst.attr("positions") = e.positions();
      PyErr_SetObject(sim_error.ptr(), inst.ptr());
    }
  });

  m.def(
      "describe",
      [](const py::object& spec) {
        Simulation sim(case_from(spec));
        const Resolved& r = sim.resolved();
        py::dict d;
        d["n_particles"] = sim.particles().size();
        d["physics"] = sim.physics_description();
        d["h"] = r.h, d["c0"] = r.c0, d["B"] = r.B, d["mass"] = r.mass, d["H_ref"] = r.H_ref;
        d["swl"] = r.swl, d["wave_depth"] = r.wave_depth, d["dt_initial"] = r.dt_initial;
        d["wave_length"] = r.wave_length, d["paddle_stroke"] = r.paddle_stroke;
        return d;
      },
      py::arg("case"), "Builds the scene without running it; returns the resolved parameters.");

  m.def(
      "run",
      [](const py::object& spec, const std::string& output, bool overwrite, int threads,
         double end_time, const py::object& progress, const std::string& restart) {
        Case c = case_from(spec);
        if (threads > 0) c.run.threads = threads;
        if (end_time > 0.0) c.run.end_time = end_time;
        std::atomic<bool> stop{false};
        std::unique_ptr<py::error_already_set> callback_error;
        RunOptions opt;
        opt.output = output;
        opt.overwrite = overwrite;
        opt.stop = &stop;
        opt.restart = restart;
        // Called from the stepping thread about once a second: take the GIL, let Python see
        // Ctrl-C, and stop cleanly if the callback raises.
        opt.progress = [&](const Progress& p) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) {
            callback_error = std::make_unique<py::error_already_set>();
            stop = true;
            return;
          }
          if (progress.is_none()) return;
          try {
            py::dict d;
            d["time"] = p.time, d["end_time"] = p.end_time, d["step"] = p.step;
            d["steps_per_second"] = p.steps_per_second, d["eta_seconds"] = p.eta_seconds;
            d["n_fluid"] = p.n_fluid;
            progress(d);
          } catch (py::error_already_set& e) {
            callback_error = std::make_unique<py::error_already_set>(std::move(e));
            stop = true;
          }
        };
        Simulation sim(std::move(c));
        RunResult r;
        {
          py::gil_scoped_release release;
          r = sim.run(opt);
        }
        if (callback_error) throw py::error_already_set(std::move(*callback_error));
        py::dict out;
        out["complete"] = r.complete, out["status"] = r.status, out["output"] = r.output;
        out["steps"] = r.steps, out["time"] = r.time, out["wall_seconds"] = r.wall_seconds;
        out["n_particles"] = r.n_particles;
        out["physics"] = sim.physics_description();
        out["series"] = series_dict(sim.series());
        py::dict units;
        for (std::size_t k = 0; k < sim.series().names.size(); ++k)
          units[py::str(sim.series().names[k])] = sim.series().units[k];
        out["series_units"] = units;
        return out;
      },
      py::arg("case"), py::arg("output") = "", py::arg("overwrite") = false, py::arg("threads") = 0,
      py::arg("end_time") = 0.0, py::arg("progress") = py::none(), py::arg("restart") = "",
      "Runs a case (TOML text or dict) with the GIL released; returns status and series.");
}

}  // namespace overtop::bindings
