// eomc.psd: analysis/psd.hpp, response PSDs and RMS over a random road, ISO 2631-1 comfort.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <limits>
#include <sstream>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "analysis/psd.hpp"
#include "model/model_error.hpp"

namespace eomc::python {

namespace {

const char* weighting_name(rt::ComfortWeighting w) { return w == rt::ComfortWeighting::Wk ? "Wk" : "Wd"; }

py::dict psd(const std::filesystem::path& path, const std::filesystem::path& road, double speed, const std::vector<std::string>& outputs,
             const std::vector<std::string>& comfort, double from_hz, double to_hz, int points, const py::dict& set, bool skip_check) {
  PsdRequest req;
  req.model_path = path.string();
  req.road_path = road.string();
  req.overrides = overrides_for(req.model_path, set);
  req.outputs = outputs;
  req.comfort = comfort;
  req.speed = speed;
  req.from = from_hz;
  req.to = to_hz;
  req.points = points;
  req.skip_check = skip_check;
  if (req.outputs.empty() && req.comfort.empty()) throw usage_error("outputs", "name at least one output or comfort axis");
  std::ostringstream err;
  PsdRun run;
  {
    py::gil_scoped_release nogil;
    run = run_psd(req, err);
  }
  warn(err.str());
  const rt::SpectralResult& sp = run.spectra;
  const std::vector<std::string>& names = run.model.outputs;  // the requested outputs, then comfort outputs not among them
  const auto nf = static_cast<py::ssize_t>(sp.frequencies_hz.size()), p = static_cast<py::ssize_t>(names.size()),
             nc = static_cast<py::ssize_t>(run.comfort.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // The auto-spectra S_oo (the command's psd.csv columns) and, per comfort axis, the weighted one
  // S_oo |W(f)|^2; NaN at a singular frequency (left out of the command's CSV).
  py::array_t<double> S({nf, p}), weighted({nf, nc});
  auto s = S.mutable_unchecked<2>();
  auto w = weighted.mutable_unchecked<2>();
  std::vector<std::vector<double>> weights;
  std::vector<Eigen::Index> comfort_output;
  for (const ComfortAxis& c : run.comfort) {
    weights.push_back(rt::comfort_weighting_magnitudes(c.weighting, sp.frequencies_hz));
    comfort_output.push_back(std::find(names.begin(), names.end(), c.output) - names.begin());
  }
  for (py::ssize_t k = 0; k < nf; ++k) {
    const Eigen::MatrixXcd& Sk = sp.S[static_cast<size_t>(k)];
    for (py::ssize_t o = 0; o < p; ++o) s(k, o) = Sk.size() ? Sk(o, o).real() : nan;
    for (py::ssize_t c = 0; c < nc; ++c) {
      const double g = weights[static_cast<size_t>(c)][static_cast<size_t>(k)];
      w(k, c) = Sk.size() ? Sk(comfort_output[static_cast<size_t>(c)], comfort_output[static_cast<size_t>(c)]).real() * g * g : nan;
    }
  }
  py::list axes;
  for (size_t c = 0; c < run.comfort.size(); ++c) {
    py::dict a;
    a["output"] = run.comfort[c].output;
    a["axis"] = std::string(1, run.comfort[c].axis);
    a["weighting"] = weighting_name(run.comfort[c].weighting);
    a["k"] = run.comfort[c].k;
    a["weighted_rms"] = run.weighted_rms[c];
    axes.append(a);
  }
  py::dict rms;
  for (size_t o = 0; o < names.size(); ++o) rms[py::str(names[o])] = run.rms[o];
  py::dict r;
  r["model"] = run.model_name;
  r["road"] = req.road_path;
  r["road_class"] = run.road.road_class;  // "A".."H", empty for a PSD table
  r["speed"] = req.speed;
  r["band_hz"] = py::make_tuple(req.from, req.to);
  r["outputs"] = names;
  r["frequencies_hz"] = array_of(sp.frequencies_hz);
  r["road_psd"] = array_of(sp.input_psd);  // one track's temporal PSD
  r["psd"] = S;
  r["weighted_psd"] = weighted;
  r["rms"] = rms;
  r["comfort"] = axes;
  r["vibration_total_value"] = run.total_value;
  r["natural_hz"] = array_of(run.natural_hz);
  r["singular_hz"] = array_of(sp.singular_hz);
  r["length_unit"] = run.length_unit;
  r["meters_per_unit"] = run.meters_per_unit;
  return r;
}

}  // namespace

void expose_psd(py::module_& m) {
  m.def("psd", &psd, py::arg("path"), py::arg("road"), py::arg("speed"), py::arg("outputs") = std::vector<std::string>{},
        py::arg("comfort") = std::vector<std::string>{}, py::arg("from_hz") = 0.5, py::arg("to_hz") = 50.0, py::arg("points") = 1000,
        py::arg("set") = py::dict(), py::arg("skip_check") = false,
        "response PSDs and RMS over a random road at a speed, with ISO 2631-1 weighted comfort, as `eomc psd` computes them");
}

}  // namespace eomc::python
