// eomc modes: the modal analysis of analysis/modes as tables, CSV and JSON (sweeps: sweep_command).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/modes.hpp"
#include "commands/subcommands.hpp"
#include "commands/sweep_command.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"
#include "output/print_equations.hpp"

namespace eomc {

namespace {

std::string format_modes(const Model& model, const ModesReport& r) {
  std::string out = fmt::format("eomc modes {}{}: {} coordinates, {} zero mode(s) (|w^2| <= {:g} x max |w^2|), residual {:.1e}\n",
                                model.file, r.case_name.empty() ? "" : " [" + r.case_name + "]", r.coordinates.size(),
                                r.modes.zero_modes, r.modes.zero_tolerance, r.modes.residual);
  if (r.zero_names.known && r.modes.zero_modes > 0) {
    auto list = [](const std::vector<std::string>& v) { return v.empty() ? std::string("none") : fmt::format("{}", fmt::join(v, ", ")); };
    out += fmt::format("zero modes: {} rigid-body ({}), {} stiffness-free ({}){}\n", r.zero_names.rigid.size(), list(r.zero_names.rigid),
                       r.zero_names.stiffness_free.size(), list(r.zero_names.stiffness_free),
                       r.zero_names.unexplained > 0 ? fmt::format(", {} unnamed (a mechanism)", r.zero_names.unexplained) : "");
  }
  out += "\nundamped modes (K v = w^2 M v, v mass-normalized)\n";
  out += fmt::format("{:>4}  {:>12}  {:<40}  {}\n", "mode", "f (Hz)", "largest components of v", "kinetic energy by body");
  for (size_t j = 0; j < r.modes.undamped.size(); ++j) {
    const auto& m = r.modes.undamped[j];
    std::vector<size_t> idx(m.shape.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return std::fabs(m.shape[a]) > std::fabs(m.shape[b]); });
    std::string comps;
    for (size_t k = 0; k < std::min<size_t>(3, idx.size()); ++k)
      comps += fmt::format("{}{} {:+.3f}", k ? ", " : "", r.coordinates[idx[k]], m.shape[idx[k]]);
    std::vector<size_t> bi(r.bodies.size());
    for (size_t i = 0; i < bi.size(); ++i) bi[i] = i;
    std::sort(bi.begin(), bi.end(), [&](size_t a, size_t b) { return r.energy[j][a] > r.energy[j][b]; });
    std::string bodies;
    for (size_t k = 0; k < std::min<size_t>(3, bi.size()); ++k)
      if (r.energy[j][bi[k]] >= 0.005) bodies += fmt::format("{}{} {:.0f}%", k ? ", " : "", r.bodies[bi[k]], 100 * r.energy[j][bi[k]]);
    out += fmt::format("{:>4}  {:>12}  {:<40}  {}\n", j + 1, m.zero_mode ? "0 (zero)" : fmt::format("{:.4f}", m.frequency_hz), comps, bodies);
  }
  out += fmt::format("\ndamped eigenvalues of the state matrix (one per conjugate pair; parts below {:g} x max |lambda| shown as 0, "
                     "zero modes |lambda| <= {:g} x max |lambda| marked)\n",
                     rt::damped_noise_floor, std::sqrt(r.modes.zero_tolerance));
  out += fmt::format("{:>4}  {:>14}  {:>14}  {:>12}  {:>12}  {:>8}\n", "", "Re (1/s)", "Im (1/s)", "natural (Hz)", "damped (Hz)", "zeta");
  for (size_t j = 0; j < r.modes.damped.size(); ++j) {
    const auto& m = r.modes.damped[j];
    if (m.zero_mode) {
      out += fmt::format("{:>4}  {:>14}  {:>14}  {:>12}  {:>12}  {:>8}\n", j + 1, "0 (zero)", "0", "0", "0", "-");
      continue;
    }
    out += fmt::format("{:>4}  {:>14.6g}  {:>14.6g}  {:>12.4f}  {:>12.4f}  {:>8.4f}\n", j + 1, m.eigenvalue.real(), m.eigenvalue.imag(),
                       m.natural_hz, m.damped_hz, m.damping_ratio);
  }
  return out;
}

std::string modes_csv(const ModesReport& r) {
  std::string out = "mode,frequency_hz,eigenvalue,zero_mode";
  for (const auto& c : r.coordinates) out += ",v_" + c;
  for (const auto& b : r.bodies) out += ",energy_" + b;
  out += "\n";
  for (size_t j = 0; j < r.modes.undamped.size(); ++j) {
    const auto& m = r.modes.undamped[j];
    out += fmt::format("{},{:.10g},{:.10g},{}", j + 1, m.frequency_hz, m.eigenvalue, m.zero_mode ? 1 : 0);
    for (Eigen::Index i = 0; i < m.shape.size(); ++i) out += fmt::format(",{:.10g}", m.shape[i]);
    for (double e : r.energy[j]) out += fmt::format(",{:.6g}", e);
    out += "\n";
  }
  return out;
}

std::string damped_csv(const ModesReport& r) {
  std::string out = "mode,re,im,natural_hz,damped_hz,damping_ratio,zero_mode\n";
  for (size_t j = 0; j < r.modes.damped.size(); ++j) {
    const auto& m = r.modes.damped[j];
    out += fmt::format("{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{}\n", j + 1, m.eigenvalue.real(), m.eigenvalue.imag(), m.natural_hz,
                       m.damped_hz, m.damping_ratio, m.zero_mode ? 1 : 0);
  }
  return out;
}

std::string modes_json(const Model& model, const ModesReport& r) {
  std::string out = fmt::format("{{\n  \"model\": {},\n  \"case\": {},\n  \"zero_tolerance\": {},\n  \"zero_modes\": {},\n  \"residual\": {},\n",
                                json_string(model.name), json_string(r.case_name), r.modes.zero_tolerance, r.modes.zero_modes, r.modes.residual);
  if (r.zero_names.known)
    out += fmt::format("  \"rigid_body_modes\": {},\n  \"stiffness_free_modes\": {},\n", json_names(r.zero_names.rigid),
                       json_names(r.zero_names.stiffness_free));
  out += fmt::format("  \"coordinates\": {},\n  \"bodies\": {},\n  \"undamped\": [\n", json_names(r.coordinates), json_names(r.bodies));
  for (size_t j = 0; j < r.modes.undamped.size(); ++j) {
    const auto& m = r.modes.undamped[j];
    std::string shape, energy;
    for (Eigen::Index i = 0; i < m.shape.size(); ++i) shape += fmt::format("{}{}", i ? ", " : "", m.shape[i]);
    for (size_t b = 0; b < r.energy[j].size(); ++b) energy += fmt::format("{}{}", b ? ", " : "", r.energy[j][b]);
    out += fmt::format("    {{\"frequency_hz\": {}, \"eigenvalue\": {}, \"zero_mode\": {}, \"shape\": [{}], \"energy\": [{}]}}{}\n",
                       m.frequency_hz, m.eigenvalue, m.zero_mode ? "true" : "false", shape, energy,
                       j + 1 < r.modes.undamped.size() ? "," : "");
  }
  out += "  ],\n  \"damped\": [\n";
  for (size_t j = 0; j < r.modes.damped.size(); ++j) {
    const auto& m = r.modes.damped[j];
    out += fmt::format("    {{\"re\": {}, \"im\": {}, \"natural_hz\": {}, \"damped_hz\": {}, \"damping_ratio\": {}, \"zero_mode\": {}}}{}\n",
                       m.eigenvalue.real(), m.eigenvalue.imag(), m.natural_hz, m.damped_hz, m.damping_ratio, m.zero_mode ? "true" : "false",
                       j + 1 < r.modes.damped.size() ? "," : "");
  }
  return out + "  ]\n}\n";
}

struct ModesOptions {
  ModesRequest request;
  std::vector<std::string> sets, sweeps;
  std::string output_dir;
  SweepRequest sweep;  // its modes and min_hz; the rest from `request`
};

// Per scenario case (or once): prints the tables, writes CSV and JSON when -o is given.
int modes_command(const ModesOptions& o, std::ostream& out, std::ostream& err) {
  ModesRequest req = o.request;
  req.overrides = parse_overrides(o.sets);
  if (!o.sweeps.empty()) {
    if (!req.scenario_path.empty()) throw usage_error("--sweep", "--sweep and a scenario file cannot be combined");
    SweepRequest sweep = o.sweep;
    sweep.model_path = req.model_path;
    sweep.overrides = req.overrides;
    for (const auto& s : o.sweeps) sweep.axes.push_back(parse_sweep_axis(s));
    sweep.zero_tolerance = req.zero_tolerance;
    sweep.skip_check = req.skip_check;
    return sweep_command(sweep, o.output_dir.empty() ? default_output_dir(req.model_path) : o.output_dir, out, err);
  }
  const ModesRun run = run_modes(req, err);
  const Model& base = run.model;
  std::string text;
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  const std::filesystem::path dir = o.output_dir;
  for (const ModesReport& r : run.cases) {
    text += format_modes(base, r) + "\n";
    std::string stem = r.case_name.empty() ? "modes" : "modes_" + r.case_name;
    files.push_back({dir / (stem + ".csv"), modes_csv(r)});
    files.push_back({dir / (stem + "_damped.csv"), damped_csv(r)});
    files.push_back({dir / (stem + ".json"), modes_json(base, r)});
  }
  if (!o.output_dir.empty()) write_files_atomically(files);  // all or nothing, also on SIGINT/SIGTERM
  out << text << std::flush;
  return exit_ok;
}

}  // namespace

