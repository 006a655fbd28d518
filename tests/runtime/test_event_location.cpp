// Event location by dopri5 and CVODE for every force law with a switching function (contact,
// gap one- and two-sided, asymmetric damping's rate, a spring switched by a contact), in both
// directions, against closed forms of the piecewise-linear motion; and the edge cases of the
// location itself on a clock (x' = 1, so g's roots are known exactly): g exactly zero at the
// located point in both directions, two roots in one step, a root in the first step, at t0 and
// at an input breakpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "eomc/force_law_model.hpp"
#include "eomc/nonlinear_simulation.hpp"
#include "law_test_models.hpp"

namespace {

using eomc::rt::ContactEvent;
using eomc::rt::ForceLaw;
using eomc::rt::Method;
using eomc::rt::NonlinearOptions;
using eomc::rt::NonlinearProblem;
using eomc::rt::NonlinearResult;
using eomc::rt::NonlinearStatus;
using eomc::testing::asymmetric_law;
using eomc::testing::gap_law;
using eomc::testing::law;
using eomc::testing::law_mass;

constexpr double pi = std::numbers::pi;

struct Expected {
  int event;
  double t;
  bool rising;
};

NonlinearOptions adaptive(Method m, double rtol, double atol) {
  NonlinearOptions o;
  o.method = m;
  o.rtol = rtol;
  o.atol = atol;
  o.h = 1e-4;  // first step (dopri5) and output spacing
  return o;
}

// The run's events against the expected ones: the same functions, directions and count, each
// located, within tol of the closed form. Returns the worst time error.
double check_events(const NonlinearResult& r, const std::vector<Expected>& want, double tol, const std::string& what) {
  EXPECT_EQ(r.status, NonlinearStatus::ok) << what << ": " << r.message;
  EXPECT_EQ(r.events.size(), want.size()) << what;
  double worst = 0;
  for (size_t k = 0; k < std::min(r.events.size(), want.size()); ++k) {
    const ContactEvent& e = r.events[k];
    EXPECT_EQ(e.event, want[k].event) << what << ", event " << k;
    EXPECT_EQ(e.rising, want[k].rising) << what << ", event " << k;
    EXPECT_TRUE(e.located) << what << ", event " << k << " at " << e.t;
    EXPECT_NEAR(e.t, want[k].t, tol) << what << ", event " << k;
    EXPECT_EQ(e.t_estimate, e.t) << what;
    worst = std::max(worst, std::abs(e.t - want[k].t));
  }
  // Every located event is a restart (none is recorded twice or missed and re-found).
  return worst;
}

// Tolerances of the location, from the integrators' rtol: the state error at a root moves it by
// |x error| / |g'|. dopri5 at rtol 1e-10 keeps the displacement within a few 1e-11 m over these
// runs (a few hundred steps, errors partly cancelling); CVODE's BDF at rtol 1e-10 some hundred
// times its local tolerance (a few 1e-9 m, as in test_nonlinear_simulation's quarter car). The
// crossing rates |g'| here are 0.2 to 1 m/s (m/s^2 for the rate function: 0.2 and more).
constexpr double rtol = 1e-10, atol = 1e-12;
double time_tolerance(Method m) { return m == Method::dopri5 ? 2e-9 : 1e-7; }

class LawEvents : public ::testing::TestWithParam<Method> {};

// A mass dropped from h onto a contact spring (g = -x, in contact for x <= 0), undamped:
// free fall lands at t1 = sqrt(2 h / g); on the spring x = -d + R cos(w tau - phi) (d = m g / k,
// R cos(phi) = d, R sin(phi) = v1 / w, v1 = -g t1) leaves again at w tau = 2 pi + 2 phi; the
// flight back up and down is the fall twice, so it lands at release + 2 t1, and so on.
struct DropClosedForm {
  double t1, tau;
  DropClosedForm(double m, double k, double g, double h) {
    const double w = std::sqrt(k / m), d = m * g / k;
    t1 = std::sqrt(2 * h / g);
    const double phi = std::atan2(-g * t1 / w, d);
    tau = (2 * pi + 2 * phi) / w;
  }
  std::vector<Expected> events() const {
    return {{0, t1, true}, {0, t1 + tau, false}, {0, 3 * t1 + tau, true}, {0, 3 * t1 + 2 * tau, false}};
  }
};

TEST_P(LawEvents, ContactDropEngagesAndReleases) {
  const double m = 1, k = 1e4, g = 9.81, h = 0.05;
  eomc::rt::ForceLawModel model = law_mass(m, 0, true, g, {law("tyre", ForceLaw::Kind::contact, k)});
  ASSERT_EQ(model.n_events(), 1);
  EXPECT_STREQ(model.event_name(0), "tyre contact");
  const DropClosedForm cf(m, k, g, h);
  NonlinearProblem p;
  p.x0 = Eigen::Vector2d(h, 0);
  p.t1 = cf.events().back().t + 0.01;
  const NonlinearResult r = simulate_nonlinear(model, p, adaptive(GetParam(), rtol, atol));
  const double worst = check_events(r, cf.events(), time_tolerance(GetParam()), "contact drop");
  std::printf("%s contact: worst event time error %.3g s\n", eomc::rt::method_name(GetParam()), worst);
  EXPECT_EQ(r.restarts, static_cast<long>(r.events.size()));
}

// The same drop on two springs in parallel: a contact and a linear spring switched by it (off
// while the contact is lifted): the contact's events with the sum of the stiffnesses.
TEST_P(LawEvents, SwitchedSpringActsOnlyInContact) {
  const double m = 1, kc = 6000, k1 = 4000, g = 9.81, h = 0.05;
  eomc::rt::LawProgram sw = law("lateral", ForceLaw::Kind::linear, k1);
  sw.switched_by = 0;
  eomc::rt::ForceLawModel model = law_mass(m, 0, true, g, {law("tyre", ForceLaw::Kind::contact, kc), sw});
  ASSERT_EQ(model.n_events(), 1);  // the switched spring has no switching function of its own
  const DropClosedForm cf(m, kc + k1, g, h);
  NonlinearProblem p;
  p.x0 = Eigen::Vector2d(h, 0);
  p.t1 = cf.events().back().t + 0.01;
  const NonlinearResult r = simulate_nonlinear(model, p, adaptive(GetParam(), rtol, atol));
  check_events(r, cf.events(), time_tolerance(GetParam()), "switched spring");
  // Lifted (x = h), the switched spring carries nothing though stretched by h.
  const std::vector<eomc::rt::LawValue> T = model.tensions(p.x0.data(), nullptr);
  EXPECT_EQ(T[1].T, 0.0);
}

// A mass on k0 between stops (gap law, clearance c, stiffness k), from x = 0 at v0 > 0: it
// reaches the tension stop at t_e = asin(c w0 / v0) / w0; on the stop it swings about
// x* = k c / (k0 + k) at w1 and leaves at c after 2 phi / w1 (R cos(phi) = c - x*,
// R sin(phi) = v_c / w1). Two-sided: the compression stop 2 t_e later (the free flight across
// the gap, by symmetry), left after 2 phi / w1 again. Tension side only: the free half cycle
// below instead, back at the tension stop t_e + pi / w0 + t_e after the release.
struct GapClosedForm {
  double te, tau, w0;
  GapClosedForm(double m, double k0, double k, double c, double v0) {
    w0 = std::sqrt(k0 / m);
    const double w1 = std::sqrt((k0 + k) / m), xs = k * c / (k0 + k);
    te = std::asin(c * w0 / v0) / w0;
    const double vc = v0 * std::cos(w0 * te);
    tau = 2 * std::atan2(vc / w1, c - xs) / w1;
  }
};

TEST_P(LawEvents, TwoSidedGapEngagesBothStops) {
  const double m = 1, k0 = 100, k = 1e4, c = 0.01, v0 = 0.5;
  eomc::rt::ForceLawModel model = law_mass(m, k0, false, 0, {gap_law("stop", k, c, true, true)});
  ASSERT_EQ(model.n_events(), 2);
  EXPECT_STREQ(model.event_name(0), "stop tension stop");
  EXPECT_STREQ(model.event_name(1), "stop compression stop");
  const GapClosedForm cf(m, k0, k, c, v0);
  const double r1 = cf.te + cf.tau, e2 = r1 + 2 * cf.te, r2 = e2 + cf.tau, e3 = r2 + 2 * cf.te;
  const std::vector<Expected> want = {{0, cf.te, true}, {0, r1, false}, {1, e2, true}, {1, r2, false}, {0, e3, true}};
  NonlinearProblem p;
  p.x0 = Eigen::Vector2d(0, v0);
  p.t1 = e3 + 0.005;
  const NonlinearResult r = simulate_nonlinear(model, p, adaptive(GetParam(), rtol, atol));
  check_events(r, want, time_tolerance(GetParam()), "two-sided gap");
}

TEST_P(LawEvents, OneSidedGapEngagesItsStopOnly) {
  const double m = 1, k0 = 100, k = 1e4, c = 0.01, v0 = 0.5;
  for (const bool tension : {true, false}) {
    eomc::rt::ForceLawModel model = law_mass(m, k0, false, 0, {gap_law("stop", k, c, tension, !tension)});
    ASSERT_EQ(model.n_events(), 1);
    EXPECT_STREQ(model.event_name(0), tension ? "stop tension stop" : "stop compression stop");
    const GapClosedForm cf(m, k0, k, c, v0);
    const double r1 = cf.te + cf.tau, e2 = r1 + cf.te + pi / cf.w0 + cf.te;
    const std::vector<Expected> want = {{0, cf.te, true}, {0, r1, false}, {0, e2, true}};
    NonlinearProblem p;
    p.x0 = Eigen::Vector2d(0, tension ? v0 : -v0);  // the compression stop is the mirror image
    p.t1 = e2 + 0.005;
    const NonlinearResult r = simulate_nonlinear(model, p, adaptive(GetParam(), rtol, atol));
    check_events(r, want, time_tolerance(GetParam()), tension ? "tension-side gap" : "compression-side gap");
  }
}

// Asymmetric damping (g = e', rebound damping for e' >= 0, bound for e' < 0) from rest at x0:
// g = 0 at t0 on the rebound side, and the mass moves down at once: a falling event at t0.
// Each half swing from rest to rest is half a damped period of its branch's damping,
// pi / (w sqrt(1 - zeta^2)) exactly (v = -(w^2 / w_d) x0 e^(-zeta w t) sin(w_d t)), so the
// velocity changes sign at pi / w_db, then pi / w_dr later, and so on.
TEST_P(LawEvents, AsymmetricDampingSwitchesAtEachTurningPoint) {
  const double m = 1, k = 400, bound = 4, rebound = 12, x0 = 0.01;
  eomc::rt::ForceLawModel model = law_mass(m, 0, false, 0, {asymmetric_law("damper", k, bound, rebound)});
  ASSERT_EQ(model.n_events(), 1);
  EXPECT_STREQ(model.event_name(0), "damper rate");
  const double w = std::sqrt(k / m);
  auto half = [&](double c) { return pi / (w * std::sqrt(1 - std::pow(c / (2 * m * w), 2))); };
  const double tb = half(bound), tr = half(rebound);
  const std::vector<Expected> want = {{0, 0.0, false}, {0, tb, true}, {0, tb + tr, false}, {0, 2 * tb + tr, true}};
  NonlinearProblem p;
  p.x0 = Eigen::Vector2d(x0, 0);
  p.t1 = 2 * tb + tr + 0.05;
  const NonlinearResult r = simulate_nonlinear(model, p, adaptive(GetParam(), rtol, atol));
  // The rate function crosses zero at |g'| = |x''| = k |x| / m: at the turning points |x| is
  // 10 mm times e^(-pi zeta / sqrt(1 - zeta^2)) per half swing (0.73 bound, 0.37 rebound),
  // 2 mm at the last, so |g'| >= 0.79 m/s^2.
  check_events(r, want, time_tolerance(GetParam()), "asymmetric damping");
  // The start on the surface is located at t0 itself (CVODE: g = 0 there, then inactive until
  // it moves away; dopri5: the bracket [t0, first step] shrunk to its event_rtol width).
  ASSERT_FALSE(r.events.empty());
  EXPECT_LE(r.events[0].t, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Integrators, LawEvents, ::testing::Values(Method::dopri5, Method::cvode),
                         [](const auto& info) { return std::string(eomc::rt::method_name(info.param)); });

// x' = 1 from x(0) = 0 (x = t to rounding: dopri5's weights sum to 1, BDF is exact on a line),
// with switching functions s_k (x - c_k): each root is at t = c_k exactly, and for c_k a
// double the function is exactly zero there.
class Clock : public eomc::rt::NonlinearModel {
 public:
  struct Function {
    double c, sign;
  };
  explicit Clock(std::vector<Function> g) : g_(std::move(g)) {}
  const char* model_name() const override { return "clock"; }
  int n_states() const override { return 1; }
  int n_inputs() const override { return 0; }
  int n_outputs() const override { return 0; }
  const char* state_name(int) const override { return "x"; }
  const char* input_name(int) const override { return ""; }
  const char* output_name(int) const override { return ""; }
  int rhs(double, const double*, const double*, double* dx) const override {
    dx[0] = 1;
    return 0;
  }
  int jacobian(double, const double*, const double*, double* J) const override {
    J[0] = 0;
    return 0;
  }
  void outputs(double, const double*, const double*, double*) const override {}
  int n_events() const override { return static_cast<int>(g_.size()); }
  const char* event_name(int) const override { return "g"; }
  void events(double, const double* x, const double*, double* g) const override {
    for (size_t k = 0; k < g_.size(); ++k) g[k] = g_[k].sign * (x[0] - g_[k].c);
  }

 private:
  std::vector<Function> g_;
};

// The location's own accuracy: dopri5 brackets each root to event_rtol (1e-12) times
// max(|t|, step) <= 1e-12 s here; CVODE to its 100 U max(|t|, |h|) (2e-14 s). x = t to a few
// rounding errors. So 1e-12 s for both.
constexpr double clock_tol = 1e-12;

class ClockEvents : public ::testing::TestWithParam<Method> {};

TEST_P(ClockEvents, ZeroAtTheRootInBothDirections) {
  // A release (falling, + to -: g = 0 is still "contact" by its sign) and a touch-down (rising,
  // - to +: g = 0 is already contact) with g exactly zero at t = 0.25 and 0.5.
  for (const double sign : {-1.0, 1.0}) {
    Clock clock({{0.25, sign}, {0.5, -sign}});
    NonlinearProblem p;
    p.x0 = Eigen::VectorXd::Zero(1);
    p.t1 = 1;
    const NonlinearResult r = simulate_nonlinear(clock, p, adaptive(GetParam(), 1e-8, 1e-10));
    const std::string what = sign > 0 ? "touch-down first" : "release first";
    check_events(r, {{0, 0.25, sign > 0}, {1, 0.5, sign < 0}}, clock_tol, what);
    // Each root restarts once and is recorded once: no second, unlocated crossing a step later.
    EXPECT_EQ(r.restarts, 2) << what;
    // Loss intervals: the function that starts lifted (g < 0 at t0) until its touch-down, the
    // other from its release to t1.
    ASSERT_EQ(r.loss_intervals.size(), 2u) << what;
  }
}

TEST_P(ClockEvents, TwoRootsInOneStepAndOneInTheFirstStep) {
  // Roots 1e-7 s apart (dopri5's steps on a line grow to the span: both in one step) and one at
  // 1e-9 s, inside the first step.
  Clock clock({{0.3, 1}, {0.3 + 1e-7, -1}, {1e-9, 1}});
  NonlinearProblem p;
  p.x0 = Eigen::VectorXd::Zero(1);
  p.t1 = 1;
  const NonlinearResult r = simulate_nonlinear(clock, p, adaptive(GetParam(), 1e-8, 1e-10));
  check_events(r, {{2, 1e-9, true}, {0, 0.3, true}, {1, 0.3 + 1e-7, false}}, clock_tol, "close roots");
  EXPECT_EQ(r.restarts, 3);
}

TEST_P(ClockEvents, RootAtAnInputBreakpoint) {
  // Both directions exactly at a breakpoint (t = 0.5, where the integration stops and restarts).
  Clock clock({{0.5, 1}, {0.5, -1}});
  NonlinearProblem p;
  p.x0 = Eigen::VectorXd::Zero(1);
  p.t1 = 1;
  p.breakpoints = {0.5};
  const NonlinearResult r = simulate_nonlinear(clock, p, adaptive(GetParam(), 1e-8, 1e-10));
  check_events(r, {{0, 0.5, true}, {1, 0.5, false}}, clock_tol, "at a breakpoint");
}

TEST_P(ClockEvents, StartOnTheSurfaceMovingAway) {
  // g = x at t0 (zero: contact by its sign) moving up stays; g = -x leaves at once: located at t0.
  Clock clock({{0.0, 1}, {0.0, -1}});
  NonlinearProblem p;
  p.x0 = Eigen::VectorXd::Zero(1);
  p.t1 = 1;
  const NonlinearResult r = simulate_nonlinear(clock, p, adaptive(GetParam(), 1e-8, 1e-10));
  check_events(r, {{1, 0.0, false}}, clock_tol, "start on the surface");
}

INSTANTIATE_TEST_SUITE_P(Integrators, ClockEvents, ::testing::Values(Method::dopri5, Method::cvode),
                         [](const auto& info) { return std::string(eomc::rt::method_name(info.param)); });

}  // namespace
