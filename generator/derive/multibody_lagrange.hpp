// The Lagrange route for large motion: velocities by differentiating the positions, the kinetic
// energy T of every body, the potential of gravity, the virtual work of elements and loads, and
// Lagrange's equation d/dt(dT/dq') - dT/dq = Q, split as M(q) q'' = velocity + gravity + ....
#pragma once

#include "derive/multibody_kinematics.hpp"
#include "derive/multibody_system.hpp"
#include "derive/multibody_trig.hpp"

namespace eomc {

struct MultibodyEnergy {
  GiNaC::ex T;  // kinetic, of q and q'
  GiNaC::ex V;  // potential of gravity (from the reference configuration) and of the springs
};

MultibodySystem multibody_lagrange(const MultibodyKinematics& kin, const TrigForms& trig, MultibodyEnergy* energy = nullptr);

// The parsed gravity vector (zero without [model] gravity).
Vec3 gravity_vector(const SymbolTable& symbols);
// A load's force and moment (zero without one) in the ground's axes, of the parameters and inputs.
struct LoadVectors {
  Vec3 force, moment;
};
LoadVectors load_vectors(const SymbolTable& symbols, const Load& load);
// A spring's free length: its `length`, else its ends' distance at reference.
GiNaC::ex free_length(const MultibodyKinematics& kin, const Element& e, const Spring& s);
// The stiffness and damping of a large-motion spring.
GiNaC::ex spring_stiffness(const SymbolTable& symbols, const Element& e, const Spring& s);
GiNaC::ex spring_damping(const SymbolTable& symbols, const Element& e, const Spring& s);

}  // namespace eomc
