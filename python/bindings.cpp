// The binding files' shared conversions.
#include "bindings.hpp"

#include <fmt/format.h>

#include "model/load_model.hpp"
#include "model/symbols.hpp"

namespace eomc::python {

Overrides overrides_for(const Model& model, const py::dict& set) {
  Overrides out;
  for (const auto& [key, value] : set) {
    std::string name = py::str(key);
    bool known = false;
    for (const auto& p : model.parameters) known = known || p.name == name;
    if (!known) throw py::key_error(fmt::format("'{}' is not a parameter with a value in {}", name, model.file));
    if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) || py::isinstance<py::str>(value)))
      throw py::type_error(fmt::format("set['{}']: expected a number", name));
    std::string text = py::isinstance<py::str>(value) ? std::string(py::str(value)) : std::string(py::repr(value));
    try {
      out[name] = exact_rational(text);
    } catch (...) {
      throw py::value_error(fmt::format("set['{}']: '{}' is not a finite decimal number", name, text));
    }
  }
  return out;
}

Overrides overrides_for(const std::string& path, const py::dict& set) {
  if (set.empty()) return {};
  return overrides_for(load_model(path), set);
}

Derivation derive_without_gil(Model model, const Overrides& o) {
  py::gil_scoped_release nogil;
  return derive_model(std::move(model), o);
}

}  // namespace eomc::python
