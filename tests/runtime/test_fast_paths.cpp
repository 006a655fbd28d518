// The fast paths of the stiff and the hot loops against their straightforward forms: the
// exponential method (one cached [Phi W] per step size, zero inputs skipped, split steps by a
// Taylor series of e^Z times a vector) against one augmented exponential per step in long
// double; the emitted RHS (two rows per vector, input terms skipped when their inputs are zero)
// against the dense product; RKG's vectorized registers against Gill's tableau.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include <unsupported/Eigen/MatrixFunctions>

#include "eomc/runge_kutta.hpp"
#include "eomc/simulation.hpp"
#include "tractor/tractor.hpp"

namespace {

using Tractor = eomc::generated::tractor::System;
using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using VectorL = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

// The bump of models/tractor/bump.toml on y33, y73 and their rates (inputs 8, 14, 26, 32).
void bump_inputs(double t, Eigen::VectorXd& u) {
  u.setZero();
  if (t >= 0 && t <= 0.6815) {
    u[8] = u[14] = -0.416 * std::sin(4.61 * t);
    u[26] = u[32] = -0.416 * 4.61 * std::cos(4.61 * t);
  }
}

// The method as its header states it, nothing cached across step sizes and nothing combined:
// per step the augmented matrix [[A h, B h, 0..], [0, 0, I, ..], ..] of the step's own size,
// its exponential by Eigen's scaling and squaring in long double (no balancing: 64-bit mantissa
// against the 2^16 growth of 16 squarings), x' = e^{Ah} x + sum_j Gamma_j g_j with g from the
// degree-p interpolation through the Chebyshev points.
class StraightforwardExponential {
 public:
  StraightforwardExponential(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, std::vector<int> active, int p)
      : A_(A.cast<long double>()), active_(std::move(active)), p_(p) {
    B_.resize(A.rows(), static_cast<Eigen::Index>(active_.size()));
    for (size_t k = 0; k < active_.size(); ++k) B_.col(static_cast<Eigen::Index>(k)) = B.col(active_[k]).cast<long double>();
  }

  void step(double t, double h, VectorL& x) {
    const Eigen::Index n = A_.rows(), m = B_.cols();
    const long double pi = 3.14159265358979323846264338327950288L;
    VectorL tau(p_ + 1);
    MatrixL V(p_ + 1, p_ + 1), values(p_ + 1, m);
    Eigen::VectorXd u(39);
    for (int k = 0; k <= p_; ++k) {
      tau[k] = 0.5L - 0.5L * std::cos(pi * (2.0L * k + 1) / (2.0L * (p_ + 1)));
      long double fact = 1;
      for (int j = 0; j <= p_; ++j) {
        if (j > 0) fact *= j;
        V(k, j) = std::pow(tau[k], j) / fact;
      }
      bump_inputs(t + static_cast<double>(tau[k]) * h, u);
      for (Eigen::Index i = 0; i < m; ++i) values(k, i) = u[active_[static_cast<size_t>(i)]];
    }
    const MatrixL g = V.partialPivLu().solve(values);  // row j: coefficient of tau^j / j!
    const MatrixL& e = exponential(h);
    VectorL next = e.topLeftCorner(n, n) * x;
    for (int j = 0; j <= p_; ++j) next += e.block(0, n + m * j, n, m) * g.row(j).transpose();
    x = next;
  }
  size_t exponentials() const { return cache_.size(); }

 private:
  const MatrixL& exponential(double h) {
    auto it = cache_.find(h);  // exact sizes only: every distinct rounding of a step is its own
    if (it != cache_.end()) return it->second;
    const Eigen::Index n = A_.rows(), m = B_.cols(), size = n + m * (p_ + 1);
    MatrixL Z = MatrixL::Zero(size, size);
    Z.topLeftCorner(n, n) = A_ * static_cast<long double>(h);
    Z.block(0, n, n, m) = B_ * static_cast<long double>(h);
    for (int j = 0; j < p_; ++j) Z.block(n + m * j, n + m * (j + 1), m, m).setIdentity();
    return cache_.emplace(h, MatrixL(Z.exp())).first->second;
  }

