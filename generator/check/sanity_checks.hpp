// Physical sanity checks of a derived model at its parameter values: negative stiffness or damping, K indefinite, mechanisms.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "derive/pipeline.hpp"
#include "model/model_ir.hpp"

namespace eomc {

// A finding that does not stop the command; "file:line:col: warning: message" (no line for a
// finding about the whole model).
struct SanityWarning {
  SourceLoc loc;
  std::string message;
  std::string diagnostic() const;
};

// In the spirit of a finite-element code's model checks (docs/model-format.md, "Sanity checks"):
//  * a spring rate (spring or torsion stiffness) or a damping (an asymmetric damping law's bound
//    and rebound too) that is negative at the parameter values, in an element without
//    `negative = "reason"` (a negative EI or JG is an error: model/evaluate.hpp);
//  * K indefinite: a mode of K v = w^2 M v with w^2 < -zero_tolerance x max |w^2| (statically
//    unstable), named with its largest coordinates;
//  * mechanisms: zero modes (|w^2| <= zero_tolerance x max |w^2|) beyond the rigid-body motions the
//    supports leave free and the stiffness-free coordinates (check/zero_modes.hpp), named by their
//    largest coordinates. Only for models whose bodies give positions and that condense no
//    massless coordinate (else the rigid motions are unknown and the zero modes stay unnamed).
std::vector<SanityWarning> sanity_checks(const Derivation& d, double zero_tolerance = 1e-10);

// Writes each warning of sanity_checks(d) as one line to `err`.
void report_sanity_warnings(const Derivation& d, std::ostream& err, double zero_tolerance = 1e-10);

// "x1 +0.707, x3 -0.707": the largest components of a vector scaled to unit length, largest
// positive (at most `count`, those above 1e-3 of the largest).
std::string largest_components(const std::vector<std::string>& names, const Eigen::VectorXd& v, size_t count = 3);

}  // namespace eomc
