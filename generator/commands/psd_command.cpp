// eomc psd: the road response spectra of analysis/psd as an RMS table, CSV, JSON and SVG.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/psd.hpp"
#include "commands/subcommands.hpp"
#include "eomc/svg_plot.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"
#include "output/print_equations.hpp"

namespace eomc {

namespace {

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", v[i]);
  return "[" + s + "]";
}

// The unit of an output from its coordinate's unit ("ft" -> "ft/s^2" for x3''); empty when the
// model gives none or the output is no coordinate.
std::string output_unit(const PsdRun& run, std::string name) {
  int primes = 0;
  while (!name.empty() && name.back() == '\'') name.pop_back(), ++primes;
  auto it = run.coordinate_units.find(name);
  if (it == run.coordinate_units.end() || it->second.empty()) return {};
  return it->second + (primes == 0 ? "" : primes == 1 ? "/s" : "/s^2");
}

std::string road_summary(const PsdRun& run, double speed, const std::string& model_unit) {
  const RoadFile& r = run.road;
  std::string psd = !r.road_class.empty()
                        ? fmt::format("ISO 8608 class {} (Gd(n0) = {:.6g} {}^3 at n0 = {:.6g} cycles/{}, w = {}{})", r.road_class, r.psd.gd0,
                                      r.length_unit, r.psd.n0, r.length_unit, r.psd.waviness,
                                      r.psd.cutoff > 0 ? fmt::format(", cut-off n_c = {} cycles/{}", r.psd.cutoff, r.length_unit) : "")
                        : fmt::format("PSD table of {} points, n = {:g} to {:g} cycles per length unit", r.psd.n.size(), r.psd.n.front(), r.psd.n.back());
  std::string tracks = r.coherence.kind == rt::TrackCoherence::Kind::identical     ? "identical"
                       : r.coherence.kind == rt::TrackCoherence::Kind::independent ? "independent"
                                                                                  : "linked by a coherence table";
  const std::string unit = model_unit.empty() ? "length units" : model_unit;
  return fmt::format("road: {}; tracks {}; speed {} {}/s", psd, tracks, speed, unit);
}

struct PsdOptions {
  PsdRequest request;
  std::vector<std::string> sets;
  std::string output_dir;
};

// Runs, prints the RMS table, writes DIR/psd.csv, psd.json, psd.svg.
int psd_command(const PsdOptions& o, std::ostream& out, std::ostream& err) {
  PsdRequest req = o.request;
  req.overrides = parse_overrides(o.sets);
  if (req.outputs.empty() && req.comfort.empty()) throw usage_error("--output", "name at least one --output or --comfort");
  PsdRun run = run_psd(req, err);
  const auto& outputs = run.model.outputs;
  const auto& sp = run.spectra;
  // CSV: the road PSD of one track and each output's PSD (its square unit per Hz).
  std::string csv = "frequency_hz,road_psd";
  for (const auto& o : outputs) csv += "," + o;
  for (const auto& c : run.comfort) csv += fmt::format(",{}:{}", c.output, c.weighting == rt::ComfortWeighting::Wk ? "Wk" : "Wd");
  csv += "\n";
  std::vector<std::vector<double>> weights;
  for (const auto& c : run.comfort) weights.push_back(rt::comfort_weighting_magnitudes(c.weighting, sp.frequencies_hz));
  for (size_t k = 0; k < sp.frequencies_hz.size(); ++k) {
    if (sp.S[k].size() == 0) continue;
    csv += fmt::format("{:.10g},{:.10g}", sp.frequencies_hz[k], sp.input_psd[k]);
    for (size_t o = 0; o < outputs.size(); ++o) csv += fmt::format(",{:.10g}", sp.S[k](static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(o)).real());
    for (size_t c = 0; c < run.comfort.size(); ++c) {
      auto o = std::find(outputs.begin(), outputs.end(), run.comfort[c].output) - outputs.begin();
      csv += fmt::format(",{:.10g}", sp.S[k](o, o).real() * weights[c][k] * weights[c][k]);
    }
    csv += "\n";
  }
  std::string json = fmt::format("{{\n  \"model\": {},\n  \"road\": {},\n  \"speed\": {},\n  \"band_hz\": [{}, {}],\n  \"natural_frequencies_hz\": {},\n"
                                 "  \"singular_frequencies_hz\": {},\n  \"rms\": {{",
                                 json_string(run.model_name),
                                 json_string(req.road_path), req.speed, req.from, req.to, numbers(run.natural_hz), numbers(sp.singular_hz));
  for (size_t o = 0; o < outputs.size(); ++o) json += fmt::format("{}{}: {}", o ? ", " : "", json_string(outputs[o]), run.rms[o]);
  json += "},\n  \"comfort\": [";
  for (size_t c = 0; c < run.comfort.size(); ++c)
    json += fmt::format("{}{{\"output\": {}, \"axis\": \"{}\", \"weighting\": \"{}\", \"k\": {}, \"weighted_rms\": {}}}", c ? ", " : "",
                        json_string(run.comfort[c].output), run.comfort[c].axis,
                        run.comfort[c].weighting == rt::ComfortWeighting::Wk ? "Wk" : "Wd", run.comfort[c].k, run.weighted_rms[c]);
  json += fmt::format("],\n  \"vibration_total_value\": {}\n}}\n", run.total_value);

  rt::Figure fig;
  fig.title = fmt::format("{}: response PSDs over the road at {} length units/s (dashed: undamped natural frequencies)",
                          std::filesystem::path(req.model_path).stem().string(), req.speed);
  for (size_t o = 0; o < outputs.size(); ++o) {
    rt::Panel p;
    p.title = fmt::format("{}: RMS {:.4g} over {}-{} Hz", outputs[o], run.rms[o], req.from, req.to);
    p.x_label = "f (Hz)";
    const std::string unit = output_unit(run, outputs[o]);
    p.y_label = unit.empty() ? "PSD ((model units)^2/Hz)" : fmt::format("PSD (({})^2/Hz)", unit);
    p.log_x = p.log_y = true;
    p.x_markers = run.natural_hz;
    rt::Series s{outputs[o], {}, {}, ""};
    for (size_t k = 0; k < sp.frequencies_hz.size(); ++k) {
      s.x.push_back(sp.frequencies_hz[k]);
      s.y.push_back(sp.S[k].size() ? sp.S[k](static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(o)).real() : std::nan(""));
    }
    p.series.push_back(std::move(s));
    fig.panels.push_back(std::move(p));
  }
  fig.panel_height = 300;
  std::filesystem::path dir = o.output_dir.empty() ? default_output_dir(req.model_path, "psd") : o.output_dir;
  std::vector<std::pair<std::filesystem::path, std::string>> files = {
      {dir / "psd.csv", csv}, {dir / "psd.json", json}, {dir / "psd.svg", rt::render_svg(fig)}};
  for (const auto& [path, t] : files) write_file_atomically(path, t);

  std::string text = fmt::format("eomc psd {} over {}\n{}\nRMS over {} to {} Hz ({} log-spaced frequencies):\n", req.model_path, req.road_path,
                                 road_summary(run, req.speed, run.length_unit), req.from, req.to, sp.frequencies_hz.size());
  for (size_t o = 0; o < outputs.size(); ++o) text += fmt::format("  {:<32} {:.6g}\n", outputs[o], run.rms[o]);
  if (!run.comfort.empty()) {
    text += "ISO 2631-1 weighted RMS:\n";
    for (size_t c = 0; c < run.comfort.size(); ++c)
      text += fmt::format("  {:<32} {:.6g}{} ({} axis, {}, k = {})\n", run.comfort[c].output, run.weighted_rms[c],
                          run.meters_per_unit > 0 && run.meters_per_unit != 1
                              ? fmt::format(" = {:.4g} m/s^2", run.weighted_rms[c] * run.meters_per_unit)
                              : std::string(),
                          run.comfort[c].axis, run.comfort[c].weighting == rt::ComfortWeighting::Wk ? "Wk" : "Wd", run.comfort[c].k);
    if (run.comfort.size() > 1) text += fmt::format("  vibration total value a_v = {:.6g}\n", run.total_value);
  }
  out << text;
  for (const auto& f : files) out << "wrote " << f.first.string() << "\n";
  out << std::flush;
  return exit_ok;
}

}  // namespace

