// The whole flow in one place: load -> symbols -> kinematics -> Lagrange route -> solve.
#pragma once

#include <memory>
#include <string>

#include "bonds.hpp"
#include "kinematics.hpp"
#include "lagrange_route.hpp"
#include "linear_system.hpp"
#include "newton_euler_route.hpp"
#include "route_check.hpp"
#include "model_ir.hpp"
#include "symbols.hpp"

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
  // The system at the model's parameter values, solved for the accelerations. Solving is
  // part of deriving: a model whose mass matrix is singular is rejected by every command.
  SolvedSystem solved;
};

// Runs both routes on a model file. Throws ModelError on a user's mistake. `overrides`
// replaces parameter values (exact) before anything is evaluated.
Derivation derive_model_file(const std::string& path, const std::map<std::string, GiNaC::numeric>& overrides = {});
Derivation derive_model(Model model, const std::map<std::string, GiNaC::numeric>& overrides = {});

// The two-route check of a derivation.
CheckReport check(const Derivation& d, int points = 3);

// For a model with bonds: W^T E W, W^T D W, W^T U W and W^T F (eq 3.1) compared with the
// generalized Lagrange matrices; `report` is a few lines for 'eomc check'. True when all agree.
bool check_bonds(const Derivation& d, std::string& report);

// Refuses a derivation whose routes disagree: ModelError with exit code 4 that points at
// 'eomc check'. Commands that offer --skip-check call it unless told not to.
void require_identical_routes(const Derivation& d, int points = 3);

}  // namespace eomc
