// The modes command: modal analysis of the derived system, tables, CSV and JSON.
#include "commands/modes_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "check/sanity_checks.hpp"
#include "commands/scenario.hpp"
#include "derive/solve.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"
#include "output/print_equations.hpp"

namespace eomc {

ModesReport analyse_modes(const Derivation& d, double zero_tolerance) {
  return analyse_modes(d, d.solved, d.symbols->parameter_values(), zero_tolerance);
}

ModesReport analyse_modes(const Derivation& d, const SolvedSystem& solved, const GiNaC::exmap& values, double zero_tolerance) {
  ModesReport r;
  r.modes = rt::modal_analysis(to_eigen(solved.M), to_eigen(solved.C), to_eigen(solved.K), zero_tolerance);
  r.coordinates = solved.coordinates;
  // The body mass matrices are over all the model's coordinates; the mode shapes only over the
  // dynamic ones (massless coordinates condensed, and they carry no mass): pick those rows.
  std::vector<unsigned> dynamic;
  std::vector<std::string> all = d.symbols->coordinate_names();
  for (const auto& c : solved.coordinates)
    dynamic.push_back(static_cast<unsigned>(std::find(all.begin(), all.end(), c) - all.begin()));
  std::vector<Eigen::MatrixXd> parts;
  for (const auto& p : d.newton.parts) {
    if (p.kind != "body") continue;
    r.bodies.push_back(p.name);
    GiNaC::matrix m(static_cast<unsigned>(dynamic.size()), static_cast<unsigned>(dynamic.size()));
    const LinearSystem share = p.contribution();
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) m(i, j) = share.M(dynamic[i], dynamic[j]).subs(values).evalf();
    parts.push_back(to_eigen(m));
  }
  for (const auto& mode : r.modes.undamped) r.energy.push_back(rt::energy_shares(mode.shape, parts));
  Eigen::MatrixXd zero(static_cast<Eigen::Index>(r.coordinates.size()), r.modes.zero_modes);
  for (int k = 0, c = 0; k < static_cast<int>(r.modes.undamped.size()); ++k)
    if (r.modes.undamped[k].zero_mode) zero.col(c++) = r.modes.undamped[k].shape;
  r.zero_names = name_zero_modes(d, solved, values, to_eigen(solved.K), zero);
  return r;
}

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

namespace {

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

}  // namespace

int modes_command(const ModesRequest& req, std::ostream& out, std::ostream& err) {
  Model base = load_model(req.model_path);
  const auto cases = parameter_cases(req.scenario_path, base, req.overrides);
  std::string text;
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  if (req.skip_check) err << "eomc: warning: --skip-check: the two routes were not compared\n";
  for (const auto& [name, overrides] : cases) {
    Derivation d = derive_model(base, overrides);
    std::ostringstream warnings;
    report_sanity_warnings(d, warnings, req.zero_tolerance);
    if (!warnings.str().empty()) err << (name.empty() ? "" : fmt::format("eomc modes [{}]:\n", name)) << warnings.str();
    if (!req.skip_check) require_identical_routes(d, 2);
    ModesReport r = analyse_modes(d, req.zero_tolerance);
    r.case_name = name;
    text += format_modes(base, r) + "\n";
    std::string stem = name.empty() ? "modes" : "modes_" + name;
    std::filesystem::path dir = req.output_dir;
    files.push_back({dir / (stem + ".csv"), modes_csv(r)});
    files.push_back({dir / (stem + "_damped.csv"), damped_csv(r)});
    files.push_back({dir / (stem + ".json"), modes_json(base, r)});
  }
  if (!req.output_dir.empty()) {
    write_files_atomically(files);  // all or nothing, also on SIGINT/SIGTERM
  }
  out << text << std::flush;
  return exit_ok;
}

}  // namespace eomc
