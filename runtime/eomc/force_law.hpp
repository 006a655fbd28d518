// Nonlinear force laws of springs, evaluated in double: the tension T (positive pulls the ends
// together) of elongation e (from the unstressed reference) and its rate, with both partial
// derivatives for exact Jacobians, and the switching functions where a law changes branch.
// Shared by the statics of the generator, the interpreted models and the emitted solvers.
#pragma once

#include <vector>

#include "eomc/expression_program.hpp"

namespace eomc::rt {

struct ForceLaw {
  enum class Kind { linear, contact, gap, progressive, asymmetric_damping, expression };
  Kind kind = Kind::linear;
  double k = 0, c = 0;  // the linear terms
  double clearance = 0;  // gap
  bool compression_side = true, tension_side = true;  // gap
  std::vector<double> coefficients;  // progressive: of e^2, e^3, ...
  double bound = 0, rebound = 0;     // asymmetric_damping: for e' < 0 and e' > 0
  // expression: T, dT/de and dT/de' as programs of the model's variables followed by e, e_dot.
  ExpressionProgram force, d_de, d_dedot;
  int switched_by = -1;  // index (among the laws) of the contact whose lift-off switches this off
};

struct LawValue {
  double T = 0, dT_de = 0, dT_dedot = 0;
};

// The law at (e, e'); `variables` has the model's variables and two free slots at the end
// (written here) for expression laws. On a switching surface (g = 0) it is the g >= 0 branch.
LawValue evaluate_law(const ForceLaw& law, double e, double edot, std::vector<double>& variables);

// Switching functions of a law at (e, e'), each > 0 on its engaged side: a contact's
// penetration -e, a gap's engagement e - clearance (tension side) and -e - clearance
// (compression side), asymmetric damping's rate e'. Returns how many it wrote (at most 2).
int law_switching_functions(const ForceLaw& law, double e, double edot, double* g);
// Their names, in the same order: "contact", "tension stop" and "compression stop", "rate".
std::vector<const char*> law_switching_names(const ForceLaw& law);

// Whether a contact law touches at (e): penetration >= 0.
inline bool in_contact(double e) { return -e >= 0; }

}  // namespace eomc::rt
