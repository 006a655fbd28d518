// Road response spectra: road cross-spectra through the frequency responses, RMS and ride comfort.
#include "analysis/psd.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "analysis/frequency_response.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"

namespace eomc {

ComfortAxis parse_comfort(const std::string& text) {
  auto eq = text.find('=');
  ComfortAxis c;
  std::string axis = eq == std::string::npos ? "" : text.substr(eq + 1);
  c.output = text.substr(0, eq);
  if (eq == std::string::npos || c.output.empty() || axis.size() != 1 || std::string("xyz").find(axis[0]) == std::string::npos)
    throw usage_error("--comfort", fmt::format("expected OUTPUT=AXIS with AXIS x, y or z (e.g. x3''=z), got '{}'", text));
  if (!c.output.ends_with("''"))
    throw usage_error("--comfort", fmt::format("'{}': ride comfort weights an acceleration (a coordinate followed by '')", c.output));
  c.axis = axis[0];
  c.weighting = c.axis == 'z' ? rt::ComfortWeighting::Wk : rt::ComfortWeighting::Wd;
  c.k = c.axis == 'z' ? 1.0 : 1.4;
  return c;
}

PsdRun run_psd(const PsdRequest& req, std::ostream& err) {
  if (!(req.speed > 0) || !std::isfinite(req.speed))
    throw usage_error("--speed", fmt::format("the speed must be positive (model length unit per second), got {}", req.speed));
  std::vector<double> grid = checked_grid(req.from, req.to, req.points, true);
  PsdRun run;
  for (const auto& c : req.comfort) run.comfort.push_back(parse_comfort(c));
  std::vector<std::string> outputs = req.outputs;
  for (const auto& c : run.comfort)
    if (std::find(outputs.begin(), outputs.end(), c.output) == outputs.end()) outputs.push_back(c.output);
  Derivation d = derive_model_file(req.model_path, req.overrides);
  require_small_motion(d, "psd");
  if (req.skip_check) err << "eomc: warning: --skip-check: the two routes were not compared\n";
  else require_identical_routes(d, 2);
  run.road = load_road(req.road_path, *d.model, *d.symbols);
  std::vector<std::string> inputs;
  for (const auto& w : run.road.wheels) inputs.push_back(w.input);
  run.model = frequency_model(d, inputs, outputs, req.road_path + " [wheels]");
  require_spectra_fit(grid.size(), std::max(outputs.size(), inputs.size()), std::max(outputs.size(), inputs.size()));
  run.excitation.psd = run.road.psd;
  run.excitation.coherence = run.road.coherence;
  run.excitation.speed = req.speed;
  for (size_t k = 0; k < run.road.wheels.size(); ++k)
    run.excitation.wheels.push_back({static_cast<int>(k), run.road.wheels[k].track, run.road.wheels[k].distance});
  run.spectra = rt::response_spectra(run.model, run.excitation, grid);
  for (double f : run.spectra.singular_hz)
    err << fmt::format("eomc psd: warning: {} Hz: the dynamic stiffness is singular; the point is left out of the spectra and the RMS\n", f);
  for (Eigen::Index o = 0; o < static_cast<Eigen::Index>(outputs.size()); ++o) run.rms.push_back(rt::spectral_rms(run.spectra, o));
  std::vector<double> ks;
  for (const auto& c : run.comfort) {
    auto o = std::find(outputs.begin(), outputs.end(), c.output) - outputs.begin();
    run.weighted_rms.push_back(rt::spectral_rms(run.spectra, o, rt::comfort_weighting_magnitudes(c.weighting, grid)));
    ks.push_back(c.k);
  }
  run.total_value = rt::vibration_total_value(ks, run.weighted_rms);
  // No infinity or NaN leaves the analysis: the first names the output and the frequency.
  for (size_t k = 0; k < run.spectra.frequencies_hz.size(); ++k) {
    const Eigen::MatrixXcd& S = run.spectra.S[k];
    for (Eigen::Index o = 0; o < S.rows(); ++o)
      if (!std::isfinite(S(o, o).real()) || !std::isfinite(run.spectra.input_psd[k]))
        throw ModelError({req.road_path, 0, 0},
                         fmt::format("the PSD of output '{}' is not finite at {} Hz (road PSD {}): the road's PSD or the speed overflows "
                                     "the response; nothing written",
                                     outputs[static_cast<size_t>(o)], run.spectra.frequencies_hz[k], run.spectra.input_psd[k]),
                         exit_run_failed);
  }
  for (size_t o = 0; o < outputs.size(); ++o)
    if (!std::isfinite(run.rms[o]))
      throw ModelError({req.road_path, 0, 0}, fmt::format("the RMS of output '{}' is not finite; nothing written", outputs[o]), exit_run_failed);
  if (!std::isfinite(run.total_value))
    throw ModelError({req.road_path, 0, 0}, "the vibration total value is not finite; nothing written", exit_run_failed);
  run.natural_hz = natural_frequencies_hz(d);
  run.model_name = d.model->name;
  run.length_unit = model_length_unit(*d.model);
  for (const auto& c : d.model->coordinates) run.coordinate_units[c.name] = c.unit;
  run.meters_per_unit = rt::meters_per_length_unit(run.length_unit);
  return run;
}

}  // namespace eomc