  MatrixL A_, B_;
  std::vector<int> active_;
  int p_;
  std::map<double, MatrixL> cache_;
};

TEST(ExponentialFastPath, StiffBumpAgreesWithOneAugmentedExponentialPerStepInLongDouble) {
  // Axles 100 times stiffer (largest eigenvalue 1.4e4 1/s), 1 ms steps to t = 0.7 s: the split
  // step at the bump's end (0.6815 s), zero inputs after it. Measured: 6.2e-12 of the peak of x
  // over the run (700 steps of double rounding; Eigen's dense Pade 13 in place of the Taylor
  // exponential gave 9.7e-12 in the same setup); the bound leaves a factor 30.
  Tractor sys;
  sys.params().EI *= 100;
  sys.params().JG *= 100;
  sys.update();
  eomc::rt::SimulationProblem p;
  p.A = sys.A();
  p.B = sys.B();
  p.inputs = bump_inputs;
  p.breakpoints = {0.0, 0.6815};
  p.active_inputs = {8, 14, 26, 32};
  p.x0 = Eigen::VectorXd::Zero(58);
  p.t1 = 0.7;
  eomc::rt::SimulationOptions o;
  o.method = eomc::rt::Method::exponential;
  o.h = 1e-3;
  o.output_every = 1;
  const auto fast = eomc::rt::simulate(p, o);
  ASSERT_EQ(fast.status, eomc::rt::StepStatus::ok) << fast.message;
  ASSERT_EQ(fast.samples.size(), 701u);

  StraightforwardExponential ref(p.A, p.B, p.active_inputs, o.input_degree);
  VectorL x = VectorL::Zero(58);
  double t = 0, worst = 0, peak = 0;
  for (size_t k = 1; k < fast.samples.size(); ++k) {
    const double t_next = static_cast<double>(k) * o.h;
    if (t < 0.6815 && 0.6815 < t_next) {
      ref.step(t, 0.6815 - t, x);
      ref.step(0.6815, t_next - 0.6815, x);
    } else {
      ref.step(t, t_next - t, x);
    }
    t = t_next;
    ASSERT_NEAR(fast.samples[k].t, t, 1e-12);
    const Eigen::VectorXd xr = x.cast<double>();
    worst = std::max(worst, (fast.samples[k].x - xr).cwiseAbs().maxCoeff());
    peak = std::max(peak, xr.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(ref.exponentials(), 3u);  // the reference really met several roundings of 1 ms
  EXPECT_GT(peak, 0.01);              // the bump moved the tractor
  EXPECT_LT(worst, 2e-10 * peak) << worst / peak;
}

TEST(ExponentialFastPath, OneDiscretizationServesEveryRoundingOfTheStep) {
  // 1000 steps of 1 ms with no breakpoint: t_k - t_{k-1} takes 9 distinct double values, all
  // within 1e-13 of 1 ms; the cache holds one.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -4, -0.1;
  B << 0, 1;
  eomc::rt::LtiExponential lti(A, B, 3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  double t = 0;
  for (int k = 1; k <= 1000; ++k) {
    const double t_next = k * 1e-3;
    lti.step([](double s, Eigen::VectorXd& u) { u[0] = std::sin(s); }, t, x, t_next - t);
    t = t_next;
  }
  EXPECT_EQ(lti.discretizations(), 1u);
}

TEST(EmittedRhs, SkippedInputTermsAndPaddedLanesEqualTheDenseProduct) {
  // u = 0, u with the bump's four inputs only, and every input: each against A x + B u.
  Tractor sys;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::VectorXd x(58), dx(58);
  for (auto& v : x) v = U(rng);
  for (int which = 0; which < 3; ++which) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(39);
    if (which == 1) u[8] = U(rng), u[14] = U(rng), u[26] = U(rng), u[32] = U(rng);
    if (which == 2)
      for (auto& v : u) v = U(rng);
    ASSERT_EQ(sys.rhs(0.0, x.data(), u.data(), dx.data()), 0);
    const Eigen::VectorXd dense = sys.A() * x + sys.B() * u;
    // Rounding: up to 97 terms of size 1e6 summed in another order; 1e-12 relative.
    EXPECT_LT((dx - dense).cwiseAbs().maxCoeff() / dense.cwiseAbs().maxCoeff(), 1e-12) << "case " << which;
  }
}

TEST(EmittedRhs, ANonFiniteInputReachesTheRowsThatReadIt) {
  // The input terms are skipped only for exact zeros: a NaN input is read, not skipped.
  Tractor sys;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(58), u = Eigen::VectorXd::Zero(39), dx(58);
  u[0] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_EQ(sys.rhs(0.0, x.data(), u.data(), dx.data()), 0);
  int rows = 0;
  for (Eigen::Index i = 29; i < 58; ++i)
    if (sys.B()(i, 0) != 0) {
      EXPECT_TRUE(std::isnan(dx[i])) << "row " << i;
      ++rows;
    }
  EXPECT_GT(rows, 0);
}

TEST(RungeKuttaGill, VectorizedRegistersEqualGillsTableauForAnOddSize) {
  // Three states: the two-at-a-time loop and its one-element tail. x' = A x, A lower
  // triangular with distinct decay rates; both forms are Gill's method, equal to rounding.
  Eigen::MatrixXd A(3, 3);
  A << -1, 0, 0, 0.5, -2, 0, 0.25, 0.5, -3;
  eomc::rt::Rhs f = [&](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx = A * x;
    return 0;
  };
  eomc::rt::RungeKuttaGill rkg(3);
  eomc::rt::GillTableau gill(3);
  Eigen::VectorXd a = Eigen::VectorXd::Ones(3), b = a;
  double ta = 0, tb = 0;
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(rkg.step(f, ta, a, 2e-3), eomc::rt::StepStatus::ok);
    ASSERT_EQ(gill.step(f, tb, b, 2e-3), eomc::rt::StepStatus::ok);
  }
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-13);
  // And both are the exact solution's e^{A t} x0 to fourth order ((h |A|)^4 ~ 1e-9).
  const Eigen::VectorXd exact = (A * 1.0).exp() * Eigen::VectorXd::Ones(3);
  EXPECT_LT((a - exact).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
