// RK4 stability region and the step limit of a linear system.
#include "eomc/stability.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "eomc/runge_kutta.hpp"

namespace eomc::rt {

double rk4_stability_radius(std::complex<double> d) {
  // Scan outward for the first r where |R| exceeds 1, then bisect the crossing.
  const double dr = 1e-3;
  double r = dr;
  if (std::abs(rk4_stability_function(r * d)) > 1.0 + 1e-12) return 0.0;
  while (r < 6.0 && std::abs(rk4_stability_function((r + dr) * d)) <= 1.0 + 1e-12) r += dr;
  double lo = r, hi = r + dr;
  for (int i = 0; i < 60; ++i) {
    double mid = 0.5 * (lo + hi);
    (std::abs(rk4_stability_function(mid * d)) <= 1.0 + 1e-12 ? lo : hi) = mid;
  }
  return lo;
}

StabilityLimit rk4_step_limit(const Eigen::MatrixXd& A) {
  StabilityLimit s;
  s.h_max = std::numeric_limits<double>::infinity();
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  const double scale = A.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    std::complex<double> l = es.eigenvalues()[i];
    double mag = std::abs(l);
    if (mag > s.max_eigenvalue_magnitude) s.max_eigenvalue_magnitude = mag;
    if (mag <= 1e-9 * std::max(1.0, scale)) continue;  // rigid-body (zero) modes
    if (l.real() > 1e-9 * mag) {
      s.system_unstable = true;
      continue;
    }
    double h = rk4_stability_radius(l / mag) / mag;
    if (h < s.h_max) {
      s.h_max = h;
      s.limiting_eigenvalue = l;
    }
  }
  return s;
}

}  // namespace eomc::rt
