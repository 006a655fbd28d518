// The Python module eomc: derive, check, modes and simulate as functions returning NumPy arrays,
// mirroring the command's subcommands; model errors raise eomc.ModelError with file, line, column.
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <ginac/version.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "check/check_derivation.hpp"
#include "check/route_check.hpp"
#include "analysis/modes.hpp"
#include "analysis/simulation.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"

namespace py = pybind11;

namespace {

using Overrides = std::map<std::string, GiNaC::numeric>;

// `set` ({name: number}) as exact overrides: a float by its shortest decimal text (repr), as the
// command reads `--set NAME=VALUE`. A name that is not a plain parameter of the model: KeyError.
Overrides overrides_for(const eomc::Model& model, const py::dict& set) {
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
      out[name] = eomc::exact_rational(text);
    } catch (...) {
      throw py::value_error(fmt::format("set['{}']: '{}' is not a finite decimal number", name, text));
    }
  }
  return out;
}

Overrides overrides_for(const std::string& path, const py::dict& set) {
  if (set.empty()) return {};
  return overrides_for(eomc::load_model(path), set);
}

Eigen::MatrixXd numeric(const GiNaC::matrix& m) { return eomc::to_eigen(m); }

// The derivation without the GIL (it touches no Python object), so other threads run meanwhile.
eomc::Derivation derive_without_gil(eomc::Model model, const Overrides& o) {
  py::gil_scoped_release nogil;
  return eomc::derive_model(std::move(model), o);
}

py::dict derive(const std::string& path, const py::dict& set, bool check) {
  eomc::Model model = eomc::load_model(path);
  Overrides o = overrides_for(model, set);
  eomc::Derivation d = derive_without_gil(std::move(model), o);
  if (check) {  // as `eomc print`: equations whose routes disagree are refused (exit_code 4)
    py::gil_scoped_release nogil;
    eomc::require_identical_routes(d);
  }
  const eomc::SolvedSystem& s = d.solved;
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
  return r;
}

py::tuple check(const std::string& path, const py::dict& set, int points) {
  eomc::Model model = eomc::load_model(path);
  Overrides o = overrides_for(model, set);
  eomc::Derivation d = derive_without_gil(std::move(model), o);
  eomc::CheckReport r = [&] {
    py::gil_scoped_release nogil;
    return eomc::check(d, points);
  }();
  std::string text = eomc::format_check_report(*d.model, r);
  bool bonds_agree = true;
  if (d.bonds) {
    std::string report;
    bonds_agree = eomc::check_bonds(d, report);
    text += report;
  }
  return py::make_tuple(text, r.identical() && bonds_agree);
}

py::dict modes(const std::string& path, const py::dict& set, double zero_tolerance) {
  eomc::Model model = eomc::load_model(path);
  Overrides o = overrides_for(model, set);
  eomc::Derivation d = derive_without_gil(std::move(model), o);
  eomc::ModesReport m = eomc::analyse_modes(d, zero_tolerance);
  const auto& u = m.modes.undamped;
  const Eigen::Index n = static_cast<Eigen::Index>(m.coordinates.size()), k = static_cast<Eigen::Index>(u.size());
  Eigen::VectorXd freq(k), omega2(k);
  Eigen::MatrixXd shapes(n, k);
  std::vector<bool> zero;
  for (Eigen::Index j = 0; j < k; ++j) {
    freq[j] = u[static_cast<size_t>(j)].frequency_hz;
    omega2[j] = u[static_cast<size_t>(j)].eigenvalue;
    shapes.col(j) = u[static_cast<size_t>(j)].shape;
    zero.push_back(u[static_cast<size_t>(j)].zero_mode);
  }
  const auto& dm = m.modes.damped;
  Eigen::VectorXd natural(static_cast<Eigen::Index>(dm.size())), damped(natural.size()), zeta(natural.size());
  Eigen::VectorXcd lambda(natural.size());
  for (size_t j = 0; j < dm.size(); ++j) {
    natural[static_cast<Eigen::Index>(j)] = dm[j].natural_hz;
    damped[static_cast<Eigen::Index>(j)] = dm[j].damped_hz;
    zeta[static_cast<Eigen::Index>(j)] = dm[j].damping_ratio;
    lambda[static_cast<Eigen::Index>(j)] = dm[j].eigenvalue;
  }
  py::dict r;
  r["coordinates"] = m.coordinates;
  r["frequencies_hz"] = freq;
  r["omega_squared"] = omega2;
  r["shapes"] = shapes;  // mass-normalized, one column per mode, ascending frequency
  r["zero_mode"] = zero;
  r["zero_modes"] = m.modes.zero_modes;
  r["zero_mode_names"] = m.zero_names.rigid;
  r["stiffness_free"] = m.zero_names.stiffness_free;
  r["damped_eigenvalues"] = lambda;
  r["natural_hz"] = natural;
  r["damped_hz"] = damped;
  r["damping_ratios"] = zeta;
  r["energy_bodies"] = m.bodies;
  r["energy_shares"] = m.energy;  // per undamped mode, per body
  r["residual"] = m.modes.residual;
  return r;
}

