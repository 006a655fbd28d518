// What a large-motion route derives: M(q) q'' = f, with f kept in its parts so that the proof
// can compare each and name the one at fault.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "model/model_ir.hpp"

namespace eomc {

// A spring along the line between its ends: d = r_B - r_A, L = |d|. Its generalized force is
// -T dL/dq; routes give L dL/dq (free of the square root), its `column`.
struct LineElementColumn {
  std::string name;
  SourceLoc loc;
  GiNaC::matrix column;  // n x 1: L dL/dq_i
};

// A load's generalized force (virtual work of its force and moment), n x 1.
struct LoadColumn {
  std::string name;
  SourceLoc loc;
  GiNaC::matrix column;
};

struct MultibodySystem {
  std::string route;       // "Lagrange", "Newton-Euler"
  GiNaC::matrix M;         // n x n
  GiNaC::matrix velocity;  // n x 1: the velocity terms (quadratic in q'), on the right-hand side
  GiNaC::matrix gravity;   // n x 1: the weight's generalized force (zero without gravity)
  std::vector<LineElementColumn> elements;
  std::vector<LoadColumn> loads;
};

}  // namespace eomc
