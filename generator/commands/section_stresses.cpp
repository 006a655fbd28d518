// Beam section stresses for simulate: section force rows, their stresses, units and peaks.
#include "commands/section_stresses.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "commands/road_file.hpp"
#include "derive/solve.hpp"
#include "model/beam_sections.hpp"
#include "model/model_error.hpp"
#include "output/print_equations.hpp"

namespace eomc {

StressUnit stress_unit(const Model& model) {
  std::string force, length = model_length_unit(model);
  bool kg = false;
  std::stringstream ss(model.units);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    tok.erase(0, tok.find_first_not_of(" \t"));
    tok.erase(tok.find_last_not_of(" \t") + 1);
    if (force.empty() && (tok == "lb" || tok == "lbf" || tok == "kip" || tok == "N" || tok == "kN")) force = tok == "lbf" ? "lb" : tok;
    kg = kg || tok == "kg";
  }
  if (force.empty() && kg && length == "m") force = "N";  // kg m / s^2
  StressUnit u;
  if (force.empty() || length.empty()) {
    u.name = fmt::format("force/length^2 of the model's units ({})", model.units.empty() ? "not stated" : model.units);
    return u;
  }
  u.name = fmt::format("{}/{}^2", force, length);
  if (force == "lb" && length == "ft") u.also = "psi", u.also_per_unit = 1.0 / 144;
  if (force == "kip" && length == "ft") u.also = "ksi", u.also_per_unit = 1.0 / 144;
  if (force == "N" && length == "m") u.also = "MPa", u.also_per_unit = 1e-6;
  if (force == "kN" && length == "m") u.also = "MPa", u.also_per_unit = 1e-3;
  return u;
}

rt::SectionStress SectionEndRows::at(const Eigen::VectorXd& w) const {
  return rt::section_stress(section, axial.dot(w), m1.dot(w), m2.dot(w), torque.dot(w));
}

std::vector<std::string> StressOutputs::columns() const {
  std::vector<std::string> out;
  for (const auto& e : ends) {
    std::string p = e.element + "." + e.end + ".";
    out.push_back(p + "sigma_b");
    out.push_back(p + "tau");
    if (e.section.area > 0) out.push_back(p + "sigma_axial");
    out.push_back(p + "von_mises");
  }
  return out;
}

void StressOutputs::append(const Eigen::VectorXd& w, std::vector<double>& row) const {
  for (const auto& e : ends) {
    rt::SectionStress s = e.at(w);
    row.push_back(s.sigma_b);
    row.push_back(s.tau);
    if (e.section.area > 0) row.push_back(s.sigma_axial);
    row.push_back(s.von_mises);
  }
}

StressOutputs stress_outputs(const Derivation& d, const SolvedInteractions& forces, const SourceLoc& asked_at) {
  StressOutputs out;
  out.unit = stress_unit(*d.model);
  const Element* first_without = nullptr;
  Eigen::MatrixXd Z;
  const auto interactions_end = forces.unknowns.begin() + static_cast<long>(forces.n_interactions);
  auto row_of = [&](const std::string& name) -> Eigen::RowVectorXd {
    auto it = std::find(forces.unknowns.begin(), interactions_end, name);
    if (it == interactions_end) internal_bug(fmt::format("section force '{}' is not an interaction unknown", name));
    if (Z.size() == 0) Z = to_eigen(forces.Z);
    return Z.row(it - forces.unknowns.begin());
  };
  static const char* letters = "XYZ";
  for (const auto& e : d.model->elements) {
    const Beam* b = std::get_if<Beam>(&e.kind);
    if (!b) continue;
    if (!b->section) {
      ++out.without_section;
      if (!first_without) first_without = &e;
      continue;
    }
    rt::SectionProperties props = evaluate_beam_section(*d.symbols, d.symbols->parameter_values(), e, *b->section);
    const int a = b->axis.index;
    const double sign = b->axis.sign;
    int j1 = -1, j2 = -1;
    for (int j = 0; j < 3; ++j)
      if (j != a) (j1 < 0 ? j1 : j2) = j;
    for (const char* end : {"root", "tip"}) {
      auto F = [&](int i) { return row_of(fmt::format("{}.{}.F{}", e.name, end, letters[i])); };
      auto M = [&](int i) { return row_of(fmt::format("{}.{}.M{}", e.name, end, letters[i])); };
      SectionEndRows r;
      r.element = e.name;
      r.end = end;
      r.section = props;
      r.assumed = b->section->assumed;
      // The section carries minus the load on each body: at the tip end it is pulled by -F along
      // +axis, at the root end by -F along -axis, so tension is -F.e at the tip and F.e at the root.
      const bool tip = std::string(end) == "tip";
      r.axial = (tip ? -sign : sign) * F(a);
      r.m1 = M(j1);
      r.m2 = M(j2);
      r.torque = sign * M(a);
      out.ends.push_back(std::move(r));
    }
  }
  if (out.ends.empty()) {
    if (first_without)
      throw ModelError(first_without->loc, fmt::format("stresses were asked for, but beam element '{}' (like every beam of the model) has "
                                                       "no 'section' (a tube: section = {{ shape = \"tube\", outer_diameter = ..., wall = "
                                                       "... }}, or {{ I = ..., J = ..., c = ... }})",
                                                       first_without->name));
    throw ModelError(asked_at, fmt::format("stresses were asked for, but model '{}' has no beam section (kind = \"beam\" with a 'section')",
                                           d.model->name));
  }
  return out;
}

