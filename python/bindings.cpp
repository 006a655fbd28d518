// The binding files' shared conversions.
#include "bindings.hpp"

#include <fmt/format.h>

#include "model/load_model.hpp"
#include "model/symbols.hpp"

namespace eomc::python {

// A number's exact decimal text: a Python float by its shortest repr, an integer (also NumPy's,
// through __index__) by its digits, a NumPy floating scalar by its own shortest text (str of
// np.float32(0.1) is "0.1", not the binary value 0.10000000149...), a string as written.
std::string number_text(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, py::module_::import("numpy").attr("bool_")))
    throw py::type_error(fmt::format("{}: expected a number, got a bool", what));
  if (py::isinstance<py::str>(value)) return std::string(py::str(value));
  if (py::isinstance<py::float_>(value)) return std::string(py::repr(value));
  if (py::hasattr(value, "__index__")) return std::string(py::str(py::module_::import("operator").attr("index")(value)));
  if (py::hasattr(value, "dtype") && py::hasattr(value, "__float__")) return std::string(py::str(value));
  throw py::type_error(fmt::format("{}: expected a number (int, float, a NumPy scalar or a decimal string), got {}", what,
                                   std::string(py::str(py::type::handle_of(value).attr("__name__")))));
}

Overrides overrides_for(const Model& model, const py::dict& set) {
  Overrides out;
  for (const auto& [key, value] : set) {
    std::string name = py::str(key);
    bool known = false;
    for (const auto& p : model.parameters) known = known || p.name == name;
    if (!known) throw py::key_error(fmt::format("'{}' is not a parameter with a value in {}", name, model.file));
    std::string text = number_text(value, fmt::format("set['{}']", name));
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

void warn(const std::string& err_text) {
  size_t start = 0;
  while (start < err_text.size()) {
    size_t end = err_text.find('\n', start);
    if (end == std::string::npos) end = err_text.size();
    const std::string line = err_text.substr(start, end - start);
    if (line.find("warning:") != std::string::npos && PyErr_WarnEx(PyExc_UserWarning, line.c_str(), 1) < 0) throw py::error_already_set();
    start = end + 1;
  }
}

Derivation derive_without_gil(Model model, const Overrides& o) {
  py::gil_scoped_release nogil;
  return derive_model(std::move(model), o);
}

}  // namespace eomc::python
