// Fixed-step Runge-Kutta steppers.
#include "eomc/runge_kutta.hpp"

#include <cmath>
#include <complex>

namespace eomc::rt {

namespace {

bool finite(const Eigen::VectorXd& x) { return x.allFinite(); }

}  // namespace

namespace {

// One register update of RKG for every i, b = c1 (c2 dx_i - c3 q_i); x_i += b;
// q_i += 3 b - c4 dx_i, two elements at a time: the cards' operations in the cards' order (the
// factors 1 that some stages add are exact), so the same bits as the scalar loop.
void gill_update(Eigen::VectorXd& x, Eigen::VectorXd& q, const Eigen::VectorXd& dx, double c1, double c2, double c3, double c4) {
  const Eigen::Index n = x.size();
  // Three distinct vectors: restrict spares the reload of every pointer after every store.
  double* __restrict xp = x.data();
  double* __restrict qp = q.data();
  const double* __restrict dp = dx.data();
  Eigen::Index i = 0;
  for (; i + 2 <= n; i += 2) {
    Eigen::Map<Eigen::Array2d> X(xp + i), Q(qp + i);
    const Eigen::Map<const Eigen::Array2d> D(dp + i);
    const Eigen::Array2d b = c1 * (c2 * D - c3 * Q);
    X += b;
    Q += 3.0 * b - c4 * D;
  }
  for (; i < n; ++i) {
    const double b = c1 * (c2 * dp[i] - c3 * qp[i]);
    xp[i] += b;
    qp[i] += 3.0 * b - c4 * dp[i];
  }
}

}  // namespace

StepStatus RungeKuttaGill::step(const Rhs& f, double& t, Eigen::VectorXd& x, double h) {
  const double a[2] = {1.0 - std::sqrt(0.5), 1.0 + std::sqrt(0.5)};
  const double h2 = 0.5 * h;
  if (f(t, x, dx_) != 0) return StepStatus::rhs_failed;
  gill_update(x, q_, dx_, 1.0, h2, 1.0, h2);  // RKG cards 80-110: b = h/2 dx - q
  t += h2;
  for (int j = 0; j < 2; ++j) {  // RKG cards 130-180: b = a_j (h dx - q)
    if (f(t, x, dx_) != 0) return StepStatus::rhs_failed;
    gill_update(x, q_, dx_, a[j], h, 1.0, a[j] * h);
  }
  t += h2;
  if (f(t, x, dx_) != 0) return StepStatus::rhs_failed;
  gill_update(x, q_, dx_, 1.0 / 6.0, h, 2.0, h2);  // RKG cards 210-240: b = (h dx - 2 q) / 6
  // A sum is finite only if every term is (a sum that overflows has blown up as well).
  return std::isfinite(x.sum()) ? StepStatus::ok : StepStatus::blew_up;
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
