// The runtime's contract for ordinary differential equations x' = f(t, x).
#pragma once

#include <functional>

#include <Eigen/Dense>

namespace eomc::rt {

// A right-hand side in the CVODE/odeint convention: writes dx = f(t, x) and returns a status,
// 0 ok, > 0 recoverable (the step may be retried smaller), < 0 unrecoverable (stop).
using Rhs = std::function<int(double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx)>;

// Status of an integrator step; the stepping loops return these, never throw.
enum class StepStatus {
  ok = 0,
  rhs_failed,   // the right-hand side returned a non-zero status
  step_too_small,  // an adaptive method could not meet its tolerance
  blew_up,      // the state became non-finite or grew without bound
  invalid_problem,  // simulate() only: the problem or options were refused before stepping
};

}  // namespace eomc::rt