Subcommand add_modes_command(CLI::App& app) {
  auto o = std::make_shared<ModesOptions>();
  ModesRequest& r = o->request;
  CLI::App* modes = app.add_subcommand("modes", "natural frequencies, damping ratios, mode shapes and energy shares");
  modes->add_option("model", r.model_path, "model file (TOML)")->required();
  modes->add_option("scenario", r.scenario_path, "scenario file: one analysis per case (optional)");
  modes->add_option("-o,--output", o->output_dir, "also write modes*.csv and modes*.json into this directory");
  modes->add_option("--set", o->sets, "override a parameter: NAME=VALUE (repeatable)");
  modes->add_option("--zero-tolerance", r.zero_tolerance, "zero modes: |w^2| <= tolerance x max |w^2| (default 1e-10)");
  modes->add_flag("--skip-check", r.skip_check, "do not compare the two routes first");
  // The sweep (analysis/sweep.hpp): e.g. the shuttle's frequencies against the Booster level (Figure 6).
  modes->add_option("--sweep", o->sweeps,
                    "sweep a parameter: NAME=FROM:TO:N (N values, ends included; repeat to sweep several together, same N); "
                    "writes sweep.csv and sweep.svg into -o DIR (default out/<model>), progress on stderr");
  modes->add_option("--sweep-modes", o->sweep.modes, "frequencies per sweep point: the lowest elastic ones (default 8)");
  modes->add_option("--sweep-min-hz", o->sweep.min_hz, "leave out modes below this frequency, e.g. 5 for the shuttle's 1-3 Hz slosh modes (default 0)");
  modes->footer(
      "Sweep example (the shuttle report's Figure 6: Orbiter full, both Booster tanks from empty to full):\n"
      "  eomc modes models/shuttle.toml --set level5=0.983 --set level7=0.983 \\\n"
      "      --sweep level1=0:0.983:21 --sweep level3=0:0.983:21 --sweep-min-hz 5 -o out/shuttle\n"
      "Each topology (the items its 'when' conditions keep) is derived once and checked by both routes unless --skip-check; "
      "every point is evaluated exactly from it. A failing point stops the sweep, names the point and writes no file.");
  return {modes, [o](std::ostream& out, std::ostream& err) { return modes_command(*o, out, err); }};
}

}  // namespace eomc
