// eomc.check: check/check_derivation.hpp, the two-route report and whether the routes agree.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <pybind11/stl.h>

#include "check/check_derivation.hpp"
#include "check/route_check.hpp"
#include "model/load_model.hpp"

namespace eomc::python {

namespace {

py::tuple check(const std::filesystem::path& path, const py::dict& set, int points) {
  Model model = load_model(path.string());
  Overrides o = overrides_for(model, set);
  Derivation d = derive_without_gil(std::move(model), o);
  CheckReport r = [&] {
    py::gil_scoped_release nogil;
    return eomc::check(d, points);
  }();
  std::string text = format_check_report(*d.model, r);
  bool bonds_agree = true;
  if (d.bonds) {
    std::string report;
    bonds_agree = check_bonds(d, report);
    text += report;
  }
  return py::make_tuple(text, r.identical() && bonds_agree);
}

}  // namespace

void expose_check(py::module_& m) {
  m.def("check", &check, py::arg("path"), py::arg("set") = py::dict(), py::arg("points") = 3,
        "the two-route check: (report text as `eomc check` prints it, True when the routes are identical)");
}

}  // namespace eomc::python
