// eomc.frf: analysis/frequency_response.hpp, H(j w) from named inputs to named outputs per case.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <complex>
#include <limits>
#include <optional>
#include <sstream>

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "analysis/frequency_response.hpp"

namespace eomc::python {

namespace {

py::list frf(const std::filesystem::path& path, const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
             double from_hz, double to_hz, int points, bool log, const std::optional<std::filesystem::path>& scenario, const py::dict& set,
             bool skip_check) {
  FrfRequest req;
  req.model_path = path.string();
  req.scenario_path = scenario ? scenario->string() : "";
  req.overrides = overrides_for(req.model_path, set);
  req.inputs = inputs;
  req.outputs = outputs;
  req.from = from_hz;
  req.to = to_hz;
  req.points = points;
  req.log = log;
  req.skip_check = skip_check;
  std::ostringstream err;
  FrfRun run;
  {
    py::gil_scoped_release nogil;
    run = run_frf(req, err);
  }
  warn(err.str());
  py::list cases;
  for (const FrfCase& c : run.cases) {
    const auto nf = static_cast<py::ssize_t>(c.points.size()), p = static_cast<py::ssize_t>(c.model.outputs.size()),
               m = static_cast<py::ssize_t>(c.model.inputs.size());
    // H[k, o, i]: output o per unit input i at frequency k; NaN where the dynamic stiffness is
    // singular (the command leaves those rows out of its files).
    py::array_t<std::complex<double>> H({nf, p, m});
    py::array_t<double> f(nf);
    py::array_t<bool> singular(nf);
    auto h = H.mutable_unchecked<3>();
    auto fv = f.mutable_unchecked<1>();
    auto sv = singular.mutable_unchecked<1>();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (py::ssize_t k = 0; k < nf; ++k) {
      const rt::FrequencyPoint& pt = c.points[static_cast<size_t>(k)];
      fv(k) = pt.frequency_hz;
      sv(k) = pt.singular;
      for (py::ssize_t o = 0; o < p; ++o)
        for (py::ssize_t i = 0; i < m; ++i) h(k, o, i) = pt.singular ? std::complex<double>(nan, nan) : pt.H(o, i);
    }
    py::dict d;
    d["model"] = run.model.name;
    d["case"] = c.name;
    d["coordinates"] = c.coordinates;
    d["inputs"] = c.model.inputs;
    d["outputs"] = c.model.outputs;
    d["frequencies_hz"] = f;
    d["singular"] = singular;
    d["H"] = H;
    d["natural_hz"] = array_of(c.natural_hz);
    cases.append(d);
  }
  return cases;
}

}  // namespace

void expose_frequency_response(py::module_& m) {
  m.def("frf", &frf, py::arg("path"), py::arg("inputs"), py::arg("outputs"), py::arg("from_hz"), py::arg("to_hz"), py::arg("points") = 200,
        py::arg("log") = false, py::arg("scenario") = py::none(), py::arg("set") = py::dict(), py::arg("skip_check") = false,
        "frequency responses per case: [{'case', 'inputs', 'outputs', 'frequencies_hz', 'singular', 'H' (f x outputs x inputs), "
        "'natural_hz'}], as `eomc frf` computes them");
}

}  // namespace eomc::python
