// Fixed-step explicit Runge-Kutta methods: the thesis's Runge-Kutta-Gill (register form with
// its Q accumulator), Gill's method as a Butcher tableau, and classic RK4.
#pragma once

#include <Eigen/Dense>

#include "eomc/ode.hpp"

namespace eomc::rt {

// Runge-Kutta-Gill exactly as subroutine RKG of the tractor thesis (Appendix A, after Romanelli):
// three-register form; Q(i) carries the rounding compensation from stage to stage and from
// step to step, so it must start at zero (INT card 18) and persist across steps. Gill's
// constants are 1 - 1/sqrt(2) and 1 + 1/sqrt(2) (the OCR prints the first as 0.2528..., a
// misread of 0.2928...). Fourth order.
class RungeKuttaGill {
 public:
  explicit RungeKuttaGill(Eigen::Index n) : q_(Eigen::VectorXd::Zero(n)), dx_(n) {}
  // One step of size h from t: advances t and x in place (as RKG does).
  StepStatus step(const Rhs& f, double& t, Eigen::VectorXd& x, double h);
  const Eigen::VectorXd& accumulator() const { return q_; }
  static constexpr int order = 4;

 private:
  Eigen::VectorXd q_, dx_;
};

// Gill's method as a Butcher tableau (Gill 1951):
//   c = [0, 1/2, 1/2, 1]
//   a21 = 1/2; a31 = (sqrt2 - 1)/2, a32 = (2 - sqrt2)/2; a41 = 0, a42 = -sqrt2/2, a43 = 1 + sqrt2/2
//   b = [1/6, (2 - sqrt2)/6, (2 + sqrt2)/6, 1/6]
// The same method as RungeKuttaGill without the register trick; the two agree to rounding.
class GillTableau {
 public:
  explicit GillTableau(Eigen::Index n) : k1_(n), k2_(n), k3_(n), k4_(n), tmp_(n) {}
  StepStatus step(const Rhs& f, double& t, Eigen::VectorXd& x, double h);
  static constexpr int order = 4;

 private:
  Eigen::VectorXd k1_, k2_, k3_, k4_, tmp_;
};

// Classic fourth-order Runge-Kutta (Kutta 1901): c = [0, 1/2, 1/2, 1], b = [1/6, 1/3, 1/3, 1/6].
class ClassicRK4 {
 public:
  explicit ClassicRK4(Eigen::Index n) : k1_(n), k2_(n), k3_(n), k4_(n), tmp_(n) {}
  StepStatus step(const Rhs& f, double& t, Eigen::VectorXd& x, double h);
  static constexpr int order = 4;

 private:
  Eigen::VectorXd k1_, k2_, k3_, k4_, tmp_;
};

// Stability polynomial of every explicit 4-stage, 4th-order Runge-Kutta method (RK4, Gill):
// R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24.
std::complex<double> rk4_stability_function(std::complex<double> z);

}  // namespace eomc::rt
