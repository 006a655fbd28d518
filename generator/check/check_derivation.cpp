// The checks of a whole derivation (two routes, bond congruences) on a Derivation.
#include "check/check_derivation.hpp"

#include <fmt/format.h>

#include "model/model_error.hpp"

namespace eomc {

CheckReport check(const Derivation& d, int points) {
  require_small_motion(d, "check (small motion)");
  // With gravity or force laws, the routes' own systems: the weights and the lever arms of the
  // tensions are compared there (the linearization is one function applied to both).
  if (d.nonlinear) return check_routes(*d.symbols, *d.kinematics, d.energies, d.nonlinear->lagrange, d.nonlinear->newton, points);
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

MultibodyCheckReport check_multibody(const Derivation& d, int points) {
  if (!d.multibody) internal_bug("check_multibody on a small-motion model");
  return check_multibody_routes(*d.symbols, *d.multibody->trig, d.multibody->lagrange, d.multibody->newton.system, points);
}

void require_identical_routes(const Derivation& d, int points) {
  if (d.multibody ? !check_multibody(d, points).identical() : !check(d, points).identical())
    throw ModelError({d.model->file, 0, 0}, "the two routes disagree; run 'eomc check " + d.model->file + "' for the report",
                     exit_check_failed);
}

}  // namespace eomc
