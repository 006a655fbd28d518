// Derivations per topology and the exact evaluation of each study point.
#include "analysis/topology_cache.hpp"

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "derive/solve.hpp"
#include "model/conditions.hpp"
#include "model/evaluate.hpp"
#include "model/symbols.hpp"

namespace eomc {

namespace {

SolvedSystem solve_at(const Derivation& d, const GiNaC::exmap& values) {
  return solve_accelerations(d.lagrange, *d.model, values);
}

}  // namespace

std::string TopologyCache::topology_key(const std::map<std::string, GiNaC::numeric>& overrides) const {
  Model m = base_;
  apply_conditions(m, overrides);
  std::string key;
  for (const auto& d : m.dropped) key += fmt::format("{}:{};", d.kind, d.name);
  return key;
}

EvaluatedPoint TopologyCache::evaluate(const std::map<std::string, GiNaC::numeric>& overrides) {
  EvaluatedPoint p;
  std::string key = topology_key(overrides);
  auto it = by_topology_.find(key);
  if (it == by_topology_.end()) {
    auto d = std::make_unique<Derivation>(derive_model(base_, overrides));
    require_small_motion(*d, "sweep and study");
    if (check_) require_identical_routes(*d, 2);
    p.derivation = d.get();
    p.values = d->symbols->parameter_values();
    p.solved = d->solved;
    p.derived_here = true;
    by_topology_.emplace(key, std::move(d));
    return p;
  }
  const Derivation& d = *it->second;
  // Bonds are solved with pivots and a contradiction check at the parameter values: a model
  // with bonds is derived at every point.
  if (!d.bonds) try {
    p.values = d.symbols->parameter_values(overrides);
    require_positive_lengths(*d.symbols, p.values);
    require_evaluable_items(*d.symbols, p.values);  // a later point may make an item undefined or impossible
    require_possible_values(*d.symbols, p.values);
    p.solved = solve_at(d, p.values);
    p.derivation = &d;
    return p;
  } catch (const std::exception&) {
    // A pole of the topology's symbolic solution at this point (GiNaC's division by zero), or
    // a singular system there: the fresh derivation gives the point's own result or diagnostic.
  }
  fresh_ = std::make_unique<Derivation>(derive_model(base_, overrides));
  if (check_) require_identical_routes(*fresh_, 2);
  p.derivation = fresh_.get();
  p.values = fresh_->symbols->parameter_values();
  p.solved = fresh_->solved;
  p.derived_here = true;
  return p;
}

}  // namespace eomc
