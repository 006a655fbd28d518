// The derivation in one place: load -> conditions -> bonds -> symbols -> kinematics ->
// Lagrange route -> solve -> Newton-Euler route. The check of its result is check/check_derivation.hpp.
#pragma once

#include <memory>
#include <string>

#include "derive/bonds.hpp"
#include "derive/force_laws.hpp"
#include "derive/kinematics.hpp"
#include "derive/lagrange_route.hpp"
#include "derive/linear_system.hpp"
#include "derive/multibody_derivation.hpp"
#include "derive/newton_euler_route.hpp"
#include "model/model_ir.hpp"
#include "model/symbols.hpp"

namespace eomc {

// Everything derived from one model file. Owns the model so that symbols can refer to it.
struct Derivation {
  // For a model with [bonds]: the geometric stage and W; `model` is then the model rewritten in
  // the generalized coordinates.
  std::unique_ptr<BondReduction> bonds;
  std::unique_ptr<Model> model;
  std::unique_ptr<SymbolTable> symbols;
  std::unique_ptr<Kinematics> kinematics;
  Energies energies;
  LinearSystem lagrange;
  NewtonEulerResult newton;
  // A model with gravity or nonlinear springs: the routes' own systems, with the weight and the
  // tensions as load columns (what the check compares; what a nonlinear run integrates), the
  // static equilibrium and the tangents. `lagrange` and `newton` above are then the system
  // linearized about that equilibrium, which every linear command uses.
  struct Nonlinear {
    std::vector<NonlinearElement> elements;
    LinearSystem lagrange;
    NewtonEulerResult newton;
    StaticEquilibrium statics;
    std::vector<LawTangent> tangents;
  };
  std::unique_ptr<Nonlinear> nonlinear;
  // The system at the model's parameter values, solved for the accelerations. Solving is
  // part of deriving: a model whose mass matrix is singular is rejected by every command.
  SolvedSystem solved;
  // A large-motion model ([model] motion = "large"): its routes and equations M(q) q'' = f.
  // The small-motion members above are then empty; commands that need them refuse the model.
  std::unique_ptr<MultibodyDerivation> multibody;
};

// Refuses a large-motion model whose linearization failed (no static equilibrium found), in a
// command that works on the linear system.
void require_linear_system(const Derivation& d);
// Refuses a large-motion model in a command that works on small-motion models only.
void require_small_motion(const Derivation& d, const char* command);

// Runs both routes on a model file. Throws ModelError on a user's mistake. `overrides`
// replaces parameter values (exact) before anything is evaluated.
Derivation derive_model_file(const std::string& path, const std::map<std::string, GiNaC::numeric>& overrides = {});
Derivation derive_model(Model model, const std::map<std::string, GiNaC::numeric>& overrides = {});

}  // namespace eomc
