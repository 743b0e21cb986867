// The pybind11 module overtop._core: a thin layer over the engine (no physics here).
#include <pybind11/pybind11.h>

#include "bindings/bindings.hpp"
#include "common/build_id.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "overtop engine: 2D weakly compressible SPH (C++17)";
  m.attr("__version__") = OVERTOP_VERSION;
  // the engine's source hash: results from the same release but other physics differ in it
  m.attr("__engine_hash__") = overtop::engine_source_hash();
  overtop::bindings::add_case_bindings(m);
  overtop::bindings::add_simulation_bindings(m);
  overtop::bindings::add_wave_bindings(m);
}
