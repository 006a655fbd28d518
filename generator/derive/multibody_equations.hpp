// A large-motion model's equations of motion, M(q) q'' = f(t, q, q', u), in the form that the
// interpreted runtime model and the emitted solver are built from: symbolic matrices of the
// coordinates q (inside sin and cos for angles), their rates q', the load inputs u and the
// parameters, with the symbols that stand for each. Both routes (multibody_lagrange.hpp,
// multibody_newton_euler.hpp) produce a MultibodySystem; check/multibody_check.hpp proves them
// identical, and multibody_equations() assembles the checked one into this form.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace eomc {

struct MultibodyOutput {
  std::string name;  // "bob1.x", "energy.kinetic", "spring1.force", "hinge1.FX"
  GiNaC::ex value;   // of q, q', q'' (the accelerations, solved first), u and the parameters
};

struct MultibodyEquations {
  std::string model_name;
  std::vector<GiNaC::symbol> q, qd, qdd;  // coordinates, rates, accelerations (model order)
  std::vector<std::string> coordinate_names;
  std::vector<GiNaC::symbol> inputs;  // load inputs, model order
  std::vector<std::string> input_names;
  std::vector<GiNaC::symbol> parameters;  // plain parameters (settable), model order
  std::vector<std::string> parameter_names;
  std::vector<double> parameter_values;  // the model's values
  // Derived parameters as definitions in earlier parameters, in model order (substituted before
  // evaluation or emitted as assignments).
  std::vector<std::pair<GiNaC::symbol, GiNaC::ex>> derived;
  GiNaC::symbol time;      // t (loads may depend on it only through inputs today)
  GiNaC::matrix M;         // n x n, symmetric positive definite where the model is sound
  GiNaC::matrix f;         // n x 1
  std::vector<MultibodyOutput> outputs;
  // Coordinates that are angles (appear inside sin/cos): emitted code computes each sin and cos once.
  std::vector<bool> is_angle;
};

}  // namespace eomc
