// The runtime's own checks of a run before it starts (step, tolerances, the number of steps and
// the samples' memory, against the documented limits in simulation.hpp), for linear and
// nonlinear runs; an explicit method refused at a step beyond its stability limit at the
// initial state, stopped when it grows on another branch, and a non-finite state named.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "test_systems.hpp"
#include "eomc/nonlinear_simulation.hpp"
#include "eomc/simulation.hpp"
#include "eomc/stability.hpp"

namespace {

using eomc::rt::Method;
using eomc::rt::NonlinearOptions;
using eomc::rt::NonlinearProblem;
using eomc::rt::NonlinearResult;
using eomc::rt::NonlinearStatus;
using eomc::testing::LiftOffQuarterCar;
using eomc::testing::QuarterCarParameters;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
// The limit as the messages print it.
std::string fmt_limit(double h_max) { return fmt::format("needs h < {:.6g} s", h_max); }

// On its static equilibrium on a level road (in contact), for 1 s.
NonlinearProblem level_road(const LiftOffQuarterCar& car) {
  NonlinearProblem p;
  p.inputs = [](double, Eigen::VectorXd& u) { u.setZero(2); };
  p.x0 = car.static_equilibrium();
  p.t1 = 1;
  return p;
}

NonlinearOptions with(Method m, double h) {
  NonlinearOptions o;
  o.method = m;
  o.h = h;
  return o;
}

TEST(NonlinearValidation, StepMustBePositiveAndFinite) {
  LiftOffQuarterCar car;
  for (Method m : {Method::rk4, Method::rkg, Method::dopri5, Method::cvode})
    for (double h : {0.0, -1e-3, nan, inf}) {
      const NonlinearResult r = simulate_nonlinear(car, level_road(car), with(m, h));
      EXPECT_EQ(r.status, NonlinearStatus::invalid_problem) << eomc::rt::method_name(m) << " h = " << h;
      EXPECT_TRUE(has(r.message, "the step h = ")) << r.message;
      EXPECT_TRUE(r.samples.empty());
    }
}

TEST(NonlinearValidation, TolerancesOfTheAdaptiveMethods) {
  LiftOffQuarterCar car;
  // |x0|_inf is 0.218 m (the static deflections): atol may be at most 1e-3 * max(1, 0.218).
  for (Method m : {Method::dopri5, Method::cvode}) {
    for (double rtol : {0.0, -1e-8, 0.2, 1e-15, nan, inf}) {
      NonlinearOptions o = with(m, 1e-3);
      o.rtol = rtol;
      const NonlinearResult r = simulate_nonlinear(car, level_road(car), o);
      EXPECT_EQ(r.status, NonlinearStatus::invalid_problem) << "rtol " << rtol;
      EXPECT_TRUE(has(r.message, "rtol = ") && has(r.message, "[1e-14, 0.1]")) << r.message;
    }
    for (double atol : {0.0, -1e-10, 1.1e-3, nan, inf}) {
      NonlinearOptions o = with(m, 1e-3);
      o.atol = atol;
      const NonlinearResult r = simulate_nonlinear(car, level_road(car), o);
      EXPECT_EQ(r.status, NonlinearStatus::invalid_problem) << "atol " << atol;
      EXPECT_TRUE(has(r.message, "atol = ") && has(r.message, "at most 0.001")) << r.message;
    }
    // The bounds themselves are accepted.
    for (auto [rtol, atol] : {std::pair{0.1, 1e-3}, std::pair{1e-14, 1e-16}}) {
      NonlinearOptions o = with(m, 1e-2);
      o.rtol = rtol;
      o.atol = atol;
      o.max_steps = 1;  // only the checks matter here: stops after one step, not as invalid
      const NonlinearResult r = simulate_nonlinear(car, level_road(car), o);
      EXPECT_NE(r.status, NonlinearStatus::invalid_problem) << r.message;
    }
  }
  // The fixed-step methods do not use the tolerances: not checked.
  NonlinearOptions o = with(Method::rk4, 1e-3);
  o.rtol = 0;
  o.atol = -1;
  EXPECT_EQ(simulate_nonlinear(car, level_road(car), o).status, NonlinearStatus::ok);
}

TEST(NonlinearValidation, StepCountAndSamplesAreBoundedBeforeAllocating) {
  LiftOffQuarterCar car;
  // rk4 at 1e-9 s over 1 s: 1e9 steps, above max_run_steps (1e8).
  NonlinearResult r = simulate_nonlinear(car, level_road(car), with(Method::rk4, 1e-9));
  EXPECT_EQ(r.status, NonlinearStatus::invalid_problem);
  EXPECT_TRUE(has(r.message, "1e+09 steps") && has(r.message, "at most 1e+08 (max_run_steps)")) << r.message;
  EXPECT_TRUE(r.samples.empty());
  EXPECT_TRUE(r.steps.empty());
  // rk4 at 1e-7 s over 1 s: 1e7 steps are allowed, but their trace (1e7 (4 + 5) words) and
  // samples (1e7 (4 + 2 + 9) words) are 2.4e8 words: allowed too (2^28 = 2.68e8); at 2e-8 s
  // (5e7 steps) they are 1.2e9 words, 9.6 GB: refused.
  r = simulate_nonlinear(car, level_road(car), with(Method::rk4, 2e-8));
  EXPECT_EQ(r.status, NonlinearStatus::invalid_problem);
  EXPECT_TRUE(has(r.message, "would store 9.6 GB") && has(r.message, "at most 2.15 GB (max_stored_words)")) << r.message;
  // Without the trace, a sample every 1000 steps is small.
  NonlinearOptions o = with(Method::rk4, 2e-8);
  o.record_steps = false;
  o.output_interval = 2e-5;
  o.max_steps = 10;  // the run itself would be 5e7 steps: stopped after the checks
  r = simulate_nonlinear(car, level_road(car), o);
  EXPECT_EQ(r.status, NonlinearStatus::too_many_steps) << r.message;
  // The adaptive methods: the output grid at h = 1e-12 s over 1 s is 1e12 samples (the
  // --step 1e-12 override that used to grow past 20 GB).
  for (Method m : {Method::dopri5, Method::cvode}) {
    r = simulate_nonlinear(car, level_road(car), with(m, 1e-12));
    EXPECT_EQ(r.status, NonlinearStatus::invalid_problem);
    EXPECT_TRUE(has(r.message, "1e+12 output samples of 4 states and 2 inputs") && has(r.message, "(max_stored_words)")) << r.message;
    EXPECT_TRUE(r.samples.empty());
  }
}

// The issue's quarter car in contact: its wheel-hop mode, about -12.5 +- 65i 1/s, limits RK4 to
// h < ~2.9 / 66 = 0.044 s. Far beyond it rk4 and rkg grew to hundreds of metres (the truth
// stays within 0.01 m): refused from the tangent at the initial state, with the limit.
QuarterCarParameters issue_car() {
  QuarterCarParameters p;
  p.ms = 250;
  p.mu = 40;
  p.ks = 16000;
  p.cs = 1000;
  p.kt = 160000;
  return p;
}

TEST(NonlinearStability, FixedStepBeyondTheLimitAtTheInitialStateIsRefused) {
  LiftOffQuarterCar car(issue_car());
  // The tangent's limit by hand: the eigenvalues of the in-contact Jacobian.
  Eigen::Matrix4d J;
  const Eigen::Vector4d x0 = car.static_equilibrium();
  const double u[2] = {0, 0};
  car.jacobian(0, x0.data(), u, J.data());
  const eomc::rt::StabilityLimit lim = eomc::rt::rk4_step_limit(J);
  ASSERT_GT(lim.h_max, 0.03);
  ASSERT_LT(lim.h_max, 0.05);
  for (Method m : {Method::rk4, Method::rkg}) {
    NonlinearResult r = simulate_nonlinear(car, level_road(car), with(m, 0.08));
    EXPECT_EQ(r.status, NonlinearStatus::invalid_problem) << r.message;
    EXPECT_TRUE(has(r.message, "beyond " + std::string(eomc::rt::method_name(m)) + "'s stability limit at the initial state"))
        << r.message;
    EXPECT_TRUE(has(r.message, fmt_limit(lim.h_max))) << r.message;
    // Below the limit it runs, and the equilibrium stays put (to rounding, 1e-12 m).
    r = simulate_nonlinear(car, level_road(car), with(m, 0.02));
    ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
    EXPECT_LT((r.samples.back().x - x0).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// The drop of test_nonlinear_simulation (the road 50 mm below a car at rest: it starts lifted)
// at h = 0.06 s: the lifted tangent (23 1/s) allows 0.12 s, the contact one (74 1/s) 0.038 s.
// Not refused at t0; the first landings grow geometrically (|R| ~ 12 per step in contact),
// and the watch stops the run once |x| passes 1e3 times the initial scale, with the contact
// branch's limit (met at the landing) in the message.
TEST(NonlinearStability, GrowthOnAnotherBranchStopsTheRun) {
  LiftOffQuarterCar car;
  NonlinearProblem p;
  p.inputs = [](double, Eigen::VectorXd& u) { u << -0.05, 0.0; };
  p.x0 = car.static_equilibrium();
  p.t1 = 60;
  for (Method m : {Method::rk4, Method::rkg}) {
    const NonlinearResult r = simulate_nonlinear(car, p, with(m, 0.06));
    EXPECT_EQ(r.status, NonlinearStatus::blew_up) << r.message;
    EXPECT_TRUE(has(r.message, "is unstable at this step: state ")) << r.message;
    EXPECT_TRUE(has(r.message, "needs h < 0.038")) << r.message;
    EXPECT_LT(r.t_stop, p.t1);
    // Stopped before the state left the double range, with the time in the message.
    EXPECT_TRUE(r.samples.back().x.allFinite());
    EXPECT_TRUE(has(r.message, fmt::format("stopped at t = {:.9g} s", r.t_stop))) << r.message;
    std::printf("%s: %s\n", eomc::rt::method_name(m), r.message.c_str());
  }
}

// A rhs that puts NaN in zu'' from t = 0.1 s on: the message names the columns and the time.
TEST(NonlinearStability, NonFiniteStateNamesItsColumn) {
  class NanAfter : public LiftOffQuarterCar {
   public:
    int rhs(double t, const double* x, const double* u, double* dx) const override {
      LiftOffQuarterCar::rhs(t, x, u, dx);
      if (t > 0.1) dx[3] = std::numeric_limits<double>::quiet_NaN();
      return 0;
    }
  } car;
  for (Method m : {Method::rk4, Method::dopri5}) {
    NonlinearOptions o = with(m, 1e-3);
    o.max_step = 1e-3;  // dopri5's steps on the equilibrium would grow to 0.1 s and more
    const NonlinearResult r = simulate_nonlinear(car, level_road(car), o);
    EXPECT_EQ(r.status, NonlinearStatus::blew_up) << r.message;
    EXPECT_TRUE(has(r.message, "state 3 ('zu_dot') = NaN")) << r.message;
    EXPECT_NEAR(r.t_stop, 0.1, 1e-3) << r.message;
    EXPECT_TRUE(has(r.message, fmt::format("stopped at t = {:.9g} s", r.t_stop))) << r.message;
  }
}

// The linear driver's checks, in its status and message convention.
eomc::rt::SimulationProblem oscillator() {
  eomc::rt::SimulationProblem p;
  p.A = (Eigen::Matrix2d() << 0, 1, -100, -1).finished();
  p.B = Eigen::MatrixXd::Zero(2, 0);
  p.x0 = Eigen::Vector2d(0.01, 0);
  p.t1 = 1;
  return p;
}

TEST(LinearValidation, StepToleranceAndSizeAreChecked) {
  using eomc::rt::Method;
  using eomc::rt::StepStatus;
  const auto p = oscillator();
  auto run = [&](Method m, double h, auto&& tweak) {
    eomc::rt::SimulationOptions o;
    o.method = m;
    o.h = h;
    tweak(o);
    return eomc::rt::simulate(p, o);
  };
  auto none = [](eomc::rt::SimulationOptions&) {};
  for (Method m : {Method::rkg, Method::rk4, Method::dopri5, Method::exponential})
    for (double h : {0.0, -1e-3, nan, inf}) {
      const auto r = run(m, h, none);
      EXPECT_EQ(r.status, StepStatus::invalid_problem) << eomc::rt::method_name(m) << " " << h;
      EXPECT_TRUE(has(r.message, std::string(eomc::rt::method_name(m)) + ": the step h = ")) << r.message;
      EXPECT_TRUE(r.samples.empty());
    }
  auto r = run(Method::rk4, 2.0, none);
  EXPECT_TRUE(has(r.message, "longer than the time span")) << r.message;
  r = run(Method::rk4, 1e-3, [](auto& o) { o.output_every = 0; });
  EXPECT_TRUE(has(r.message, "output_every = 0")) << r.message;
  r = run(Method::dopri5, 1e-3, [](auto& o) { o.rtol = 0.5; });
  EXPECT_TRUE(has(r.message, "rtol = 0.5")) << r.message;
  r = run(Method::dopri5, 1e-3, [](auto& o) { o.atol = 0; });
  EXPECT_TRUE(has(r.message, "atol = 0")) << r.message;
  // 1e-9 s over 1 s: 1e9 steps (refused); 2e-8 s: 5e7 steps of 2 states, every one a sample
  // of 2 + 0 + 9 words: 5.5e8 words, 4.4 GB (refused; 2^28 words is 2.15 GB); 1e-6 s: 1e6
  // samples, 1.1e7 words (run).
  r = run(Method::rkg, 1e-9, none);
  EXPECT_TRUE(has(r.message, "1e+09 steps; a run may have at most 1e+08 (max_run_steps)")) << r.message;
  r = run(Method::rkg, 2e-8, none);
  EXPECT_TRUE(has(r.message, "5e+07 output samples of 2 states and 0 inputs would store 4.4 GB")) << r.message;
  EXPECT_TRUE(has(r.message, "at most 2.15 GB")) << r.message;
  r = run(Method::rkg, 1e-6, none);
  EXPECT_EQ(r.status, StepStatus::ok) << r.message;
  EXPECT_EQ(r.samples.size(), 1000001u);
  r = run(Method::dopri5, 1e-12, none);
  EXPECT_TRUE(has(r.message, "1e+12 output samples")) << r.message;
}

}  // namespace
