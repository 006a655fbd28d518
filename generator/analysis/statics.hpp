// Statics: the static equilibrium under gravity, with the force laws (a contact's preload
// comes from it): every coordinate's static deflection from the unstressed reference, every
// interaction force (springs, sections, joints) and every contact's load.
#pragma once

#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "derive/pipeline.hpp"
#include "eomc/force_law_model.hpp"

namespace eomc {

struct StaticsRequest {
  std::string model_path;
  std::map<std::string, GiNaC::numeric> overrides;
  bool skip_check = false;
};

// The static state of a nonlinear model: x = [q_s; 0] in the dynamic coordinates, found by the
// runtime's Newton iteration (rt::static_state) from the derivation's own (derive/force_laws):
// the two must agree. Throws ModelError when there is no equilibrium.
Eigen::VectorXd static_state_of(const Derivation& d, const rt::ForceLawModel& model);

// The derivation's interpreted nonlinear model at its static equilibrium: the state, and every
// output there (interaction forces, then the springs' tensions) with the inputs at zero.
struct Equilibrium {
  std::unique_ptr<rt::ForceLawModel> model;
  Eigen::VectorXd x;
  std::vector<double> outputs;
};
Equilibrium equilibrium_of(const Derivation& d);

// One line of the equilibrium: kind is "coordinate" (static deflection), "force" (an
// interaction force or moment of the Newton-Euler route), "contact" (a contact's load,
// compression positive) or "tension" (a nonlinear spring's tension).
struct StaticsRow {
  std::string kind, name;
  double value;
  std::string note;
};

struct StaticsReport {
  std::string model_name;
  bool gravity = false;
  bool nonlinear = false;  // false: no gravity and no force laws, the equilibrium is the reference (no rows)
  std::vector<StaticsRow> rows;
};
// Derives (checked by both routes unless skipped) and solves the equilibrium.
StaticsReport run_statics(const StaticsRequest& request, std::ostream& err);

}  // namespace eomc
