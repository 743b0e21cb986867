#include <pybind11/numpy.h>

#include "bindings/bindings.hpp"
#include "waves/solitary_exact.hpp"

namespace py = pybind11;

namespace overtop::bindings {

void add_wave_bindings(py::module_& m) {
  using waves::ExactSolitaryWave;
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  py::class_<ExactSolitaryWave>(m, "ExactSolitaryWave",
                                "The exact solitary wave of the Euler equations (Clamond & Dutykh "
                                "2013), the engine's wave.theory = \"exact\".")
      .def(py::init([](double height, double depth, double gravity) {
             try {
               return ExactSolitaryWave(height, depth, gravity);
             } catch (const std::invalid_argument& e) {
               throw py::value_error(e.what());
             }
           }),
           py::arg("height"), py::arg("depth"), py::arg("gravity"))
      .def_property_readonly("c", &ExactSolitaryWave::c, "celerity (m/s)")
      .def_property_readonly("froude", &ExactSolitaryWave::froude, "c / sqrt(g d)")
      .def_property_readonly("volume", &ExactSolitaryWave::volume,
                             "volume above still water per unit width (m3/m)")
      .def("half_length", &ExactSolitaryWave::half_length, py::arg("fraction"),
           "distance from the crest where eta falls to fraction H (m)")
      .def(
          "eta",
          [](const ExactSolitaryWave& w, const Array& xi) {
            Array out(xi.request().shape);
            const double* in = xi.data();
            double* o = out.mutable_data();
            for (py::ssize_t k = 0; k < xi.size(); ++k) o[k] = w.eta(in[k]);
            return out;
          },
          py::arg("xi"), "surface elevation (m) at xi = x - x_crest (m)")
      .def(
          "kinematics",
          [](const ExactSolitaryWave& w, const Array& xi, const Array& z) {
            if (xi.size() != z.size()) throw py::value_error("xi and z: not the same size");
            Array u(xi.request().shape), v(xi.request().shape), p(xi.request().shape);
            for (py::ssize_t k = 0; k < xi.size(); ++k) {
              const auto s = w.kinematics(xi.data()[k], z.data()[k]);
              u.mutable_data()[k] = s.u;
              v.mutable_data()[k] = s.w;
              p.mutable_data()[k] = s.p_excess;
            }
            return py::make_tuple(u, v, p);
          },
          py::arg("xi"), py::arg("z"),
          "(u, w, p_excess) at xi = x - x_crest and z above the bed (m): velocities (m/s) and "
          "the pressure beyond the hydrostatic under the local surface per unit density (m2/s2)");
}

}  // namespace overtop::bindings
