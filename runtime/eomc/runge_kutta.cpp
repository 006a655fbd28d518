// Fixed-step Runge-Kutta steppers.
#include "eomc/runge_kutta.hpp"

#include <cmath>
#include <complex>

namespace eomc::rt {

namespace {

bool finite(const Eigen::VectorXd& x) { return x.allFinite(); }

}  // namespace

StepStatus RungeKuttaGill::step(const Rhs& f, double& t, Eigen::VectorXd& x, double h) {
  const double a[2] = {1.0 - std::sqrt(0.5), 1.0 + std::sqrt(0.5)};
  const double h2 = 0.5 * h;
  if (f(t, x, dx_) != 0) return StepStatus::rhs_failed;
  for (Eigen::Index i = 0; i < x.size(); ++i) {  // RKG cards 80-110
    double b = h2 * dx_[i] - q_[i];
    x[i] += b;
    q_[i] += 3.0 * b - h2 * dx_[i];
  }
  t += h2;
  for (int j = 0; j < 2; ++j) {  // RKG cards 130-180
    if (f(t, x, dx_) != 0) return StepStatus::rhs_failed;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      double b = a[j] * (h * dx_[i] - q_[i]);
      x[i] += b;
      q_[i] += 3.0 * b - a[j] * h * dx_[i];
    }
  }
  t += h2;
  if (f(t, x, dx_) != 0) return StepStatus::rhs_failed;
  for (Eigen::Index i = 0; i < x.size(); ++i) {  // RKG cards 210-240
    double b = (1.0 / 6.0) * (h * dx_[i] - 2.0 * q_[i]);
    x[i] += b;
    q_[i] += 3.0 * b - h2 * dx_[i];
  }
  return finite(x) ? StepStatus::ok : StepStatus::blew_up;
}

StepStatus GillTableau::step(const Rhs& f, double& t, Eigen::VectorXd& x, double h) {
  const double s2 = std::sqrt(2.0);
  if (f(t, x, k1_) != 0) return StepStatus::rhs_failed;
  tmp_ = x + 0.5 * h * k1_;
  if (f(t + 0.5 * h, tmp_, k2_) != 0) return StepStatus::rhs_failed;
  tmp_ = x + h * ((s2 - 1.0) / 2.0 * k1_ + (2.0 - s2) / 2.0 * k2_);
  if (f(t + 0.5 * h, tmp_, k3_) != 0) return StepStatus::rhs_failed;
  tmp_ = x + h * (-s2 / 2.0 * k2_ + (1.0 + s2 / 2.0) * k3_);
  if (f(t + h, tmp_, k4_) != 0) return StepStatus::rhs_failed;
  x += h / 6.0 * (k1_ + (2.0 - s2) * k2_ + (2.0 + s2) * k3_ + k4_);
  t += h;
  return finite(x) ? StepStatus::ok : StepStatus::blew_up;
}

StepStatus ClassicRK4::step(const Rhs& f, double& t, Eigen::VectorXd& x, double h) {
  if (f(t, x, k1_) != 0) return StepStatus::rhs_failed;
  tmp_ = x + 0.5 * h * k1_;
  if (f(t + 0.5 * h, tmp_, k2_) != 0) return StepStatus::rhs_failed;
  tmp_ = x + 0.5 * h * k2_;
  if (f(t + 0.5 * h, tmp_, k3_) != 0) return StepStatus::rhs_failed;
  tmp_ = x + h * k3_;
  if (f(t + h, tmp_, k4_) != 0) return StepStatus::rhs_failed;
  x += h / 6.0 * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  t += h;
  return finite(x) ? StepStatus::ok : StepStatus::blew_up;
}

std::complex<double> rk4_stability_function(std::complex<double> z) {
  return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
}

}  // namespace eomc::rt
