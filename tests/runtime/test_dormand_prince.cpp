// DormandPrince54: closed-form accuracy, tolerance proportionality, order, dense output, statuses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "eomc/dormand_prince.hpp"

namespace {

using eomc::rt::DormandPrince54;
using eomc::rt::Rhs;
using eomc::rt::StepStatus;

// Damped oscillator x'' + 2 zeta w x' + w^2 x = 0, w = 2 pi, zeta = 0.05, x(0) = 1, x'(0) = 0.
constexpr double w = 2 * std::numbers::pi;
constexpr double zeta = 0.05;

int oscillator(double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
  dx.resize(2);
  dx << x[1], -2 * zeta * w * x[1] - w * w * x[0];
  return 0;
}

// Closed form of the underdamped case (any vibrations text): with a = zeta w, wd = w sqrt(1 -
// zeta^2), x = e^(-a t) (cos wd t + a/wd sin wd t) and x' = -e^(-a t) (w^2/wd) sin wd t.
Eigen::VectorXd oscillator_exact(double t) {
  const double a = zeta * w, wd = w * std::sqrt(1 - zeta * zeta), e = std::exp(-a * t);
  Eigen::VectorXd x(2);
  x << e * (std::cos(wd * t) + a / wd * std::sin(wd * t)), -e * w * w / wd * std::sin(wd * t);
  return x;
}

Eigen::VectorXd oscillator_start() { return Eigen::Vector2d(1, 0); }

int decay(double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
  dx = -x;
  return 0;
}

// Error at t = 3 of the oscillator integrated with rtol = atol = tol.
double oscillator_error(double tol) {
  DormandPrince54 dp(tol, tol);
  Eigen::VectorXd x = oscillator_start();
  EXPECT_EQ(dp.integrate(oscillator, 0, x, 3, nullptr, 0), StepStatus::ok);
  return (x - oscillator_exact(3)).norm();
}

TEST(DormandPrince, DampedOscillatorMatchesClosedForm) {
  DormandPrince54 dp(1e-10, 1e-10);
  Eigen::VectorXd x = oscillator_start();
  ASSERT_EQ(dp.integrate(oscillator, 0, x, 3, nullptr, 0), StepStatus::ok);
  // The global error of an error-per-step controlled 5th-order pair is of the order of the
  // tolerance (measured 4e-10); 1e-8 leaves room for the error growth over three periods.
  EXPECT_LT((x - oscillator_exact(3)).norm(), 1e-8);
  // FSAL: f(t0) and the starting-step trial, then 6 new stages per attempted step.
  EXPECT_EQ(dp.rhs_evaluations(), 2 + 6 * (dp.accepted_steps() + dp.rejected_steps()));
}

TEST(DormandPrince, GlobalErrorIsProportionalToTolerance) {
  // With local extrapolation, the controller keeps the 4th-order estimate ~ h^5 at tol, so
  // h ~ tol^(1/5); the 5th-order solution's global error is N h^6 ~ h^5 ~ tol. Cutting tol by
  // 100 should cut the error by about 100 (measured 141); 30 leaves room for the controller.
  const double coarse = oscillator_error(1e-6);
  const double fine = oscillator_error(1e-8);
  EXPECT_GT(coarse / fine, 30.0) << "coarse " << coarse << " fine " << fine;
}

TEST(DormandPrince, DenseOutputMatchesClosedFormInsideSteps) {
  DormandPrince54 dp(1e-10, 1e-10);
  Eigen::VectorXd x = oscillator_start();
  double t = 0, h = 0;
  // 50 times spread over (0, 3), none on a multiple of the steps in general.
  std::vector<double> probes;
  for (int i = 0; i < 50; ++i) probes.push_back(3.0 * (i + 0.5) / 50);
  size_t next = 0;
  while (t < 3) {
    const Eigen::VectorXd x_old = x;
    ASSERT_EQ(dp.step(oscillator, t, x, h, 3), StepStatus::ok);
    ASSERT_LE(t, 3.0);
    // The step's ends are reproduced: s = 0 gives x_old exactly, s = 1 gives x_old + (x_new -
    // x_old), within a rounding of x_new (|x'| <= 2 pi, so 1e-14 is a few ulps).
    EXPECT_LT((dp.interpolate(dp.t_prev()) - x_old).norm(), 1e-14);
    EXPECT_LT((dp.interpolate(dp.t_curr()) - x).norm(), 1e-14);
    for (; next < probes.size() && probes[next] <= dp.t_curr(); ++next) {
      ASSERT_GE(probes[next], dp.t_prev());
      // The 4th-order interpolant's own error is O((w h)^5) per step, far below the global
      // error (~1e-9, measured max 1.6e-9 over all steps), so 1e-6 is a loose bound.
      EXPECT_LT((dp.interpolate(probes[next]) - oscillator_exact(probes[next])).norm(), 1e-6)
          << "t = " << probes[next];
    }
  }
  EXPECT_EQ(t, 3.0);  // the last step is clipped to land on t_end exactly
  EXPECT_EQ(next, probes.size());
}

TEST(DormandPrince, QuadratureIsExactForPolynomials) {
  // For x' = g(t) the order conditions reduce to sum b_i c_i^(k-1) = 1/k: the 5th-order weights
  // integrate quartics exactly and the 4th-order continuous extension cubics, whatever the step.
  // The step starts at t = 1 so that every stage, k1 included, carries weight.
  Rhs quartic = [](double t, const Eigen::VectorXd&, Eigen::VectorXd& dx) {
    dx.resize(1);
    dx[0] = 5 * std::pow(t, 4);
    return 0;
  };
  Rhs cubic = [](double t, const Eigen::VectorXd&, Eigen::VectorXd& dx) {
    dx.resize(1);
    dx[0] = 4 * std::pow(t, 3);
    return 0;
  };
  DormandPrince54 loose(1e10, 1e10);  // accepts any step: one step of h = 1 from t = 1
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  double t = 1, h = 1;
  ASSERT_EQ(loose.step(quartic, t, x, h, 5), StepStatus::ok);
  EXPECT_NEAR(x[0], 32.0, 1e-12);  // x = t^5

  x.setOnes();
  t = 1;
  h = 1;
  ASSERT_EQ(loose.step(cubic, t, x, h, 5), StepStatus::ok);
  for (double s : {0.1, 0.3, 0.5, 0.9}) {
    EXPECT_NEAR(loose.interpolate(1 + s)[0], std::pow(1 + s, 4), 1e-12) << "s = " << s;  // t^4
  }
}

TEST(DormandPrince, StabilityFunctionOfOneStep) {
  // One step of x' = x with h = 1 gives R(1), R(z) = 1 + z b^T (I - z A)^-1 1 expanded from the
  // tableau with sympy: 1 + z + z^2/2 + z^3/6 + z^4/24 + z^5/120 + z^6/600.
  Rhs grow = [](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx = x;
    return 0;
  };
  DormandPrince54 loose(1e10, 1e10);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  double t = 0, h = 1;
  ASSERT_EQ(loose.step(grow, t, x, h, 5), StepStatus::ok);
  EXPECT_NEAR(x[0], 1 + 1 + 1.0 / 2 + 1.0 / 6 + 1.0 / 24 + 1.0 / 120 + 1.0 / 600, 1e-15);
}

// x' = (5 t^4, 0): the first component is a quartic quadrature, the second stays 0.
int quartic_and_zero(double t, const Eigen::VectorXd&, Eigen::VectorXd& dx) {
  dx.resize(2);
  dx << 5 * std::pow(t, 4), 0;
  return 0;
}

TEST(DormandPrince, ErrorEstimateAndControllerOnAQuartic) {
  // Both weight sets integrate cubics exactly (sum e_i c_i^k = 0 for k < 4), so from any t0,
  // x5 - x4 = 5 h^5 sum(e_i c_i^4) = 5 h^5 * 71/270000 = (71/54000) h^5 (e = b5 - b4 of the
  // tableau, summed by sympy), and x5 = t^5 exactly. From x(1) = 1 with h = 1 and atol
  // negligible, the first component's scale is rtol max(|x_old|, |x_new|) = 32 rtol; the second
  // has error 0, so the RMS norm is err = 71/54000/(32 rtol)/sqrt(2) = 0.29 for rtol = 1e-4:
  // accepted, and h grows by 0.9 err^(-1/5).
  DormandPrince54 dp(1e-4, 1e-300);
  Eigen::VectorXd x(2);
  x << 1, 0;
  double t = 1, h = 1;
  ASSERT_EQ(dp.step(quartic_and_zero, t, x, h, 5), StepStatus::ok);
  EXPECT_EQ(dp.rejected_steps(), 0);
  EXPECT_EQ(t, 2.0);
  EXPECT_NEAR(x[0], 32.0, 1e-12);
  EXPECT_NEAR(h, 0.9 * std::pow(71.0 / 54000 / (32 * 1e-4) / std::sqrt(2.0), -0.2), 1e-12);

  // From x(0) = 0 the scale is rtol h^5, so err = 71/54000/rtol/sqrt(2) whatever h. For
  // rtol = 5e-4, err = 1.86 at every h: every attempt is rejected and h shrinks by
  // 0.9 err^(-1/5) until it falls below 1e-14 max(1, |t|).
  DormandPrince54 tight(5e-4, 1e-300);
  x.setZero();
  t = 0;
  h = 0.5;
  EXPECT_EQ(tight.step(quartic_and_zero, t, x, h, 5), StepStatus::step_too_small);
  EXPECT_EQ(t, 0.0);
  EXPECT_EQ(x, Eigen::VectorXd::Zero(2));
  const double fac = 0.9 * std::pow(71.0 / 54000 / 5e-4 / std::sqrt(2.0), -0.2);
  long rejections = 0;
  for (double hh = 0.5; hh >= 1e-14; hh *= fac) ++rejections;
  EXPECT_EQ(tight.rejected_steps(), rejections);  // 138 for fac = 0.795
}

// Logistic x' = x (1 - x), x(0) = 0.1: x = 1 / (1 + 9 e^-t) (separation of variables);
// nonlinear, so that products of stages enter the error. (x' = 1 + x^2 was tried first: its
// leading error term nearly cancels and the ratios are erratic.)
int logistic(double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
  dx = x.array() * (1 - x.array());
  return 0;
}

double logistic_exact(double t) { return 1 / (1 + 9 * std::exp(-t)); }

// Global error at t = 2 after n fixed steps, taken by resetting h before each step() with a
// tolerance so loose that every step is accepted.
double fixed_step_error(int n) {
  DormandPrince54 dp(1e10, 1e10);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.1);
  double t = 0;
  for (int i = 0; i < n; ++i) {
    double h = 2.0 / n;
    EXPECT_EQ(dp.step(logistic, t, x, h, 2), StepStatus::ok);
  }
  EXPECT_EQ(t, 2.0);
  return std::abs(x[0] - logistic_exact(2));
}

