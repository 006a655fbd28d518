// Stress outputs of simulate: each beam section end's bending, torsion and von Mises stress as
// a function of the state and inputs, from the Newton-Euler section forces and the sections.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "derive/newton_euler_route.hpp"
#include "derive/pipeline.hpp"
#include "eomc/section_stress.hpp"
#include "model/model_ir.hpp"

namespace eomc {

// The unit of a stress in the model's units: force / length^2, the force being the first of
// lb, lbf, kip, N, kN among [model] units (kg with m: N) and the length model_length_unit().
// `also`: the customary unit beside it, value = model value * also_per_unit (psi from lb/ft^2,
// MPa from N/m^2), empty when there is none.
struct StressUnit {
  std::string name;  // "lb/ft^2"; "force/length^2 of the model's units" when unknown
  std::string also;  // "psi"
  double also_per_unit = 0;
};
StressUnit stress_unit(const Model& model);

// One section end: linear rows over w = [x; v; u] of the axial force (tension positive), the
// two bending moment components and the torque, and the section at the case's parameters.
struct SectionEndRows {
  std::string element, end;  // end: "root" or "tip"
  rt::SectionProperties section;
  std::optional<std::string> assumed;
  Eigen::RowVectorXd axial, m1, m2, torque;
  rt::SectionStress at(const Eigen::VectorXd& w) const;
};

struct StressOutputs {
  std::vector<SectionEndRows> ends;  // model order, root before tip
  StressUnit unit;
  size_t without_section = 0;        // beam elements that have no section (no stresses)
  // Per end: <element>.<end>.sigma_b, .tau, .sigma_axial (with an area), .von_mises.
  std::vector<std::string> columns() const;
  void append(const Eigen::VectorXd& w, std::vector<double>& row) const;
};

// The stress rows of every beam section with a cross-section. `forces`: the interaction system
// solved at the case's parameters (its unknowns "<beam>.root.FX" .. "<beam>.tip.MZ" are the
// loads on the root's and the tip's body; the section carries their negatives). Throws
// ModelError at `asked_at` (or at the first beam without a section) when the model has no beam
// with a section.
StressOutputs stress_outputs(const Derivation& d, const SolvedInteractions& forces, const SourceLoc& asked_at);
// Interactions that are the given values themselves (Z = I): stress rows over a vector of
// interaction forces in total, for a nonlinear run or a run under gravity (static plus dynamic).
SolvedInteractions interactions_as_values(const std::vector<std::string>& names);

// The largest von Mises stress of each section over a run's rows (t first, then `columns`),
// with the end and the time where it occurs (the first such row).
struct PeakStress {
  std::string element, end;
  double von_mises = 0, t = 0, sigma_b = 0, tau = 0;
  std::optional<std::string> assumed;
};
std::vector<PeakStress> peak_stresses(const StressOutputs& s, const std::vector<std::string>& columns,
                                      const std::vector<std::vector<double>>& rows);

}  // namespace eomc
