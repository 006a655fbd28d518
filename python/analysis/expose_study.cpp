// eomc.study: analysis/study.hpp, one scenario case over Monte Carlo draws or a grid of points.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "analysis/study.hpp"

namespace eomc::python {

namespace {

// {name: (distribution, a, b)} as the command's NAME=DISTRIBUTION:A:B, parsed by the library.
std::vector<ParameterDraw> draws_of(const py::dict& draws) {
  std::vector<ParameterDraw> out;
  for (const auto& [key, value] : draws) {
    const std::string name = py::str(key);
    const std::string what = fmt::format("draws['{}']", name);
    if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) || py::len(value) != 3)
      throw py::type_error(fmt::format("{}: expected (distribution, a, b), got {}", what, std::string(py::repr(value))));
    const py::sequence t = py::reinterpret_borrow<py::sequence>(value);
    out.push_back(parse_draw(fmt::format("{}={}:{}:{}", name, std::string(py::str(t[0])), number_text(t[1], what), number_text(t[2], what))));
  }
  return out;
}

py::array_t<double> table(const std::vector<std::vector<double>>& rows, size_t cols) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(cols)});
  auto v = a.mutable_unchecked<2>();
  for (size_t k = 0; k < rows.size(); ++k)
    for (size_t j = 0; j < cols; ++j) v(static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(j)) = rows[k][j];
  return a;
}

py::dict study(const std::filesystem::path& path, const std::filesystem::path& scenario, const std::vector<std::string>& statistics,
               const py::dict& draws, int samples, std::uint64_t seed, const py::dict& sweep, const std::string& case_name,
               const py::dict& set, const std::string& method, std::optional<double> step, int threads, bool skip_check) {
  StudyRequest req;
  SimulateRequest& sim = req.simulate;
  sim.model_path = path.string();
  sim.scenario_path = scenario.string();
  sim.overrides = overrides_for(sim.model_path, set);
  sim.method = method;
  sim.step = step;
  sim.only_case = case_name;
  sim.skip_check = skip_check;
  req.draws = draws_of(draws);
  req.samples = samples;
  req.seed = seed;
  req.sweep = sweep_axes(sweep);
  for (const std::string& s : statistics) req.statistics.push_back(parse_statistic(s));
  req.threads = threads;
  std::ostringstream err;
  StudyResult r;
  {
    py::gil_scoped_release nogil;
    r = run_study(req, err);
  }
  warn(err.str());
  py::dict summary;
  for (size_t s = 0; s < r.summaries.size(); ++s) {
    const rt::Summary& m = r.summaries[s];
    py::dict d;
    d["mean"] = m.mean;
    d["std"] = m.std;  // sample standard deviation (n - 1)
    d["min"] = m.min;
    d["p5"] = m.p5;
    d["p50"] = m.p50;
    d["p95"] = m.p95;
    d["max"] = m.max;
    summary[py::str(r.statistic_labels[s])] = d;
  }
  py::dict out;
  out["case"] = r.case_name;
  out["parameter_names"] = r.parameter_names;
  out["statistic_labels"] = r.statistic_labels;
  out["parameters"] = table(r.parameters, r.parameter_names.size());    // per point, per parameter
  out["statistics"] = table(r.statistics, r.statistic_labels.size());  // per point, per statistic
  out["summary"] = summary;
  out["topologies"] = r.topologies;
  return out;
}

}  // namespace

void expose_study(py::module_& m) {
  m.def("study", &study, py::arg("path"), py::arg("scenario"), py::arg("statistics"), py::arg("draws") = py::dict(), py::arg("samples") = 0,
        py::arg("seed") = 1, py::arg("sweep") = py::dict(), py::arg("case") = "", py::arg("set") = py::dict(), py::arg("method") = "",
        py::arg("step") = py::none(), py::arg("threads") = 0, py::arg("skip_check") = false,
        "one scenario case over Monte Carlo draws {name: (distribution, a, b)} or a grid {name: (from, to, points)}: per-point "
        "parameters and statistics and their summary, as `eomc simulate --draw/--sweep --stat`");
}

}  // namespace eomc::python