std::vector<PeakStress> peak_stresses(const StressOutputs& s, const std::vector<std::string>& columns,
                                      const std::vector<std::vector<double>>& rows) {
  std::vector<PeakStress> peaks;
  auto column = [&](const std::string& name) {
    auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) internal_bug("stress column '" + name + "' is missing");
    return static_cast<size_t>(it - columns.begin()) + 1;  // rows start with t
  };
  for (const auto& e : s.ends) {
    if (peaks.empty() || peaks.back().element != e.element) peaks.push_back({e.element, e.end, -1, 0, 0, 0, e.assumed});
    PeakStress& p = peaks.back();
    const std::string prefix = e.element + "." + e.end + ".";
    const size_t vm = column(prefix + "von_mises"), sb = column(prefix + "sigma_b"), tau = column(prefix + "tau");
    for (const auto& row : rows)
      if (row[vm] > p.von_mises) p = {e.element, e.end, row[vm], row[0], row[sb], row[tau], e.assumed};
  }
  for (auto& p : peaks) p.von_mises = std::max(p.von_mises, 0.0);
  return peaks;
}

std::string peak_stress_line(const PeakStress& p, const StressUnit& unit) {
  std::string also = unit.also.empty() ? "" : fmt::format(" ({:.6g} {})", p.von_mises * unit.also_per_unit, unit.also);
  return fmt::format("peak von Mises of {}: {:.6g} {}{} at the {}, t = {:.6g} s (sigma_b {:.6g}, tau {:.6g})", p.element, p.von_mises,
                     unit.name, also, p.end, p.t, p.sigma_b, p.tau);
}

std::string stress_summary_text(const StressUnit& unit, const std::vector<PeakStress>& peaks, const std::string& json_path) {
  std::string out = fmt::format("stresses in {}, peaks over the CSV rows (output_every = 1 for every step); von Mises = "
                                "sqrt((sigma_b + |sigma_axial|)^2 + 3 tau^2) at the outer fibre, transverse shear neglected -> {}\n",
                                unit.name, json_path);
  std::vector<std::pair<std::string, std::string>> assumed;  // reason, its sections
  for (const auto& p : peaks) {
    if (!p.assumed) continue;
    auto it = std::find_if(assumed.begin(), assumed.end(), [&](const auto& a) { return a.first == *p.assumed; });
    if (it == assumed.end()) assumed.push_back({*p.assumed, "'" + p.element + "'"});
    else it->second += ", '" + p.element + "'";
  }
  for (const auto& [reason, sections] : assumed) out += fmt::format("  section of {} assumed: {}\n", sections, reason);
  return out;
}

std::string peak_stresses_json(const std::string& model_name, const StressUnit& unit, const std::vector<CasePeakStresses>& cases) {
  std::string out = fmt::format(
      "{{\n  \"model\": {},\n  \"unit\": {},\n  \"also\": {},\n  \"also_per_unit\": {:.17g},\n"
      "  \"combination\": {},\n  \"cases\": [\n",
      json_string(model_name), json_string(unit.name), json_string(unit.also), unit.also_per_unit,
      json_string("von_mises = sqrt((sigma_b + |sigma_axial|)^2 + 3 tau^2) at the outer fibre where bending and axial stress add; "
                  "transverse shear neglected; peak over the CSV rows"));
  for (size_t k = 0; k < cases.size(); ++k) {
    out += fmt::format("    {{\"case\": {}, \"sections\": [\n", json_string(cases[k].case_name));
    const auto& peaks = cases[k].peaks;
    for (size_t i = 0; i < peaks.size(); ++i) {
      const PeakStress& p = peaks[i];
      out += fmt::format("      {{\"element\": {}, \"end\": {}, \"t\": {:.17g}, \"von_mises\": {:.17g}, \"sigma_b\": {:.17g}, "
                         "\"tau\": {:.17g}",
                         json_string(p.element), json_string(p.end), p.t, p.von_mises, p.sigma_b, p.tau);
      if (!unit.also.empty()) out += fmt::format(", \"von_mises_also\": {:.17g}", p.von_mises * unit.also_per_unit);
      if (p.assumed) out += fmt::format(", \"assumed\": {}", json_string(*p.assumed));
      out += i + 1 < peaks.size() ? "},\n" : "}\n";
    }
    out += k + 1 < cases.size() ? "    ]},\n" : "    ]}\n";
  }
  return out + "  ]\n}\n";
}

SolvedInteractions interactions_as_values(const std::vector<std::string>& names) {
  SolvedInteractions z;
  z.unknowns = names;
  z.n_interactions = names.size();
  z.Z = GiNaC::matrix(static_cast<unsigned>(names.size()), static_cast<unsigned>(names.size()));
  for (unsigned i = 0; i < names.size(); ++i) z.Z(i, i) = 1;
  return z;
}

}  // namespace eomc