// Largest error of the dense output over one step of size h from t = 0.
double dense_error(double h) {
  DormandPrince54 dp(1e10, 1e10);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.1);
  double t = 0;
  EXPECT_EQ(dp.step(logistic, t, x, h, 2), StepStatus::ok);
  double worst = 0;
  for (int i = 1; i < 20; ++i) {
    const double ti = h * i / 20;
    worst = std::max(worst, std::abs(dp.interpolate(ti)[0] - logistic_exact(ti)));
  }
  return worst;
}

TEST(DormandPrince, FixedStepOrders) {
  // Order 5: halving h divides the global error by 2^5 = 32 asymptotically (measured 37.1 and
  // 35.0 for n = 10 -> 20 -> 40, approaching 32 from above); order 4 or 6 would give 16 or 64.
  EXPECT_NEAR(fixed_step_error(10) / fixed_step_error(20), 32, 8);
  EXPECT_NEAR(fixed_step_error(20) / fixed_step_error(40), 32, 8);
  // The continuous extension is of order 4, so its local error is O(h^5): again a factor 32 per
  // halving (measured 34.5 and 33.3 for h = 0.1 -> 0.05 -> 0.025). Without the d_i term (the
  // cubic Hermite interpolant through the step's ends and slopes) it would be O(h^4): 16.
  EXPECT_NEAR(dense_error(0.1) / dense_error(0.05), 32, 6);
  EXPECT_NEAR(dense_error(0.05) / dense_error(0.025), 32, 6);
}

