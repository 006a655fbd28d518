// eomc.derive: derive/pipeline.hpp, the solved system as NumPy arrays with named rows and columns,
// and the symbolic matrices as LaTeX (output/print_equations.hpp) for a notebook.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "check/check_derivation.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "model/load_model.hpp"
#include "output/print_equations.hpp"

namespace eomc::python {

namespace {

Eigen::MatrixXd numeric(const GiNaC::matrix& m) { return to_eigen(m); }

py::dict derive(const std::filesystem::path& path, const py::dict& set, bool check) {
  Model model = load_model(path.string());
  Overrides o = overrides_for(model, set);
  Derivation d = derive_without_gil(std::move(model), o);
  // Its matrices would be the linearization, not the model's equations M(q) q'' = f: refused
  // until the Python side carries M(q) and f (eomc check, print and simulate take the model).
  require_small_motion(d, "eomc.derive");
  if (check) {  // as `eomc print`: equations whose routes disagree are refused (exit_code 4)
    py::gil_scoped_release nogil;
    require_identical_routes(d);
  }
  const SolvedSystem& s = d.solved;
  const size_t n = s.n(), ny = s.road_inputs.size(), nf = s.load_inputs.size();
  std::vector<std::string> g_cols(2 * n + 2 * ny + nf), g_rows;
  for (size_t j = 0; j < n; ++j) {
    g_cols[s.col_x(j)] = s.coordinates[j];
    g_cols[s.col_v(j)] = s.coordinates[j] + "_dot";
    g_rows.push_back(s.coordinates[j] + "_ddot");
  }
  for (size_t k = 0; k < ny; ++k) {
    g_cols[s.col_y(k)] = s.road_inputs[k];
    g_cols[s.col_ydot(k)] = s.road_inputs[k] + "_dot";
  }
  for (size_t k = 0; k < nf; ++k) g_cols[s.col_load(k)] = s.load_inputs[k];
  py::dict r, rows, cols;
  r["model"] = d.model->name;
  r["file"] = d.model->file;
  r["units"] = d.model->units;
  r["coordinates"] = s.coordinates;
  r["road_inputs"] = s.road_inputs;
  r["load_inputs"] = s.load_inputs;
  auto put = [&](const char* name, const GiNaC::matrix& m, const std::vector<std::string>& rn, const std::vector<std::string>& cn) {
    r[name] = numeric(m);
    rows[name] = rn;
    cols[name] = cn;
  };
  put("M", s.M, s.coordinates, s.coordinates);
  put("C", s.C, s.coordinates, s.coordinates);
  put("K", s.K, s.coordinates, s.coordinates);
  put("B_y", s.B_road, s.coordinates, s.road_inputs);
  put("B_ydot", s.B_road_rate, s.coordinates, s.road_inputs);
  put("B_F", s.B_load, s.coordinates, s.load_inputs);
  put("G", s.G, g_rows, g_cols);
  r["rows"] = rows;
  r["columns"] = cols;
  r["latex"] = latex_display(d.lagrange);  // the symbolic matrices, for _repr_latex_
  return r;
}

}  // namespace

void expose_pipeline(py::module_& m) {
  m.def("derive", &derive, py::arg("path"), py::arg("set") = py::dict(), py::arg("check") = true,
        "the equations of motion at the model's parameter values (and the overrides in `set`): a dict with M, C, K, "
        "B_y, B_ydot, B_F and G (q'' = G [q; q'; y; y'; F]) as arrays, 'rows' and 'columns' naming each, as "
        "`eomc print --format json`; like the command it runs the two-route check first unless check=False");
}

}  // namespace eomc::python
