// One conformance suite for every integrator of the runtime: a damped oscillator with a
// closed-form solution, the measured convergence order, a stiff two-mass system.
#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "eomc/runge_kutta.hpp"
#include "eomc/simulation.hpp"
#include "eomc/stability.hpp"

namespace {

using eomc::rt::Method;

// x'' + 2 zeta w x' + w^2 x = w^2 u(t), u = A_u sin(W t), x(0) = x0, x'(0) = 0.
struct Oscillator {
  double w = 2 * M_PI, zeta = 0.05, W = 3.0, Au = 0.5, x0 = 1.0;
  Eigen::MatrixXd A() const { return (Eigen::MatrixXd(2, 2) << 0, 1, -w * w, -2 * zeta * w).finished(); }
  Eigen::MatrixXd B() const { return (Eigen::MatrixXd(2, 1) << 0, w * w).finished(); }
  // Closed form: steady state a sin + b cos, plus the damped homogeneous part.
  double exact(double t) const {
    double d = (w * w - W * W), c = 2 * zeta * w * W, det = d * d + c * c;
    double a = w * w * Au * d / det, b = -w * w * Au * c / det;
    double s = zeta * w, wd = w * std::sqrt(1 - zeta * zeta);
    double C1 = x0 - b, C2 = (s * C1 - a * W) / wd;
    return std::exp(-s * t) * (C1 * std::cos(wd * t) + C2 * std::sin(wd * t)) + a * std::sin(W * t) + b * std::cos(W * t);
  }
  eomc::rt::SimulationProblem problem(double t1) const {
    eomc::rt::SimulationProblem p;
    p.A = A();
    p.B = B();
    double au = Au, ww = W;
    p.inputs = [au, ww](double t, Eigen::VectorXd& u) { u[0] = au * std::sin(ww * t); };
    p.x0 = Eigen::Vector2d(x0, 0);
    p.t0 = 0;
    p.t1 = t1;
    return p;
  }
};

double final_error(Method m, double h, int degree = 7) {
  Oscillator osc;
  eomc::rt::SimulationOptions o;
  o.method = m;
  o.h = h;
  o.output_every = 1000000;
  o.input_degree = degree;
  o.rtol = 1e-11;
  o.atol = 1e-12;
  auto r = eomc::rt::simulate(osc.problem(2.0), o);
  EXPECT_EQ(r.status, eomc::rt::StepStatus::ok) << r.message;
  return std::fabs(r.samples.back().x[0] - osc.exact(2.0));
}

struct MethodCase {
  Method method;
  double h;
  double tolerance;  // on |x(2) - exact|, x ~ 1
  const char* why;
};

void PrintTo(const MethodCase& c, std::ostream* os) { *os << eomc::rt::method_name(c.method) << " at h = " << c.h; }

class Conformance : public ::testing::TestWithParam<MethodCase> {};

TEST_P(Conformance, DampedForcedOscillatorMatchesClosedForm) {
  const MethodCase& c = GetParam();
  EXPECT_LT(final_error(c.method, c.h), c.tolerance) << c.why;
}

INSTANTIATE_TEST_SUITE_P(
    AllMethods, Conformance,
    ::testing::Values(MethodCase{Method::rkg, 1e-3, 1e-9, "4th order: C h^4 with (w h)^4 ~ 1.6e-9 relative"},
                      MethodCase{Method::rk4, 1e-3, 1e-9, "4th order, as RKG"},
                      MethodCase{Method::dopri5, 1e-3, 1e-8, "rtol 1e-11: global error a few hundred times rtol"},
                      MethodCase{Method::exponential, 0.05, 1e-10, "exact homogeneous part; degree-7 input interpolation"}),
    [](const auto& info) { return std::string(eomc::rt::method_name(info.param.method)); });

// Measured order: halving h divides the error by 2^order.
TEST(ConvergenceOrder, RungeKuttaGillIsFourthOrder) {
  double e1 = final_error(Method::rkg, 4e-3), e2 = final_error(Method::rkg, 2e-3);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.25);
}

TEST(ConvergenceOrder, ClassicRK4IsFourthOrder) {
  double e1 = final_error(Method::rk4, 4e-3), e2 = final_error(Method::rk4, 2e-3);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.25);
}

TEST(ConvergenceOrder, ExponentialMethodHasTheInputInterpolationOrder) {
  // Degree-p interpolation of the input through Chebyshev points: local error O(h^{p+2}),
  // global O(h^{p+1}); the homogeneous part is exact. (For even p the symmetric nodes gain one
  // order, as Simpson's rule does, so the test uses p = 3: order 4.)
  double e1 = final_error(Method::exponential, 0.1, 3), e2 = final_error(Method::exponential, 0.05, 3);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.35);
}

