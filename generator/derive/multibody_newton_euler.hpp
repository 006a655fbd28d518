// The Newton-Euler route for large motion: angular and linear velocities and accelerations carried
// from the ground out along the joints by the transport theorem (no energies, no differentiation
// of positions), each body's inertial force m a_G and moment I alpha + omega x I omega, and the
// balance of every joint's subtree projected on the joint's motion axes (about the joint point for
// a rotation), which eliminates the joint reactions. The reactions themselves follow from the
// same balances (the joint's force and moment on its child), as outputs.
#pragma once

#include "derive/multibody_kinematics.hpp"
#include "derive/multibody_system.hpp"
#include "derive/multibody_trig.hpp"

namespace eomc {

struct JointReaction {
  std::string joint;
  Vec3 force, moment;  // on the child, from the parent; moment about the joint point; global axes
};

struct MultibodyNewtonEuler {
  MultibodySystem system;
  // Of q, q', q'' and the inputs; the element tensions enter as the symbols `tensions`.
  std::vector<JointReaction> reactions;
  std::vector<GiNaC::symbol> tensions;  // one per element, in model order
};

MultibodyNewtonEuler multibody_newton_euler(const MultibodyKinematics& kin, const TrigForms& trig);

}  // namespace eomc
