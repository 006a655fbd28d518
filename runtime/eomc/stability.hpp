// Step-size limits of explicit methods from the eigenvalues of a state matrix.
#pragma once

#include <complex>

#include <Eigen/Dense>

namespace eomc::rt {

struct StabilityLimit {
  double max_eigenvalue_magnitude = 0;  // largest |lambda| of A, 1/s
  double h_max = 0;                     // largest step with h*lambda in the stability region for all lambda
  std::complex<double> limiting_eigenvalue;
  bool system_unstable = false;         // an eigenvalue with positive real part: no step helps
};

// For the explicit 4-stage 4th-order methods (RK4, Runge-Kutta-Gill), whose stability function
// is R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24: for every nonzero eigenvalue the largest r with
// |R(r lambda/|lambda|)| <= 1 along its ray (2.785 on the negative real axis, 2.828 on the
// imaginary axis), divided by |lambda|.
StabilityLimit rk4_step_limit(const Eigen::MatrixXd& A);

// The radius of the RK4 stability region along the ray of direction `unit_direction`.
double rk4_stability_radius(std::complex<double> unit_direction);

}  // namespace eomc::rt