TEST(DormandPrince, StartingStepFollowsHairerNorsettWanner) {
  // HNW II.4 by hand for x' = -x, x(0) = 1, rtol = atol = 1e-6 (scale sc = 2e-6):
  // d0 = |x0|/sc = 5e5, d1 = |f0|/sc = 5e5, h0 = 0.01 d0/d1 = 0.01; the Euler step gives
  // f1 = -0.99, d2 = |f1 - f0|/sc/h0 = 5e5; h1 = (0.01/max(d1, d2))^(1/5) = (2e-8)^(1/5);
  // h = min(100 h0, h1) = 0.0288.
  DormandPrince54 dp(1e-6, 1e-6);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  double t = 0, h = 0;
  ASSERT_EQ(dp.step(decay, t, x, h, 10), StepStatus::ok);
  EXPECT_EQ(dp.rejected_steps(), 0);
  EXPECT_NEAR(dp.t_curr() - dp.t_prev(), std::pow(2e-8, 0.2), 1e-15);

  // x' = 0: d1 = 0 < 1e-5 gives h0 = 1e-6, and d1 = d2 = 0 gives h1 = max(1e-6, 1e-3 h0), so
  // h = 1e-6; the error is then exactly 0 and the proposal grows by the maximum factor 5.
  Rhs still = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& dx) {
    dx = Eigen::VectorXd::Zero(y.size());
    return 0;
  };
  DormandPrince54 dp0(1e-6, 1e-6);
  t = 0;
  h = 0;
  ASSERT_EQ(dp0.step(still, t, x, h, 10), StepStatus::ok);
  EXPECT_DOUBLE_EQ(t, 1e-6);
  EXPECT_DOUBLE_EQ(h, 5e-6);

  // x' = 1 from x(0) = 0: d0 = 0 < 1e-5 gives h0 = 1e-6; d1 = 1/1e-6 = 1e6, d2 = 0, so
  // h1 = (0.01/1e6)^(1/5) = 0.025 and the bound 100 h0 = 1e-4 decides.
  Rhs unit = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& dx) {
    dx = Eigen::VectorXd::Ones(y.size());
    return 0;
  };
  DormandPrince54 dp1(1e-6, 1e-6);
  x.setZero();
  t = 0;
  h = 0;
  ASSERT_EQ(dp1.step(unit, t, x, h, 10), StepStatus::ok);
  EXPECT_DOUBLE_EQ(t, 1e-4);
}

