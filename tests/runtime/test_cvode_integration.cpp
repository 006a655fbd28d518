// The CVODE adapter (cvode_integration.hpp, reached through simulate_nonlinear with
// method = cvode) on a linear ODE with a closed form: a damped oscillator, free and forced
// through an input with a breakpoint; the model's Jacobian is the one CVODE uses, and its
// failure flags (recoverable > 0, unrecoverable < 0) reach the result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Dense>

#include "eomc/nonlinear_simulation.hpp"

namespace {

using eomc::rt::Method;
using eomc::rt::NonlinearOptions;
using eomc::rt::NonlinearProblem;
using eomc::rt::NonlinearResult;
using eomc::rt::NonlinearStatus;

// x'' + 2 zeta w x' + w^2 x = w^2 u(t), states [x, x'], one input u; no switching functions.
class Oscillator : public eomc::rt::NonlinearModel {
 public:
  double w = 10, zeta = 0.1;
  mutable int jacobian_calls = 0;
  int fail_jacobian = 0;       // returned by the first Jacobian call (then 0)
  bool wrong_jacobian = false;  // a Jacobian with the wrong stiffness (x 0.5)

  const char* model_name() const override { return "oscillator"; }
  int n_states() const override { return 2; }
  int n_inputs() const override { return 1; }
  int n_outputs() const override { return 0; }
  const char* state_name(int i) const override { return i == 0 ? "x" : "x_dot"; }
  const char* input_name(int) const override { return "u"; }
  const char* output_name(int) const override { return ""; }
  int rhs(double, const double* x, const double* u, double* dx) const override {
    dx[0] = x[1];
    dx[1] = -w * w * (x[0] - u[0]) - 2 * zeta * w * x[1];
    return 0;
  }
  int jacobian(double, const double*, const double*, double* J) const override {
    if (jacobian_calls++ == 0 && fail_jacobian != 0) return fail_jacobian;
    J[0] = 0, J[1] = -w * w * (wrong_jacobian ? 0.5 : 1.0), J[2] = 1, J[3] = -2 * zeta * w;
    return 0;
  }
  void outputs(double, const double*, const double*, double*) const override {}
  int n_events() const override { return 0; }
  const char* event_name(int) const override { return ""; }
  void events(double, const double*, const double*, double*) const override {}

  // Free response from (x0, 0): e^(-zeta w t) (cos(wd t) + zeta w / wd sin(wd t)) x0.
  double free(double t, double x0) const {
    const double wd = w * std::sqrt(1 - zeta * zeta);
    return x0 * std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
  }
};

NonlinearOptions cvode(double rtol, double atol, double dt_out) {
  NonlinearOptions o;
  o.method = Method::cvode;
  o.rtol = rtol;
  o.atol = atol;
  o.h = dt_out;
  return o;
}

TEST(CvodeIntegration, FreeOscillatorAgainstItsClosedForm) {
  Oscillator osc;
  NonlinearProblem p;
  p.x0 = Eigen::Vector2d(0.01, 0);
  p.t1 = 2;
  const NonlinearResult r = simulate_nonlinear(osc, p, cvode(1e-10, 1e-13, 0.01));
  ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
  // Samples on the grid k * 0.01 s (from CVodeGetDky inside the step) and at t1.
  ASSERT_EQ(r.samples.size(), 201u);
  EXPECT_EQ(r.samples.front().t, 0.0);
  EXPECT_EQ(r.samples.back().t, 2.0);
  double worst = 0;
  for (const auto& s : r.samples) worst = std::max(worst, std::abs(s.x[0] - osc.free(s.t, 0.01)));
  std::printf("cvode free oscillator: worst error %.3g m over %ld steps, %ld Jacobians\n", worst, r.accepted_steps,
              r.jacobian_evaluations);
  // BDF's global error is some hundred times its local tolerance (rtol 1e-10 on 0.01 m):
  // asserted 1e-9 m, a tenth of a micron.
  EXPECT_LT(worst, 1e-9);
  // The model's exact Jacobian was used (CVodeSetJacFn): counted by CVODE and by the model.
  EXPECT_GT(r.jacobian_evaluations, 0);
  EXPECT_EQ(r.jacobian_evaluations, osc.jacobian_calls);
  EXPECT_EQ(r.restarts, 0);
  EXPECT_TRUE(r.events.empty());
  EXPECT_EQ(static_cast<long>(r.steps.size()), r.accepted_steps + 1);
}

TEST(CvodeIntegration, StepInputWithABreakpoint) {
  // u = 0.02 from t = 0.5 s: from rest at 0, x = 0.02 (1 - free response) after 0.5 s; CVODE
  // restarts at the breakpoint (no step straddles the jump).
  Oscillator osc;
  NonlinearProblem p;
  p.inputs = [](double t, Eigen::VectorXd& u) { u.setConstant(1, t >= 0.5 ? 0.02 : 0.0); };
  p.breakpoints = {0.5};
  p.x0 = Eigen::Vector2d::Zero();
  p.t1 = 1.5;
  const NonlinearResult r = simulate_nonlinear(osc, p, cvode(1e-10, 1e-13, 0.01));
  ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
  EXPECT_EQ(r.restarts, 1);
  double worst = 0;
  for (const auto& s : r.samples) {
    const double want = s.t <= 0.5 ? 0.0 : 0.02 - osc.free(s.t - 0.5, 0.02);
    worst = std::max(worst, std::abs(s.x[0] - want));
  }
  EXPECT_LT(worst, 2e-9);  // as above, on a 0.02 m response
}

TEST(CvodeIntegration, JacobianFlags) {
  NonlinearProblem p;
  p.x0 = Eigen::Vector2d(0.01, 0);
  p.t1 = 1;
  // Recoverable (> 0) once: CVODE retries the step with a smaller size, and the run succeeds.
  Oscillator once;
  once.fail_jacobian = 1;
  NonlinearResult r = simulate_nonlinear(once, p, cvode(1e-10, 1e-13, 0.01));
  EXPECT_EQ(r.status, NonlinearStatus::ok) << r.message;
  EXPECT_GE(r.rejected_steps, 1);
  EXPECT_LT(std::abs(r.samples.back().x[0] - once.free(1.0, 0.01)), 1e-9);
  // Unrecoverable (< 0): the setup of the Newton matrix fails, named with CVODE's flag.
  Oscillator broken;
  broken.fail_jacobian = -1;
  r = simulate_nonlinear(broken, p, cvode(1e-10, 1e-13, 0.01));
  EXPECT_EQ(r.status, NonlinearStatus::solver_failed);
  EXPECT_NE(r.message.find("CV_LSETUP_FAIL"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("cvode stopped at t = 0 s"), std::string::npos) << r.message;
  // A wrong Jacobian (half the stiffness) only slows the Newton iteration: the error test still
  // holds the answer to the tolerance, at the cost of more convergence failures or Jacobians.
  Oscillator wrong;
  wrong.wrong_jacobian = true;
  Oscillator right;
  const NonlinearResult rw = simulate_nonlinear(wrong, p, cvode(1e-10, 1e-13, 0.01));
  const NonlinearResult rr = simulate_nonlinear(right, p, cvode(1e-10, 1e-13, 0.01));
  ASSERT_EQ(rw.status, NonlinearStatus::ok) << rw.message;
  EXPECT_LT(std::abs(rw.samples.back().x[0] - wrong.free(1.0, 0.01)), 1e-9);
  EXPECT_GE(rw.rhs_evaluations, rr.rhs_evaluations);
}

}  // namespace
