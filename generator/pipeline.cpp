// The derivation pipeline; each stage uses only the ones before it.
#include "pipeline.hpp"

#include "conditions.hpp"
#include "load_model.hpp"
#include "model_error.hpp"
#include "solve.hpp"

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

bool check_bonds(const Derivation& d, std::string& report) {
  const BondReduction& b = *d.bonds;
  std::string redundant = b.redundant.empty() ? "none" : fmt::format("{}", fmt::join(b.redundant, ", "));
  report = fmt::format("  bonds: {} equations of rank {} (redundant: {}); {} geometric -> {} generalized coordinates ({})\n",
                       b.rows.size(), b.rank, redundant, b.geometric.coordinates.size(),
                       b.generalized.size(), b.chosen_by_eomc ? "chosen by eomc" : "named in the model");
  struct Pair {
    const char* name;
    const GiNaC::matrix* geometric;
    const GiNaC::matrix* generalized;
    bool square;
  };
  std::string differ;
  for (Pair p : {Pair{"W^T E W = M", &b.geometric.M, &d.lagrange.M, true}, Pair{"W^T D W = C", &b.geometric.C, &d.lagrange.C, true},
                 Pair{"W^T U W = K", &b.geometric.K, &d.lagrange.K, true}, Pair{"W^T F = B_F", &b.geometric.B_load, &d.lagrange.B_load, false}}) {
    GiNaC::matrix t = p.square ? congruent(b, *p.geometric, *d.symbols) : transposed_times(b, *p.geometric, *d.symbols);
    for (unsigned i = 0; i < t.rows(); ++i)
      for (unsigned j = 0; j < t.cols(); ++j)
        if (!d.symbols->without_derived(t(i, j) - (*p.generalized)(i, j)).normal().is_zero())
          differ += fmt::format("    {} differs at ({}, {})\n", p.name, i + 1, j + 1);
  }
  report += differ.empty() ? "  eq 3.1: W^T E W, W^T D W, W^T U W and W^T F equal the generalized M, C, K and B_F\n" : differ;
  return differ.empty();
}

void require_identical_routes(const Derivation& d, int points) {
  if (!check(d, points).identical())
    throw ModelError({d.model->file, 0, 0}, "the two routes disagree; run 'eomc check " + d.model->file + "' for the report",
                     exit_check_failed);
}

}  // namespace eomc
