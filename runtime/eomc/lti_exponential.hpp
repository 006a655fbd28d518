// Exact discretization of a linear time-invariant system x' = A x + B u(t).
#pragma once

#include <functional>
#include <map>

#include <Eigen/Dense>

#include "eomc/ode.hpp"

namespace eomc::rt {

using InputFunction = std::function<void(double t, Eigen::VectorXd& u)>;

// x(t+h) = e^{Ah} x(t) + sum_j Gamma_j g_j, where the input over the step is interpolated by a
// polynomial u(t + tau h) = sum_j g_j tau^j / j! of degree p through p+1 Chebyshev points in
// [0, 1], and Gamma_j = int_0^1 e^{Ah(1-tau)} hB tau^j/j! dtau are read off one matrix
// exponential of the block matrix [[Ah, Bh, 0..], [0, 0, I, 0..], .., [0 .. 0]] (Van Loan 1978).
// Exact for the homogeneous part at any step; the input's variation is handled to order p+1
// (local error O(h^{p+2}) for smooth inputs; one order more for even p, whose symmetric nodes
// cancel the leading term as Simpson's rule does). Steps must not straddle an input breakpoint
// (a kink of u); the simulation driver splits steps there.
//
// Per step the work is one product: x(t+h) = [Phi W] [x; v], v the input at the p+1 nodes
// (node by node) and W_k = sum_j Gamma_j T(j, k), T the map from node values to the g_j; W is
// formed once per step size. A step size within 1e-12 (relative) of a cached one reuses it: the
// grid's steps t_k - t_{k-1} differ in their last bits, and 1e-12 h of time is below rounding
// of the state.
class LtiExponential {
 public:
  LtiExponential(Eigen::MatrixXd A, Eigen::MatrixXd B, int input_degree = 7);
  // One step of size h from t; discretizations are cached per distinct h. A step of a size met
  // once (reuse = false: a step split at an input breakpoint) that is not cached applies the
  // exponential to [x; g] instead (step_once), which costs a small fraction of forming it.
  StepStatus step(const InputFunction& u, double& t, Eigen::VectorXd& x, double h, bool reuse = true);
  int order() const { return degree_ + 1; }
  // Matrix exponentials computed so far (one per distinct step size).
  size_t discretizations() const { return cache_.size(); }

 private:
  const Eigen::MatrixXd* cached(double h) const;     // [Phi W] of a step within 1e-12 h, or null
  const Eigen::MatrixXd& discretization(double h);  // [Phi W], formed if not cached
  void step_once(double h);                           // w_ = [x; v] -> next_
  Eigen::MatrixXd augmented(double h) const;          // the block matrix above

  Eigen::MatrixXd A_, B_;
  int degree_;
  Eigen::MatrixXd to_monomial_;  // Chebyshev-point values -> coefficients g_j
  Eigen::VectorXd nodes_;
  std::map<double, Eigen::MatrixXd> cache_;
  Eigen::VectorXd u_, w_, next_;  // an input sample, [x; v], the new state
};

}  // namespace eomc::rt
