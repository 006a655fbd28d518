// The derivation pipeline; each stage uses only the ones before it.
#include "pipeline.hpp"

#include "conditions.hpp"
#include "load_model.hpp"
#include "model_error.hpp"
#include "solve.hpp"

namespace eomc {

Derivation derive_model(Model model, const std::map<std::string, GiNaC::numeric>& overrides) {
  Derivation d;
  apply_conditions(model, overrides);  // `when`: the topology these parameter values choose
  d.model = std::make_unique<Model>(std::move(model));
  d.symbols = std::make_unique<SymbolTable>(*d.model, overrides);
  require_positive_lengths(*d.symbols, d.symbols->parameter_values());
  d.kinematics = std::make_unique<Kinematics>(*d.symbols);
  d.energies = lagrange_energies(*d.symbols, *d.kinematics);
  d.lagrange = lagrange_equations(*d.symbols, d.energies);
  std::vector<SourceLoc> locs;
  std::vector<bool> massless;
  for (const auto& c : d.model->coordinates) {
    locs.push_back(c.loc);
    massless.push_back(c.massless);
  }
  d.solved = solve_accelerations(d.lagrange, d.symbols->parameter_values(), SourceLoc{d.model->file, 0, 0}, locs, massless);
  d.newton = derive_newton_euler(*d.symbols, *d.kinematics);
  return d;
}

Derivation derive_model_file(const std::string& path, const std::map<std::string, GiNaC::numeric>& overrides) {
  return derive_model(load_model(path), overrides);
}

CheckReport check(const Derivation& d, int points) {
  return check_routes(*d.symbols, *d.kinematics, d.energies, d.lagrange, d.newton, points);
}

void require_identical_routes(const Derivation& d, int points) {
  if (!check(d, points).identical())
    throw ModelError({d.model->file, 0, 0}, "the two routes disagree; run 'eomc check " + d.model->file + "' for the report",
                     exit_check_failed);
}

}  // namespace eomc
