// eomc.statics: analysis/statics.hpp, the static equilibrium under gravity and its rows.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <sstream>

#include "analysis/statics.hpp"

namespace eomc::python {

namespace {

py::dict statics(const std::filesystem::path& path, const py::dict& set, bool skip_check) {
  StaticsRequest req;
  req.model_path = path.string();
  req.overrides = overrides_for(req.model_path, set);
  req.skip_check = skip_check;
  std::ostringstream err;
  StaticsReport r;
  {
    py::gil_scoped_release nogil;
    r = run_statics(req, err);
  }
  warn(err.str());
  py::list rows;
  for (const StaticsRow& row : r.rows) rows.append(py::make_tuple(row.kind, row.name, row.value, row.note));
  py::dict out;
  out["model"] = r.model_name;
  out["gravity"] = r.gravity;
  out["nonlinear"] = r.nonlinear;  // false: no gravity, no force laws, no rows
  out["rows"] = rows;              // (kind, name, value, note) as `eomc statics --format csv` lists them
  return out;
}

}  // namespace

void expose_statics(py::module_& m) {
  m.def("statics", &statics, py::arg("path"), py::arg("set") = py::dict(), py::arg("skip_check") = false,
        "the static equilibrium under gravity: {'model', 'gravity', 'nonlinear', 'rows': [(kind, name, value, note)]}");
}

}  // namespace eomc::python
