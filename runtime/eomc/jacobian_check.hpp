// A nonlinear model's exact Jacobian against central finite differences: the test of an emitted
// (or hand-written) jacobian() that does not trust the code that derived it.
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "eomc/nonlinear_model.hpp"

namespace eomc::rt {

// df/dx at (t, x, u) by central differences, column j with the step
// h_j = rel_step * max(|x_j|, scale), rel_step defaulting to eps^(1/3) (the step that balances
// the O(h^2) truncation error against the O(eps/h) rounding error). scale keeps the step
// meaningful for components at zero; it should be the size of x_j's typical variation.
// A column whose perturbed states fall on different sides of a switching surface than x (some
// g_k changes sign) differentiates across a kink; its index goes to `straddled` when given.
// Returns an empty matrix if the model's rhs fails.
Eigen::MatrixXd finite_difference_jacobian(const NonlinearModel& model, double t, const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& u, double scale = 1.0, double rel_step = 0,
                                           std::vector<int>* straddled = nullptr);

struct JacobianComparison {
  bool ok = false;        // both Jacobians evaluated (the model's jacobian and rhs returned 0)
  double max_error = 0;   // the worst relative entry error over the columns not straddled
  int row = -1, col = -1;  // where it occurs
  double exact = 0, numeric = 0;  // the two values there
  Eigen::MatrixXd J_exact, J_numeric;
  std::vector<int> straddled;  // columns left out: their differences cross a switching surface
};

// The relative error of entry (i, j) is |J_ij - D_ij| / max(|J_ij|, |D_ij|, floor * max|J|): an
// entry far below the matrix's largest (floor = 1e-8 of it by default) is measured against that
// level, since finite differences resolve no better than rel_step^2 of the largest entry.
JacobianComparison compare_jacobian(const NonlinearModel& model, double t, const Eigen::VectorXd& x,
                                    const Eigen::VectorXd& u, double scale = 1.0, double floor = 1e-8);

}  // namespace eomc::rt
