// The large-motion proof: the Lagrange and Newton-Euler routes' M(q) and every part of f (velocity
// terms, gravity, each element's column, each load's) compared entry by entry, then the solved
// accelerations at random states. Each entry is proved at the first level that decides it:
//   1 exact identity of canonical forms (polynomials in s_i, c_i reduced by s^2 + c^2 = 1) while
//     the expanded difference stays within a size budget;
//   2 exact evaluation at random rational points (parameters near the model's, angles on the unit
//     circle as s = 2t/(1+t^2), c = (1-t^2)/(1+t^2), coordinates, rates and inputs rational);
//   3 where radicals enter (a derived parameter or an axis with a square root), 40-digit floats:
//     agreement to 1e-30 relative, reported as agreement, not identity.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "derive/multibody_system.hpp"
#include "derive/multibody_trig.hpp"
#include "model/symbols.hpp"

namespace eomc {

struct MultibodyDifference {
  std::string part;  // "M", "velocity terms", "gravity", "element 'spring'", "load 'push'"
  std::string row, column;  // the coordinate of the equation; of the column of M
  GiNaC::ex lagrange, newton;
  SourceLoc loc;  // the element's or load's line (none for M, velocity terms, gravity)
};

struct MultibodyCheckReport {
  size_t entries = 0;
  std::array<size_t, 4> proved_at{0, 0, 0, 0};  // entries decided at levels 1, 2, 3
  size_t points = 0;                             // random points per level-2/3 entry
  size_t states = 0;                             // random states for the solved accelerations
  double max_acceleration_difference = 0;        // relative, over the states
  std::vector<MultibodyDifference> differences;
  bool identical() const { return differences.empty(); }
};

MultibodyCheckReport check_multibody_routes(const SymbolTable& symbols, const TrigForms& trig, const MultibodySystem& lagrange,
                                            const MultibodySystem& newton, int points = 2, size_t max_terms = 20000);

std::string format_multibody_report(const Model& model, const MultibodyCheckReport& report);

}  // namespace eomc
