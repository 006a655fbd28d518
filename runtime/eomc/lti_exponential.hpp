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
class LtiExponential {
 public:
  LtiExponential(Eigen::MatrixXd A, Eigen::MatrixXd B, int input_degree = 7);
  // One step of size h from t; discretizations are cached per distinct h.
  StepStatus step(const InputFunction& u, double& t, Eigen::VectorXd& x, double h);
  int order() const { return degree_ + 1; }

 private:
  struct Discretization {
    Eigen::MatrixXd Phi;                 // e^{Ah}
    std::vector<Eigen::MatrixXd> Gamma;  // per monomial degree j
  };
  const Discretization& discretization(double h);

  Eigen::MatrixXd A_, B_;
  int degree_;
  Eigen::MatrixXd to_monomial_;  // Chebyshev-point values -> coefficients g_j
  Eigen::VectorXd nodes_;
  std::map<double, Discretization> cache_;
  Eigen::VectorXd u_;
};

}  // namespace eomc::rt
