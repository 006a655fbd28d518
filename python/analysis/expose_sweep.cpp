// eomc.sweep: analysis/sweep.hpp, the modal analysis over swept parameters.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "analysis/sweep.hpp"
#include "model/model_error.hpp"

namespace eomc::python {

// Parsed by the library as the command's NAME=FROM:TO:N, so the same values are refused the same
// way (a UsageError); numbers by their exact text.
std::vector<SweepAxis> sweep_axes(const py::dict& axes) {
  std::vector<SweepAxis> out;
  for (const auto& [key, value] : axes) {
    const std::string name = py::str(key);
    const std::string what = fmt::format("sweep['{}']", name);
    if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) || py::len(value) != 3)
      throw py::type_error(fmt::format("{}: expected (from, to, points), got {}", what, std::string(py::repr(value))));
    const py::sequence t = py::reinterpret_borrow<py::sequence>(value);
    const std::string points = std::string(py::str(py::module_::import("operator").attr("index")(t[2])));
    out.push_back(parse_sweep_axis(fmt::format("{}={}:{}:{}", name, number_text(t[0], what), number_text(t[1], what), points)));
  }
  return out;
}

namespace {

py::dict sweep(const std::filesystem::path& path, const py::dict& axes, int modes, double min_hz, const py::dict& set,
               double zero_tolerance, bool skip_check) {
  SweepRequest req;
  req.model_path = path.string();
  req.overrides = overrides_for(req.model_path, set);
  req.axes = sweep_axes(axes);
  if (req.axes.empty()) throw usage_error("sweep", "name at least one parameter to sweep: {name: (from, to, points)}");
  req.modes = modes;
  req.min_hz = min_hz;
  req.zero_tolerance = zero_tolerance;
  req.skip_check = skip_check;
  std::ostringstream err;  // the per-point progress lines
  SweepResult r;
  {
    py::gil_scoped_release nogil;
    r = run_sweep(req, err);
  }
  warn(err.str());
  const auto n = static_cast<py::ssize_t>(r.points.size()), na = static_cast<py::ssize_t>(req.axes.size()),
             nm = static_cast<py::ssize_t>(std::max(modes, 0));
  // values[k, a]: axis a at point k; frequencies[k, j]: the (j+1)-th lowest elastic frequency at
  // or above min_hz, NaN where a point has fewer (an empty cell in the command's sweep.csv).
  py::array_t<double> values({n, na}), freq({n, nm});
  auto v = values.mutable_unchecked<2>();
  auto f = freq.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const SweepPoint& pt = r.points[static_cast<size_t>(k)];
    for (py::ssize_t a = 0; a < na; ++a) v(k, a) = pt.values[static_cast<size_t>(a)];
    for (py::ssize_t j = 0; j < nm; ++j)
      f(k, j) = j < static_cast<py::ssize_t>(pt.frequencies.size()) ? pt.frequencies[static_cast<size_t>(j)]
                                                                    : std::numeric_limits<double>::quiet_NaN();
  }
  std::vector<std::string> names;
  for (const SweepAxis& a : req.axes) names.push_back(a.name);
  py::dict out;
  out["model"] = r.model.name;
  out["parameter_names"] = names;
  out["values"] = values;
  out["frequencies_hz"] = freq;
  out["topologies"] = r.topologies;
  out["seconds"] = r.seconds;
  return out;
}

}  // namespace

void expose_sweep(py::module_& m) {
  m.def("sweep", &sweep, py::arg("path"), py::arg("axes"), py::arg("modes") = 8, py::arg("min_hz") = 0.0, py::arg("set") = py::dict(),
        py::arg("zero_tolerance") = 1e-10, py::arg("skip_check") = false,
        "the lowest elastic natural frequencies over swept parameters {name: (from, to, points)}, as `eomc modes --sweep`");
}

}  // namespace eomc::python