TEST(DormandPrince, NoGrowthRightAfterARetry) {
  // f fails recoverably the first time it is asked beyond t = 0.3: the step h = 1 is halved,
  // and at 0.5 the error of x' = -x at tolerance 1e-2 is small enough to ask for 5x more. After
  // a retry the proposal must not exceed the accepted step (HNW II.4).
  bool failed = false;
  Rhs f = [&](double tc, const Eigen::VectorXd& y, Eigen::VectorXd& dx) {
    dx = -y;
    if (tc > 0.3 && !failed) {
      failed = true;
      return 1;
    }
    return 0;
  };
  DormandPrince54 dp(1e-2, 1e-2);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  double t = 0, h = 1;
  ASSERT_EQ(dp.step(f, t, x, h, 5), StepStatus::ok);
  EXPECT_EQ(dp.rejected_steps(), 1);
  EXPECT_EQ(t, 0.5);
  EXPECT_EQ(h, 0.5);
}

TEST(DormandPrince, ExponentialDecayAtTightTolerance) {
  DormandPrince54 dp(1e-12, 1e-12);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  ASSERT_EQ(dp.integrate(decay, 0, x, 1, nullptr, 0), StepStatus::ok);
  // x(1) = e^-1; the global error is of the order of the tolerance (measured 2e-13).
  EXPECT_NEAR(x[0], std::exp(-1.0), 1e-11);
}

TEST(DormandPrince, IntegratesBackwardInTime) {
  DormandPrince54 dp(1e-10, 1e-10);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, std::exp(-1.0));
  ASSERT_EQ(dp.integrate(decay, 1, x, 0, nullptr, 0), StepStatus::ok);
  EXPECT_NEAR(x[0], 1.0, 1e-9);  // x' = -x backwards from x(1) = e^-1 reaches x(0) = 1
  EXPECT_DOUBLE_EQ(dp.t_curr(), 0.0);
}