Subcommand add_psd_command(CLI::App& app) {
  auto o = std::make_shared<PsdOptions>();
  PsdRequest& r = o->request;
  CLI::App* psd = app.add_subcommand("psd", "response PSDs and RMS over a random road (ISO 8608 or a table), ISO 2631-1 ride comfort");
  psd->add_option("model", r.model_path, "model file (TOML)")->required();
  psd->add_option("road", r.road_path, "road file (TOML): the PSD, the tracks and the wheels")->required();
  psd->add_option("--speed", r.speed, "vehicle speed (model length unit per second, > 0)")->required();
  psd->add_option("--output", r.outputs, "x, x', x'', an interaction force or a road input (repeatable)");
  psd->add_option("--comfort", r.comfort, "ISO 2631-1 weighted RMS of an acceleration: NAME''=AXIS, AXIS z (Wk) or x, y (Wd) (repeatable)");
  psd->add_option("--from", r.from, "lower end of the band (Hz, default 0.5)");
  psd->add_option("--to", r.to, "upper end of the band (Hz, default 50)");
  psd->add_option("--points", r.points, "log-spaced frequencies over the band (default 1000)");
  psd->add_option("-o,--output-dir", o->output_dir, "output directory (default out/<model>/psd)");
  psd->add_option("--set", o->sets, "override a parameter: NAME=VALUE (repeatable)");
  psd->add_flag("--skip-check", r.skip_check, "do not compare the two routes first");
  return {psd, [o](std::ostream& out, std::ostream& err) { return psd_command(*o, out, err); }};
}

}  // namespace eomc