py::dict simulate(const std::string& path, const std::string& scenario, const py::dict& set, const std::string& method,
                  double step, bool skip_check) {
  eomc::SimulateRequest req;
  req.model_path = path;
  req.scenario_path = scenario;
  req.overrides = overrides_for(path, set);
  req.method = method;
  req.step = step;
  req.skip_check = skip_check;
  std::ostringstream err;
  std::vector<eomc::CaseRun> runs;
  {
    py::gil_scoped_release nogil;
    runs = eomc::run_scenario(req, err);
  }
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

PYBIND11_MODULE(eomc, m) {
  m.doc() = "eomc, the equations-of-motion compiler: derive, check, modes and simulate a model file";
  m.attr("__version__") = EOMC_VERSION;
  m.attr("ginac_version") = fmt::format("{}.{}.{}", GINACLIB_MAJOR_VERSION, GINACLIB_MINOR_VERSION, GINACLIB_MICRO_VERSION);

  // eomc.ModelError(Exception): str() is the one-line diagnostic; file, line, column, message
  // and exit_code (the command's) are attributes.
  // The class is kept alive for the life of the process (never released at interpreter exit).
  static PyObject* model_error = py::exception<eomc::ModelError>(m, "ModelError", PyExc_Exception).inc_ref().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const eomc::ModelError& e) {
      py::object exc = py::handle(model_error)(e.diagnostic());
      exc.attr("file") = e.where().file;
      exc.attr("line") = e.where().line;
      exc.attr("column") = e.where().column;
      exc.attr("message") = std::string(e.what());
      exc.attr("exit_code") = e.exit_code();
      PyErr_SetObject(model_error, exc.ptr());
    }
  });

  m.def("derive", &derive, py::arg("path"), py::arg("set") = py::dict(), py::arg("check") = true,
        "the equations of motion at the model's parameter values (and the overrides in `set`): a dict with M, C, K, "
        "B_y, B_ydot, B_F and G (q'' = G [q; q'; y; y'; F]) as arrays, 'rows' and 'columns' naming each, as "
        "`eomc print --format json`; like the command it runs the two-route check first unless check=False");
  m.def("check", &check, py::arg("path"), py::arg("set") = py::dict(), py::arg("points") = 3,
        "the two-route check: (report text as `eomc check` prints it, True when the routes are identical)");
  m.def("modes", &modes, py::arg("path"), py::arg("set") = py::dict(), py::arg("zero_tolerance") = 1e-10,
        "natural frequencies, mass-normalized shapes, zero modes, damped eigenvalues and damping ratios");
  m.def("simulate", &simulate, py::arg("path"), py::arg("scenario"), py::arg("set") = py::dict(), py::arg("method") = "",
        py::arg("step") = 0.0, py::arg("skip_check") = false,
        "runs every case of the scenario: {case: {'t', 'columns', 'values', 'method'}}, as `eomc simulate` writes them");
}
