// A large-motion model derived: its positions, both routes, the energies, and the equations in
// the form that runs (MultibodyEquations), assembled from the Lagrange route in canonical form.
#pragma once

#include <memory>

#include "derive/multibody_equations.hpp"
#include "derive/multibody_kinematics.hpp"
#include "derive/multibody_lagrange.hpp"
#include "derive/multibody_linearization.hpp"
#include "derive/multibody_newton_euler.hpp"
#include "derive/multibody_trig.hpp"
#include "model/model_error.hpp"

namespace eomc {

struct MultibodyDerivation {
  std::unique_ptr<MultibodyKinematics> kinematics;
  std::unique_ptr<TrigForms> trig;
  MultibodySystem lagrange;
  MultibodyNewtonEuler newton;
  MultibodyEnergy energy;
  MultibodyEquations equations;
  MultibodyEquilibrium equilibrium;  // where the linear commands' system is taken
  std::unique_ptr<ModelError> no_linearization;  // why there is none, when there is none
};

std::unique_ptr<MultibodyDerivation> derive_multibody(const SymbolTable& symbols, const Kinematics& bodies);

// M q'' = f with f = velocity + gravity + sum over springs of -T_e (L dL/dq)_e / L_e + loads,
// T_e = k (L - length) + c L'; outputs: each body's G, each spring's length and tension, the
// energies, and each joint's reaction on its child.
MultibodyEquations multibody_equations(const SymbolTable& symbols, const MultibodyDerivation& d);

}  // namespace eomc
