// eomc.simulate: analysis/simulation.hpp, every case of a scenario as NumPy arrays.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <optional>
#include <sstream>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "analysis/simulation.hpp"

namespace eomc::python {

namespace {

py::dict simulate(const std::filesystem::path& path, const std::filesystem::path& scenario, const py::dict& set, const std::string& method,
                  std::optional<double> step, bool skip_check) {
  SimulateRequest req;
  req.model_path = path.string();
  req.scenario_path = scenario.string();
  req.overrides = overrides_for(path.string(), set);
  req.method = method;
  req.step = step;
  req.skip_check = skip_check;
  std::ostringstream err;
  std::vector<CaseRun> runs;
  {
    py::gil_scoped_release nogil;
    runs = run_scenario(req, err);
  }
  warn(err.str());
  py::dict r;
  for (const auto& run : runs) {
    const Eigen::Index rows = static_cast<Eigen::Index>(run.rows.size()), cols = static_cast<Eigen::Index>(run.columns.size());
    Eigen::VectorXd t(rows);
    Eigen::MatrixXd values(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i) {
      const auto& row = run.rows[static_cast<size_t>(i)];
      t[i] = row[0];
      for (Eigen::Index j = 0; j < cols; ++j) values(i, j) = row[static_cast<size_t>(j) + 1];
    }
    py::dict c;
    c["method"] = run.method;
    c["t"] = t;
    c["columns"] = run.columns;
    c["values"] = values;  // one row per sample, one column per output
    r[py::str(run.name)] = c;
  }
  return r;
}

}  // namespace

void expose_simulation(py::module_& m) {
  m.def("simulate", &simulate, py::arg("path"), py::arg("scenario"), py::arg("set") = py::dict(), py::arg("method") = "",
        py::arg("step") = py::none(), py::arg("skip_check") = false,
        "runs every case of the scenario: {case: {'t', 'columns', 'values', 'method'}}, as `eomc simulate` writes them; "
        "step (s), when given, overrides the scenario's and must be positive and finite");
}

}  // namespace eomc::python
