// Derivations shared by the points of a study: the symbolic derivation and its two-route check
// hold for every parameter value of one topology (the set of items that the model's `when`
// conditions keep), so a sweep derives and checks each topology once and evaluates each of its
// points exactly from the symbolic matrices.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <ginac/ginac.h>

#include "derive/pipeline.hpp"
#include "model/model_ir.hpp"

namespace eomc {

// One point of a study: the derivation of its topology and the system at its parameter values.
struct EvaluatedPoint {
  const Derivation* derivation = nullptr;
  GiNaC::exmap values;  // every parameter (plain and derived) at the point, exact
  SolvedSystem solved;  // M, C, K, the inputs and G at `values`
  bool derived_here = false;  // this point's topology was derived (and checked) for it
};

class TopologyCache {
 public:
  // `check`: run the two-route check once per topology (a disagreement is a ModelError).
  TopologyCache(Model base, bool check) : base_(std::move(base)), check_(check) {}

  // The point with these overrides: its topology derived (and checked) at first use, then its
  // system evaluated exactly at the point's values. Equal to a fresh derivation at the point
  // (the same exact matrices). A point at which the evaluation fails (a pole of the symbolic
  // solution, a singular mass matrix, a beam of no length) is derived afresh, so that its
  // result or diagnostic is the single-point run's; so is every point of a model with bonds.
  EvaluatedPoint evaluate(const std::map<std::string, GiNaC::numeric>& overrides);

  size_t topologies() const { return by_topology_.size(); }

  // The topology the overrides choose: the items that its conditions drop, as a key.
  std::string topology_key(const std::map<std::string, GiNaC::numeric>& overrides) const;

 private:
  Model base_;
  bool check_;
  std::map<std::string, std::unique_ptr<Derivation>> by_topology_;
  std::unique_ptr<Derivation> fresh_;  // the last point derived outside the cache
};

}  // namespace eomc
