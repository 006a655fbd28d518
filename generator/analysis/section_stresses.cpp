// Beam section stresses for simulate: section force rows, their stresses, units and peaks.
#include "analysis/section_stresses.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "analysis/road_file.hpp"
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

SolvedInteractions interactions_as_values(const std::vector<std::string>& names) {
  SolvedInteractions z;
  z.unknowns = names;
  z.n_interactions = names.size();
  z.Z = GiNaC::matrix(static_cast<unsigned>(names.size()), static_cast<unsigned>(names.size()));
  for (unsigned i = 0; i < names.size(); ++i) z.Z(i, i) = 1;
  return z;
}

}  // namespace eomc
