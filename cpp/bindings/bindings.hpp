#pragma once

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

namespace overtop::bindings {

/// Case parsing and the parameter registry: CaseError, validate_case, parameters.
void add_case_bindings(pybind11::module_& m);
/// Running a case: SimulationError, OutputError, run.
void add_simulation_bindings(pybind11::module_& m);
/// Wave theory the Python side cannot repeat cheaply: ExactSolitaryWave.
void add_wave_bindings(pybind11::module_& m);
/// A Python dict (as from tomllib) turned into a TOML table, so one parser validates both doors.
toml::table to_table(const pybind11::dict& d, const std::string& path = "");

}  // namespace overtop::bindings
