#include <pybind11/stl.h>

#include "bindings/bindings.hpp"
#include "case/parameters.hpp"
#include "case/parse.hpp"

namespace py = pybind11;

namespace overtop::bindings {

namespace {

// Tables and arrays nested deeper than this are refused (the text door's limit for the parts of a
// dotted key): the conversion recurses once per level, and a dict nested 200 000 deep (or one
// that contains itself) overflowed the C stack.
constexpr int kMaxDepth = 64;

toml::table to_table_at(const py::dict& d, const std::string& path, int depth);
toml::array to_array(const py::list& l, const std::string& path, int depth);

void check_depth(const std::string& path, int depth) {
  if (depth > kMaxDepth)
    throw CaseError(
        path.empty() ? "<dict>" : path.substr(0, 200),
        "tables and arrays nested more than " + std::to_string(kMaxDepth) + " levels deep");
}

/// A Python int as TOML's int64; beyond 64 bits a CaseError at `path`, not pybind11's cast error.
int64_t to_int64(const py::handle& v, const std::string& path) {
  int overflow = 0;
  const long long i = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
  if (overflow != 0)
    throw CaseError(path, "integer " + std::string(py::str(v)).substr(0, 40) +
                              " does not fit in 64 bits (TOML integers are int64)");
  if (i == -1 && PyErr_Occurred()) throw py::error_already_set();
  return static_cast<int64_t>(i);
}

/// One Python value as a TOML node; `path` names it in errors, `depth` counts the levels above.
template <class Put>
void put_value(const py::handle& v, const std::string& path, int depth, Put&& put) {
  if (py::isinstance<py::bool_>(v)) {
    put(toml::value<bool>(v.cast<bool>()));
  } else if (py::isinstance<py::int_>(v)) {
    put(toml::value<int64_t>(to_int64(v, path)));
  } else if (py::isinstance<py::float_>(v)) {
    put(toml::value<double>(v.cast<double>()));
  } else if (py::isinstance<py::str>(v)) {
    put(toml::value<std::string>(v.cast<std::string>()));
  } else if (py::isinstance<py::dict>(v)) {
    put(to_table_at(v.cast<py::dict>(), path, depth + 1));
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    put(to_array(py::reinterpret_borrow<py::list>(py::list(py::reinterpret_borrow<py::object>(v))),
                 path, depth + 1));
  } else {
    throw CaseError(path, "unsupported Python type " +
                              std::string(py::str(py::type::handle_of(v).attr("__name__"))));
  }
}

toml::array to_array(const py::list& l, const std::string& path, int depth) {
  check_depth(path, depth);
  toml::array a;
  for (std::size_t i = 0; i < l.size(); ++i)
    put_value(l[i], path + "[" + std::to_string(i) + "]", depth,
              [&](auto&& node) { a.push_back(std::forward<decltype(node)>(node)); });
  return a;
}

toml::table to_table_at(const py::dict& d, const std::string& path, int depth) {
  check_depth(path, depth);
  toml::table t;
  for (auto item : d) {
    if (!py::isinstance<py::str>(item.first))
      throw CaseError(path.empty() ? "<dict>" : path, "keys must be strings");
    const auto key = item.first.cast<std::string>();
    const std::string sub = path.empty() ? key : path + "." + key;
    put_value(item.second, sub, depth,
              [&](auto&& node) { t.insert_or_assign(key, std::forward<decltype(node)>(node)); });
  }
  return t;
}

}  // namespace

toml::table to_table(const py::dict& d, const std::string& path) { return to_table_at(d, path, 0); }

void add_case_bindings(py::module_& m) {
  auto case_error = py::register_exception<CaseError>(m, "CaseError", PyExc_ValueError);
  (void)case_error;
  m.def(
      "validate_case",
      [](const std::string& text) {
        const Case c = parse_case_text(text);
        return c.name;
      },
      py::arg("toml_text"),
      "Parses and validates TOML case text; raises CaseError('key.path: reason'). Returns the "
      "name.");
  m.def(
      "validate_case_dict",
      [](const py::dict& d) { return parse_case_table(to_table(d), "").name; }, py::arg("case"),
      "Validates a case given as a dict (the TOML structure).");
  m.def(
      "parameters",
      [] {
        py::list out;
        for (const auto& p : parameter_registry()) {
          py::dict e;
          e["key"] = p.key;
          e["type"] = p.type;
          e["unit"] = p.unit;
          e["default"] = p.default_value;
          e["allowed"] = p.allowed;
          e["description"] = p.description;
          out.append(e);
        }
        return out;
      },
      "The parameter registry: key, type, unit, default, allowed values, description.");
}

}  // namespace overtop::bindings