TEST(DormandPrince, StiffProblemIsStabilityLimited) {
  // x' = -1000 (x - cos t), x(0) = 0. Exact: x = A cos t + B sin t - A e^(-1000 t) with
  // A = 1000^2 / (1000^2 + 1), B = 1000 / (1000^2 + 1) (undetermined coefficients).
  Rhs f = [](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx.resize(1);
    dx[0] = -1000 * (x[0] - std::cos(t));
    return 0;
  };
  DormandPrince54 dp(1e-6, 1e-6);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
  ASSERT_EQ(dp.integrate(f, 0, x, 1, nullptr, 0), StepStatus::ok);
  // Accuracy alone needs 4 steps (measured, the slow solution integrated as a quadrature); the
  // real stability interval of DOPRI5 is [-3.307, 0] (root of |R(z)| = 1, R as in
  // StabilityFunctionOfOneStep), so h <= 3.3e-3 and at least ~300 steps (measured 351).
  EXPECT_GT(dp.accepted_steps(), 100);
  // The slow solution cos t + sin t / 1000 differs from A cos t + B sin t by about 1e-6 cos t
  // (A = 1 - 1e-6), e^-1000 vanishes, and the integration error is ~ tol (measured 4e-7).
  EXPECT_NEAR(x[0], std::cos(1.0) + std::sin(1.0) / 1000, 1e-5);
}

TEST(DormandPrince, OutputsOnTheGridWithoutShorteningSteps) {
  std::vector<double> times;
  double worst = 0;
  auto record = [&](double t, const Eigen::VectorXd& x) {
    times.push_back(t);
    worst = std::max(worst, (x - oscillator_exact(t)).norm());
  };
  DormandPrince54 dp(1e-10, 1e-10);
  Eigen::VectorXd x = oscillator_start();
  ASSERT_EQ(dp.integrate(oscillator, 0, x, 3, record, 0.25), StepStatus::ok);
  // t0 = 0, then 0.25, 0.5, ..., 2.75 from the dense output, then t1 = 3: 13 outputs.
  ASSERT_EQ(times.size(), 13u);
  for (size_t i = 0; i < times.size(); ++i) {
    EXPECT_DOUBLE_EQ(times[i], 0.25 * static_cast<double>(i));
  }
  EXPECT_LT(worst, 1e-8);  // as in DampedOscillatorMatchesClosedForm

  DormandPrince54 plain(1e-10, 1e-10);
  Eigen::VectorXd y = oscillator_start();
  ASSERT_EQ(plain.integrate(oscillator, 0, y, 3, nullptr, 0), StepStatus::ok);
  EXPECT_EQ(dp.accepted_steps(), plain.accepted_steps());
  EXPECT_EQ(x, y);
}

TEST(DormandPrince, OutputGridIsRobustToRounding) {
  // 0.3 / 0.1 rounds to 2.9999999999999996, so the first grid point after t0 = 0.3 is computed
  // as 3 * 0.1 = 0.30000000000000004; it must not be output a second time.
  std::vector<double> times;
  auto record = [&](double t, const Eigen::VectorXd&) { times.push_back(t); };
  DormandPrince54 dp(1e-8, 1e-8);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  ASSERT_EQ(dp.integrate(decay, 0.3, x, 0.6, record, 0.1), StepStatus::ok);
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times.front(), 0.3);
  EXPECT_NEAR(times[1], 0.4, 1e-15);
  EXPECT_NEAR(times[2], 0.5, 1e-15);
  EXPECT_EQ(times.back(), 0.6);

  // 3 * 0.3 rounds to 0.8999999999999999, just below t1 = 0.9.
  times.clear();
  x.setOnes();
  ASSERT_EQ(dp.integrate(decay, 0, x, 0.9, record, 0.3), StepStatus::ok);
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times.back(), 0.9);
}

