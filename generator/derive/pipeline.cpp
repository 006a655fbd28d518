// The derivation pipeline; each step uses only the ones before it.
#include "derive/pipeline.hpp"

#include "derive/solve.hpp"
#include "model/beam_sections.hpp"
#include "model/conditions.hpp"
#include "model/evaluate.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"

#include <fmt/format.h>


namespace eomc {

Derivation derive_model(Model model, const std::map<std::string, GiNaC::numeric>& overrides) {
  Derivation d;
  apply_conditions(model, overrides);  // `when`: the topology these parameter values choose
  if (model.bonds) {
    d.bonds = reduce_bonds(model, overrides);
    model = reduced_model(*d.bonds);
  }
  d.model = std::make_unique<Model>(std::move(model));
  d.symbols = std::make_unique<SymbolTable>(*d.model, overrides);
  require_positive_lengths(*d.symbols, d.symbols->parameter_values());
  require_evaluable_items(*d.symbols, d.symbols->parameter_values());
  require_possible_values(*d.symbols, d.symbols->parameter_values());
  require_valid_beam_sections(*d.symbols, d.symbols->parameter_values());
  d.kinematics = std::make_unique<Kinematics>(*d.symbols);
  if (d.model->large_motion) {
    d.multibody = derive_multibody(*d.symbols, *d.kinematics);
    // The linear commands (modes, frf) work on the linearization about the static equilibrium.
    // Without one, check, print and simulate still work; the linear commands refuse the model.
    const GiNaC::exmap values = d.symbols->parameter_values();
    try {
      d.multibody->equilibrium = multibody_equilibrium(*d.symbols, *d.multibody->trig, d.multibody->equations, values);
      d.lagrange = multibody_linearization(*d.symbols, *d.multibody->trig, d.multibody->equations, d.multibody->equilibrium, values);
      d.solved = solve_accelerations(d.lagrange, *d.model, values);
    } catch (const ModelError& e) {
      d.multibody->no_linearization = std::make_unique<ModelError>(e);
    }
    return d;
  }
  d.energies = lagrange_energies(*d.symbols, *d.kinematics);
  d.lagrange = lagrange_equations(*d.symbols, d.energies);
  const bool nonlinear = d.symbols->has_gravity() || d.symbols->has_nonlinear_elements();
  if (nonlinear) {
    d.newton = derive_newton_euler(*d.symbols, *d.kinematics);
    // The routes' systems stay for the check and nonlinear runs; the commands that need a
    // linear model get the one about the static equilibrium.
    auto nl = std::make_unique<Derivation::Nonlinear>();
    const GiNaC::exmap values = d.symbols->parameter_values();
    nl->elements = nonlinear_elements(*d.symbols, *d.kinematics);
    nl->statics = static_equilibrium(*d.symbols, d.lagrange, nl->elements, values);
    nl->tangents = law_tangents(nl->elements, nl->statics, values);
    nl->lagrange = d.lagrange;
    nl->newton = d.newton;
    d.lagrange = linearize(nl->lagrange, *d.symbols, nl->elements, nl->tangents);
    d.newton.system = linearize(nl->newton.system, *d.symbols, nl->elements, nl->tangents);
    if (d.newton.full_system) d.newton.interactions = linearize(nl->newton.interactions, *d.symbols, nl->elements, nl->tangents);
    d.nonlinear = std::move(nl);
  }
  d.solved = solve_accelerations(d.lagrange, *d.model, d.symbols->parameter_values());
  if (!nonlinear) d.newton = derive_newton_euler(*d.symbols, *d.kinematics);
  return d;
}

void require_linear_system(const Derivation& d) {
  if (d.multibody && d.multibody->no_linearization) throw *d.multibody->no_linearization;
}

void require_small_motion(const Derivation& d, const char* command) {
  if (d.multibody)
    throw ModelError({d.model->file, 1, 1},
                     fmt::format("'{}' works on small-motion models; '{}' is a large-motion model (check, print and simulate take it)",
                                 command, d.model->name), exit_unsupported);
}

Derivation derive_model_file(const std::string& path, const std::map<std::string, GiNaC::numeric>& overrides) {
  return derive_model(load_model(path), overrides);
}

}  // namespace eomc
