// The checks of a whole derivation: the two routes compared, the bond congruences (eq 3.1),
// and the refusal of a derivation whose routes disagree.
#pragma once

#include <string>

#include "check/multibody_check.hpp"
#include "check/route_check.hpp"
#include "derive/pipeline.hpp"

namespace eomc {

// The two-route check of a derivation.
CheckReport check(const Derivation& d, int points = 3);
// The same for a large-motion model.
MultibodyCheckReport check_multibody(const Derivation& d, int points = 2);

// For a model with bonds: W^T E W, W^T D W, W^T U W and W^T F (eq 3.1) compared with the
// generalized Lagrange matrices; `report` is a few lines for 'eomc check'. True when all agree.
bool check_bonds(const Derivation& d, std::string& report);

// Refuses a derivation whose routes disagree: ModelError with exit code 4 that points at
// 'eomc check'. Commands that offer --skip-check call it unless told not to.
void require_identical_routes(const Derivation& d, int points = 3);

}  // namespace eomc