TEST(DormandPrince, UnrecoverableRhsFailureStopsBeforeIt) {
  Rhs f = [](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx = -x;
    return t > 0.5 ? -1 : 0;
  };
  double last_output = -1;
  int outputs = 0;
  auto record = [&](double t, const Eigen::VectorXd&) {
    last_output = t;
    ++outputs;
  };
  DormandPrince54 dp(1e-8, 1e-8);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  ASSERT_EQ(dp.integrate(f, 0, x, 1, record, 0.1), StepStatus::rhs_failed);
  // Every stage of an accepted step lies at or before its end, so t_curr <= 0.5; the failed
  // attempt started at t_curr with at most 5 times the last step and reached past 0.5.
  EXPECT_LE(dp.t_curr(), 0.5);
  EXPECT_GT(dp.t_curr() + 5 * (dp.t_curr() - dp.t_prev()), 0.5);
  EXPECT_NEAR(x[0], std::exp(-dp.t_curr()), 1e-7);  // x is the state at t_curr
  // Outputs stop at the last grid point 0.1 k inside the accepted steps; t1 = 1 is not output.
  const double last_grid = 0.1 * std::floor(dp.t_curr() / 0.1);
  EXPECT_DOUBLE_EQ(last_output, last_grid);
  EXPECT_EQ(outputs, 1 + static_cast<int>(std::lround(last_grid / 0.1)));
}

TEST(DormandPrince, RecoverableRhsFailureIsRetriedSmaller) {
  // Fails recoverably at the first three stages beyond t = 0.5, as a solver inside f might.
  int failures = 0;
  Rhs flaky = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx = -x;
    if (t > 0.5 && failures < 3) {
      ++failures;
      return 1;
    }
    return 0;
  };
  DormandPrince54 dp(1e-10, 1e-10);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  ASSERT_EQ(dp.integrate(flaky, 0, x, 1, nullptr, 0), StepStatus::ok);
  EXPECT_EQ(failures, 3);
  EXPECT_GE(dp.rejected_steps(), 3);
  EXPECT_NEAR(x[0], std::exp(-1.0), 1e-9);

  // Always failing beyond 0.5: 10 halvings, then rhs_failed; the first step starts at 0.5.
  Rhs broken = [](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dx) {
    dx = -y;
    return t > 0.5 ? 1 : 0;
  };
  DormandPrince54 dp2(1e-10, 1e-10);
  double t = 0.5, h = 0.1;
  Eigen::VectorXd y = Eigen::VectorXd::Ones(1);
  EXPECT_EQ(dp2.step(broken, t, y, h, 1), StepStatus::rhs_failed);
  EXPECT_EQ(t, 0.5);
  EXPECT_EQ(dp2.rejected_steps(), 10);
  EXPECT_EQ(dp2.rhs_evaluations(), 1 + 11);  // f(t0), then the first stage of 11 attempts

  // A failure at the starting point itself cannot be cured by a smaller step.
  DormandPrince54 dp3(1e-10, 1e-10);
  t = 0.7;
  h = 0.1;
  EXPECT_EQ(dp3.step(broken, t, y, h, 1), StepStatus::rhs_failed);
  EXPECT_EQ(t, 0.7);
  EXPECT_EQ(dp3.rhs_evaluations(), 1);
}

TEST(DormandPrince, FiniteTimeBlowUpGivesStepTooSmall) {
  // x' = x^2, x(0) = 1 has x = 1 / (1 - t): the controller shrinks h with the distance to the
  // singularity until h falls below 1e-14 max(1, |t|). The numerical solution's singularity is
  // displaced by about the tolerance (measured t = 1 + 3.6e-7 at tol 1e-6), so allow 1e-5.
  Rhs f = [](double, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx = x.array().square();
    return 0;
  };
  DormandPrince54 dp(1e-6, 1e-6);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  EXPECT_EQ(dp.integrate(f, 0, x, 2, nullptr, 0), StepStatus::step_too_small);
  EXPECT_NEAR(dp.t_curr(), 1.0, 1e-5);
  EXPECT_GT(x[0], 1e12);  // x ~ 1 / (t* - t) with t* - t ~ h / tol^(1/5) ~ 1e-13
}

TEST(DormandPrince, NonFiniteStateGivesBlewUp) {
  Rhs f = [](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx = -x;
    if (t > 0.5) dx[0] = std::nan("");
    return 0;
  };
  DormandPrince54 dp(1e-8, 1e-8);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  EXPECT_EQ(dp.integrate(f, 0, x, 1, nullptr, 0), StepStatus::blew_up);
  EXPECT_LE(dp.t_curr(), 0.5);
  EXPECT_TRUE(x.allFinite());  // the last accepted state is kept
}

}  // namespace
