// A large-motion model linearized about its static equilibrium q* (q' = 0, inputs 0):
//   M(q*) dq'' + C dq' + K dq = B_F dF,  K = -df/dq, C = -df/dq', B_F = df/dF at q*,
// the linear system that modes and frequency responses work on (the "third route": it must equal
// a small-motion model of the same mechanism). q* = 0 when the reference configuration is an
// equilibrium (then every entry is exact); else Newton's method from the reference.
#pragma once

#include <vector>

#include "derive/linear_system.hpp"
#include "derive/multibody_equations.hpp"
#include "derive/multibody_trig.hpp"
#include "model/symbols.hpp"

namespace eomc {

struct MultibodyEquilibrium {
  std::vector<GiNaC::numeric> q;  // exact zeros at the reference; else doubles
  bool at_reference = true;
  int iterations = 0;
};

// Throws ModelError (located at the model's gravity, or the file) when Newton does not converge.
MultibodyEquilibrium multibody_equilibrium(const SymbolTable& symbols, const TrigForms& trig, const MultibodyEquations& eq,
                                          const GiNaC::exmap& values);

LinearSystem multibody_linearization(const SymbolTable& symbols, const TrigForms& trig, const MultibodyEquations& eq,
                                     const MultibodyEquilibrium& at, const GiNaC::exmap& values);

}  // namespace eomc