TEST(RungeKuttaGill, RegisterFormEqualsGillsTableau) {
  Oscillator osc;
  auto p = osc.problem(1.0);
  eomc::rt::Rhs f = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    Eigen::VectorXd u(1);
    p.inputs(t, u);
    dx = p.A * x + p.B * u;
    return 0;
  };
  eomc::rt::RungeKuttaGill rkg(2);
  eomc::rt::GillTableau gill(2);
  Eigen::VectorXd a = p.x0, b = p.x0;
  double ta = 0, tb = 0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(rkg.step(f, ta, a, 1e-3), eomc::rt::StepStatus::ok);
    ASSERT_EQ(gill.step(f, tb, b, 1e-3), eomc::rt::StepStatus::ok);
  }
  EXPECT_NEAR(ta, 1.0, 1e-12);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
  // The accumulator stays at rounding level: it compensates, it does not drift.
  EXPECT_LT(rkg.accumulator().cwiseAbs().maxCoeff(), 1e-12);
}

// Stiff two-mass system: m1 on a stiff spring (w1 = 1e3 rad/s) to ground, a soft spring and a
// damper to m2 (w2 ~ 1 rad/s): stiffness ratio 1e6.
eomc::rt::SimulationProblem stiff_two_mass() {
  const double k1 = 1e6, k2 = 1.0, c2 = 0.1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  A(0, 2) = A(1, 3) = 1;
  A(2, 0) = -(k1 + k2), A(2, 1) = k2, A(2, 2) = -c2, A(2, 3) = c2;
  A(3, 0) = k2, A(3, 1) = -k2, A(3, 2) = c2, A(3, 3) = -c2;
  eomc::rt::SimulationProblem p;
  p.A = A;
  p.B = Eigen::MatrixXd::Zero(4, 0);
  p.x0 = (Eigen::VectorXd(4) << 1e-3, 1.0, 0, 0).finished();
  p.t1 = 1.0;
  return p;
}

TEST(StiffTwoMass, ExponentialMethodIsExactAtALargeStep) {
  auto p = stiff_two_mass();
  eomc::rt::SimulationOptions o;
  o.method = Method::exponential;
  o.h = 0.01;  // w1 h = 10: far outside every explicit method's stability region
  o.output_every = 1000;
  auto r = eomc::rt::simulate(p, o);
  ASSERT_EQ(r.status, eomc::rt::StepStatus::ok);
  // Exact solution by eigendecomposition: x(1) = V exp(Lambda) V^-1 x0.
  Eigen::EigenSolver<Eigen::MatrixXd> es(p.A);
  Eigen::VectorXcd c = es.eigenvectors().colPivHouseholderQr().solve(p.x0.cast<std::complex<double>>());
  Eigen::VectorXcd e = es.eigenvalues().array().exp();
  Eigen::VectorXd exact = (es.eigenvectors() * (e.asDiagonal() * c)).real();
  // 1e3 rad of the stiff mode: the exact step keeps its phase to rounding.
  EXPECT_LT((r.samples.back().x - exact).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(StiffTwoMass, ExplicitMethodStopsWithTheStabilityDiagnosis) {
  auto p = stiff_two_mass();
  eomc::rt::SimulationOptions o;
  o.method = Method::rk4;
  o.h = 1e-2;  // w1 h = 10 >> 2.83
  auto r = eomc::rt::simulate(p, o);
  EXPECT_EQ(r.status, eomc::rt::StepStatus::blew_up);
  EXPECT_LT(r.t_stop, 0.1);
  EXPECT_NE(r.message.find("rk4 became unstable at t = "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("largest eigenvalue magnitude is 1000"), std::string::npos) << r.message;
  // RK4 on the imaginary axis: |R(iy)| <= 1 up to y = 2 sqrt(2), so h < 2.828e-3 s.
  EXPECT_NE(r.message.find("needs h < 0.00282"), std::string::npos) << r.message;
}

TEST(Stability, RK4RegionRadiiOnTheAxes) {
  // Known values: 2.7853 on the negative real axis, 2 sqrt(2) on the imaginary axis.
  EXPECT_NEAR(eomc::rt::rk4_stability_radius({-1, 0}), 2.785293563, 1e-6);
  EXPECT_NEAR(eomc::rt::rk4_stability_radius({0, 1}), 2 * std::sqrt(2.0), 1e-6);
}

}  // namespace
