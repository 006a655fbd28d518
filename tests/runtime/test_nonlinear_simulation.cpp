// The nonlinear runtime against independent solutions: a quarter car whose tyre lifts off after
// a road drop (piecewise closed form, contact times found on the analytic expression), the
// energy of an undamped bump stop, the Jacobian against finite differences, CVODE against the
// explicit methods, and CVODE's step count on a stiff tyre.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>

#include "eomc/jacobian_check.hpp"
#include "eomc/nonlinear_simulation.hpp"
#include "test_systems.hpp"

namespace {

using eomc::rt::ContactEvent;
using eomc::rt::Method;
using eomc::rt::NonlinearOptions;
using eomc::rt::NonlinearProblem;
using eomc::rt::NonlinearResult;
using eomc::rt::NonlinearStatus;
using eomc::testing::BumpStopOscillator;
using eomc::testing::LiftOffQuarterCar;
using eomc::testing::QuarterCarParameters;

// The undamped quarter car on a level road zr, phase by phase: in each phase (tyre lifted or in
// contact) the system is linear, M q'' + K q = F with constant F, and its solution is modal:
// with K phi = w^2 M phi (mass-normalised, phi^T M phi = 1), eta = phi^T M q obeys
// eta'' + w^2 eta = phi^T F, so eta = f/w^2 + (eta0 - f/w^2) cos(w tau) + eta0'/w sin(w tau), or
// eta0 + eta0' tau + f tau^2 / 2 for the rigid mode (w = 0) of the lifted phase. A phase ends
// where the penetration zr - zu(tau) changes side, found on this expression by a scan and bisection.
class ClosedFormQuarterCar {
 public:
  struct Event {
    double t;
    bool rising;
  };

  ClosedFormQuarterCar(const QuarterCarParameters& p, double zr, const Eigen::Vector4d& x0, double t_end)
      : p_(p), zr_(zr) {
    double t = 0;
    Eigen::Vector2d q = x0.head<2>(), v = x0.tail<2>();
    bool contact = zr - q[1] >= 0;
    for (;;) {
      Phase ph = make_phase(contact, t, q, v);
      phases_.push_back(ph);
      const double end = phase_end(ph, t_end - t);
      if (end < 0) break;
      const Eigen::Vector4d s = phase_state(ph, end);
      t += end;
      q = s.head<2>();
      v = s.tail<2>();
      contact = !contact;
      events_.push_back({t, contact});
    }
  }

  const std::vector<Event>& events() const { return events_; }

  Eigen::Vector4d state(double t) const {
    size_t i = 0;
    while (i + 1 < phases_.size() && phases_[i + 1].t0 <= t) ++i;
    return phase_state(phases_[i], t - phases_[i].t0);
  }

  // The penetration rate -zu' at an event (how fast g crosses zero there).
  double crossing_rate(size_t k) const { return -state(events_[k].t)[3]; }

 private:
  struct Phase {
    bool contact;
    double t0;
    Eigen::Matrix2d Phi;
    Eigen::Vector2d w2, eta0, etad0, f;
  };

  Phase make_phase(bool contact, double t0, const Eigen::Vector2d& q0, const Eigen::Vector2d& v0) const {
    const double kt = contact ? p_.kt : 0;
    Eigen::Matrix2d M = Eigen::Vector2d(p_.ms, p_.mu).asDiagonal(), K;
    K << p_.ks, -p_.ks, -p_.ks, p_.ks + kt;
    const Eigen::Vector2d F(-p_.ms * p_.g, -p_.mu * p_.g + kt * zr_);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(K, M);
    Phase ph{contact, t0, es.eigenvectors(), es.eigenvalues(), {}, {}, {}};
    ph.eta0 = ph.Phi.transpose() * M * q0;
    ph.etad0 = ph.Phi.transpose() * M * v0;
    ph.f = ph.Phi.transpose() * F;
    // The lifted phase's rigid mode: its eigenvalue is zero up to rounding (K's rows sum to 0).
    for (int i = 0; i < 2; ++i)
      if (std::abs(ph.w2[i]) < 1e-9 * ph.w2.cwiseAbs().maxCoeff()) ph.w2[i] = 0;
    return ph;
  }

  static Eigen::Vector4d phase_state(const Phase& ph, double tau) {
    Eigen::Vector2d eta, etad;
    for (int i = 0; i < 2; ++i) {
      if (ph.w2[i] == 0) {
        eta[i] = ph.eta0[i] + ph.etad0[i] * tau + 0.5 * ph.f[i] * tau * tau;
        etad[i] = ph.etad0[i] + ph.f[i] * tau;
      } else {
        const double w = std::sqrt(ph.w2[i]), s = ph.f[i] / ph.w2[i];
        eta[i] = s + (ph.eta0[i] - s) * std::cos(w * tau) + ph.etad0[i] / w * std::sin(w * tau);
        etad[i] = -(ph.eta0[i] - s) * w * std::sin(w * tau) + ph.etad0[i] * std::cos(w * tau);
      }
    }
    Eigen::Vector4d out;
    out << ph.Phi * eta, ph.Phi * etad;
    return out;
  }

  // The phase's length: the first tau where the penetration leaves the phase's side (a scan at
  // 0.1 ms, well below the fastest period of 85 ms, then bisection to 1e-15 s); -1 if none
  // before max_tau.
  double phase_end(const Phase& ph, double max_tau) const {
    auto on_side = [&](double tau) { return (zr_ - phase_state(ph, tau)[1] >= 0) == ph.contact; };
    const double scan = 1e-4;
    double a = 0, b = scan;
    while (on_side(b)) {
      a = b;
      b += scan;
      if (a > max_tau) return -1;
    }
    while (b - a > 1e-15) {
      const double c = 0.5 * (a + b);
      if (c <= a || c >= b) break;
      (on_side(c) ? a : b) = c;
    }
    return b <= max_tau ? b : -1;
  }

  QuarterCarParameters p_;
  double zr_;
  std::vector<Phase> phases_;
  std::vector<Event> events_;
};

// The road drops by `drop` at t = 0 under a car at its static equilibrium on the old level,
// deeper than the tyre's static deflection (440 kg * 9.81 / 200 kN/m = 21.6 mm): the wheel falls
// free, lands, and (undamped) hops again and again.
constexpr double drop = 0.05;
constexpr double t_end = 0.5;

NonlinearProblem drop_problem(const LiftOffQuarterCar& car) {
  NonlinearProblem p;
  p.inputs = [](double, Eigen::VectorXd& u) { u << -drop, 0.0; };
  p.x0 = car.static_equilibrium();
  p.t0 = 0;
  p.t1 = t_end;
  return p;
}

NonlinearOptions adaptive(Method method, double rtol, double atol, double dt_out = 1e-3) {
  NonlinearOptions o;
  o.method = method;
  o.rtol = rtol;
  o.atol = atol;
  o.output_interval = dt_out;
  return o;
}

// The largest difference of the displacements and of the velocities between a run's samples
// and a reference state function.
template <class F>
std::pair<double, double> sample_errors(const NonlinearResult& r, F&& reference) {
  double dz = 0, dv = 0;
  for (const auto& s : r.samples) {
    const Eigen::Vector4d want = reference(s.t);
    dz = std::max(dz, (s.x.head<2>() - want.head<2>()).cwiseAbs().maxCoeff());
    dv = std::max(dv, (s.x.tail<2>() - want.tail<2>()).cwiseAbs().maxCoeff());
  }
  return {dz, dv};
}

double worst_event_error(const NonlinearResult& r, const ClosedFormQuarterCar& cf) {
  double worst = 0;
  for (size_t k = 0; k < std::min(r.events.size(), cf.events().size()); ++k)
    worst = std::max(worst, std::abs(r.events[k].t - cf.events()[k].t));
  return worst;
}

TEST(NonlinearQuarterCar, ClosedFormHopsSeveralTimes) {
  // The reference itself: it starts lifted (p0 - drop < 0) and lands and lifts alternately.
  LiftOffQuarterCar car;
  ClosedFormQuarterCar cf(car.parameters(), -drop, car.static_equilibrium(), t_end);
  ASSERT_GE(cf.events().size(), 6u);
  for (size_t k = 0; k < cf.events().size(); ++k) EXPECT_EQ(cf.events()[k].rising, k % 2 == 0);
}

TEST(NonlinearQuarterCar, Dopri5LocatesContactEventsOfTheClosedForm) {
  LiftOffQuarterCar car;
  ClosedFormQuarterCar cf(car.parameters(), -drop, car.static_equilibrium(), t_end);
  NonlinearResult r = simulate_nonlinear(car, drop_problem(car), adaptive(Method::dopri5, 1e-12, 1e-14));
  ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
  ASSERT_EQ(r.events.size(), cf.events().size());
  for (size_t k = 0; k < r.events.size(); ++k) {
    const ContactEvent& e = r.events[k];
    EXPECT_EQ(e.event, 0);
    EXPECT_TRUE(e.located);
    EXPECT_EQ(e.rising, cf.events()[k].rising) << k;
    // Located on the dense output to 1e-12 relative; the state error at rtol 1e-12 moves the
    // root by about |x error| / |g'| (g' ~ 2 m/s): well below the 1e-8 s asked.
    EXPECT_NEAR(e.t, cf.events()[k].t, 1e-8) << "event " << k;
    EXPECT_LE(e.step_start, e.t);
  }
  // States on the output grid: at rtol 1e-12 over ~10 phases, 1e-10 m and 1e-8 m/s (the
  // velocities carry the ~100 1/s of the contact modes); measured 3e-12 m, 1.4e-10 m/s.
  const auto [dz, dv] = sample_errors(r, [&](double t) { return cf.state(t); });
  std::printf("dopri5: %zu events, worst event time error %.3g s, states %.3g m, %.3g m/s, %ld steps\n", r.events.size(),
              worst_event_error(r, cf), dz, dv, r.accepted_steps);
  EXPECT_LT(dz, 1e-10);
  EXPECT_LT(dv, 1e-8);
  // Samples on the grid k ms and at t1.
  ASSERT_EQ(r.samples.size(), 501u);
  EXPECT_DOUBLE_EQ(r.samples[250].t, 0.25);
  EXPECT_EQ(r.samples.back().t, t_end);
  // Every step is in the trace, and each event is a step's end (the restart point), so no step
  // straddles a kink.
  EXPECT_EQ(static_cast<long>(r.steps.size()), r.accepted_steps + 1);
  for (size_t k = 1; k < r.steps.size(); ++k) ASSERT_GT(r.steps[k].t, r.steps[k - 1].t);
  for (const ContactEvent& e : r.events)
    EXPECT_TRUE(std::any_of(r.steps.begin(), r.steps.end(), [&](const auto& s) { return s.t == e.t; })) << e.t;
  EXPECT_EQ(r.restarts, static_cast<long>(r.events.size()));
  // Loss intervals: lifted from t0 to the first landing, then from each lift-off to the next
  // landing; the one open at t1 (if the wheel is in the air then) ends at t1.
  const auto& ev = r.events;
  std::vector<std::pair<double, double>> want;
  want.push_back({0.0, ev[0].t});
  for (size_t k = 1; k < ev.size(); k += 2) want.push_back({ev[k].t, k + 1 < ev.size() ? ev[k + 1].t : t_end});
  ASSERT_EQ(r.loss_intervals.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(r.loss_intervals[i].event, 0);
    EXPECT_EQ(r.loss_intervals[i].t_begin, want[i].first);
    EXPECT_EQ(r.loss_intervals[i].t_end, want[i].second);
  }
}

TEST(NonlinearQuarterCar, CvodeLocatesContactEventsOfTheClosedForm) {
  LiftOffQuarterCar car;
  ClosedFormQuarterCar cf(car.parameters(), -drop, car.static_equilibrium(), t_end);
  NonlinearResult r = simulate_nonlinear(car, drop_problem(car), adaptive(Method::cvode, 1e-10, 1e-12));
  ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
  // BDF's global error is a few hundred times its local tolerance here: asserted as 3e-8 m on
  // the displacements (measured 1.2e-8 m). A root moves by the displacement error over the
  // crossing rate |zu'| (above 2 m/s at every landing and lift-off, from the closed form), and
  // CVODE locates it on its interpolant to 100 eps t: the event times are asserted to
  // 3e-8 m / (the smallest rate), 1.5e-8 s (measured 5e-9 s).
  const double dz_bound = 3e-8;
  double min_rate = 1e300;
  for (size_t k = 0; k < cf.events().size(); ++k) min_rate = std::min(min_rate, std::abs(cf.crossing_rate(k)));
  ASSERT_GT(min_rate, 2.0);
  ASSERT_EQ(r.events.size(), cf.events().size());
  for (size_t k = 0; k < r.events.size(); ++k) {
    EXPECT_TRUE(r.events[k].located);
    EXPECT_EQ(r.events[k].rising, cf.events()[k].rising);
    EXPECT_NEAR(r.events[k].t, cf.events()[k].t, dz_bound / min_rate) << "event " << k;
  }
  const auto [dz, dv] = sample_errors(r, [&](double t) { return cf.state(t); });
  std::printf("cvode: %zu events, worst event time error %.3g s, states %.3g m, %.3g m/s, %ld steps\n", r.events.size(),
              worst_event_error(r, cf), dz, dv, r.accepted_steps);
  EXPECT_LT(dz, dz_bound);
  EXPECT_LT(dv, 2e-6);
  EXPECT_GT(r.jacobian_evaluations, 0);  // the model's exact Jacobian, not CVODE's differences
  EXPECT_EQ(static_cast<long>(r.steps.size()), r.accepted_steps + 1);
  // Lifted at t0, then one interval per lift-off (the last one open at t1 if the wheel is up).
  ASSERT_EQ(r.loss_intervals.size(), 1 + r.events.size() / 2);
  EXPECT_EQ(r.loss_intervals.front().t_begin, 0.0);
  EXPECT_EQ(r.loss_intervals.front().t_end, r.events.front().t);
}

// The fixed-step methods step across the kinks: each crossing is reported in the step that
// contains the closed form's contact time, with the step's end as t.
class FixedStepCrossings : public ::testing::TestWithParam<Method> {};

TEST_P(FixedStepCrossings, ReportTheStepContainingTheContact) {
  LiftOffQuarterCar car;
  ClosedFormQuarterCar cf(car.parameters(), -drop, car.static_equilibrium(), t_end);
  NonlinearOptions o;
  o.method = GetParam();
  o.h = 1e-3;
  o.output_interval = 5e-3;
  NonlinearResult r = simulate_nonlinear(car, drop_problem(car), o);
  ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
  ASSERT_EQ(r.events.size(), cf.events().size());
  // rk4 at w h = 0.074 (the fastest mode, 74 1/s) keeps the state within ~1e-6 m here, which
  // moves a crossing by < 1e-6 s (rate > 2 m/s): the bracket may miss by that much only.
  const double slack = 1e-6;
  double worst_estimate = 0, worst_outside = 0;
  for (size_t k = 0; k < r.events.size(); ++k) {
    const ContactEvent& e = r.events[k];
    const double want = cf.events()[k].t;
    worst_estimate = std::max(worst_estimate, std::abs(e.t_estimate - want));
    worst_outside = std::max({worst_outside, e.step_start - want, want - e.t});
    EXPECT_FALSE(e.located);
    EXPECT_EQ(e.rising, cf.events()[k].rising);
    EXPECT_NEAR(e.t - e.step_start, o.h, 1e-12);
    EXPECT_LE(e.step_start - slack, want) << "event " << k;
    EXPECT_GE(e.t + slack, want) << "event " << k;
    // The linear interpolation of g over the step: g is smooth within it, so the estimate is
    // off by about g'' h^2 / (8 g') (~1e-5 s here); asserted to a tenth of the step.
    EXPECT_NEAR(e.t_estimate, want, 0.1 * o.h) << "event " << k;
  }
  std::printf("%s: worst linear estimate error %.3g s, closed form outside the bracket by %.3g s\n",
              eomc::rt::method_name(GetParam()), worst_estimate, worst_outside);
  EXPECT_EQ(r.accepted_steps, 500);
  EXPECT_EQ(r.steps.size(), 501u);
  EXPECT_EQ(r.samples.size(), 101u);  // every 5th step and t0
}

INSTANTIATE_TEST_SUITE_P(Methods, FixedStepCrossings, ::testing::Values(Method::rk4, Method::rkg),
                         [](const auto& info) { return std::string(eomc::rt::method_name(info.param)); });

TEST(NonlinearBumpStop, Dopri5ConservesEnergyOverManyImpacts) {
  BumpStopOscillator osc;
  NonlinearProblem p;
  p.x0 = Eigen::Vector2d(0, 1.0);  // 1 m/s through the centre: amplitude beyond the 10 mm gap
  p.t1 = 40;
  NonlinearResult r = simulate_nonlinear(osc, p, adaptive(Method::dopri5, 1e-10, 1e-12, 0.01));
  ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
  // Period: the flight across the gap and back plus two half cycles on the stiff stops (about
  // 0.06 s each): some 480 impacts in 40 s, each a pair of events (touch, leave).
  ASSERT_GE(r.events.size(), 800u);
  const double e0 = osc.energy(p.x0);
  double worst = 0;
  for (const auto& s : r.samples) worst = std::max(worst, std::abs(osc.energy(s.x) - e0) / e0);
  for (const auto& s : r.steps) worst = std::max(worst, std::abs(osc.energy(s.x) - e0) / e0);
  std::printf("bump stop: %zu events, worst relative energy error %.3g, %ld steps\n", r.events.size(), worst, r.accepted_steps);
  // The energy changes only by the local errors (rtol 1e-10 per step over ~5e4 steps, which
  // partly cancel; no step crosses a kink, and the state at each of the ~1000 events comes from a
  // full step to it, not from the crossing step's dense output): 2e-7 relative (measured 7e-8).
  EXPECT_LT(worst, 2e-7);
  // Both stops are hit, alternately: upper touch, upper leave, lower touch, lower leave, ...
  for (size_t k = 0; k + 1 < r.events.size(); k += 2) {
    EXPECT_EQ(r.events[k].event, r.events[k + 1].event);
    EXPECT_TRUE(r.events[k].rising);
    EXPECT_FALSE(r.events[k + 1].rising);
  }
}

// Two switching functions with the same root (two identical tyres side by side): both events
// are recorded at the one restart, in every method's bookkeeping.
class TwinTyreCar : public LiftOffQuarterCar {
 public:
  int n_events() const override { return 2; }
  const char* event_name(int k) const override { return k == 0 ? "left" : "right"; }
  void events(double t, const double* x, const double* u, double* g) const override {
    LiftOffQuarterCar::events(t, x, u, g);
    g[1] = g[0];
  }
};

TEST(NonlinearEvents, SimultaneousRootsAreRecordedTogether) {
  TwinTyreCar car;
  for (Method m : {Method::dopri5, Method::cvode}) {
    NonlinearResult r = simulate_nonlinear(car, drop_problem(car), adaptive(m, 1e-10, 1e-12));
    ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
    ASSERT_GE(r.events.size(), 12u);
    ASSERT_EQ(r.events.size() % 2, 0u);
    for (size_t k = 0; k < r.events.size(); k += 2) {
      EXPECT_EQ(r.events[k].event, 0);
      EXPECT_EQ(r.events[k + 1].event, 1);
      EXPECT_EQ(r.events[k].t, r.events[k + 1].t);
      EXPECT_EQ(r.events[k].rising, r.events[k + 1].rising);
    }
    EXPECT_EQ(r.loss_intervals.size(), 2 * (1 + r.events.size() / 4));
  }
}

// A start exactly on a switching surface (g = 0 counts as contact): moving into the stop gives
// no event until it leaves again; moving away gives the falling event at once, located at t0.
TEST(NonlinearEvents, StartOnTheSurface) {
  BumpStopOscillator osc;
  NonlinearProblem p;
  p.t1 = 0.05;
  p.x0 = Eigen::Vector2d(osc.c, 0.5);
  NonlinearResult in = simulate_nonlinear(osc, p, adaptive(Method::dopri5, 1e-10, 1e-12));
  ASSERT_EQ(in.status, NonlinearStatus::ok) << in.message;
  // Half a cycle on the stop (pi / sqrt((k0 + kb) / m) = 0.0625 s) is longer than the run.
  EXPECT_TRUE(in.events.empty());
  // The upper stop never lifted; the lower one (g = -2c) was open all along.
  ASSERT_EQ(in.loss_intervals.size(), 1u);
  EXPECT_EQ(in.loss_intervals[0].event, 1);
  EXPECT_EQ(in.loss_intervals[0].t_begin, 0.0);
  EXPECT_EQ(in.loss_intervals[0].t_end, p.t1);
  p.x0 = Eigen::Vector2d(osc.c, -0.5);
  NonlinearResult out = simulate_nonlinear(osc, p, adaptive(Method::dopri5, 1e-10, 1e-12));
  ASSERT_EQ(out.status, NonlinearStatus::ok) << out.message;
  ASSERT_GE(out.events.size(), 1u);
  EXPECT_EQ(out.events[0].event, 0);
  EXPECT_FALSE(out.events[0].rising);
  EXPECT_LT(out.events[0].t, 1e-12);
  // It crosses the 20 mm gap at 0.5 m/s (slowed a little by k0): the lower stop after ~40 ms.
  ASSERT_EQ(out.events.size(), 2u);
  EXPECT_EQ(out.events[1].event, 1);
  EXPECT_TRUE(out.events[1].rising);
  EXPECT_NEAR(out.events[1].t, 0.04, 0.002);
}

TEST(NonlinearJacobian, QuarterCarMatchesFiniteDifferences) {
  QuarterCarParameters p;
  p.cs = 1500;
  p.ct = 300;
  LiftOffQuarterCar car(p);
  const Eigen::Vector2d u(0.01, 0.2);
  // In contact (penetration 5 mm) and lifted (wheel 20 mm above the road), away from the surface.
  for (const Eigen::Vector4d& x : {Eigen::Vector4d(-0.15, 0.005, 0.3, -0.4), Eigen::Vector4d(-0.1, 0.03, -0.2, 0.5)}) {
    const auto c = eomc::rt::compare_jacobian(car, 0.0, x, u, 0.01);
    ASSERT_TRUE(c.ok);
    EXPECT_TRUE(c.straddled.empty());
    // The model is linear within a branch, so central differences are exact up to rounding:
    // eps / h_rel ~ 2e-16 / 6e-6 ~ 4e-11 relative; asserted 1e-8.
    EXPECT_LT(c.max_error, 1e-8) << "entry (" << c.row << ", " << c.col << "): " << c.exact << " vs " << c.numeric;
  }
  // On the surface the zu column differentiates across the kink: named, left out.
  const auto on = eomc::rt::compare_jacobian(car, 0.0, Eigen::Vector4d(-0.15, 0.01, 0, 0), u, 0.01);
  ASSERT_TRUE(on.ok);
  EXPECT_EQ(on.straddled, std::vector<int>{1});
}

// A Jacobian with one wrong entry (the tyre's stiffness missing from d zu''/d zu): the check
// must find it, where it is.
class WrongJacobianCar : public LiftOffQuarterCar {
 public:
  using LiftOffQuarterCar::LiftOffQuarterCar;
  int jacobian(double t, const double* x, const double* u, double* J) const override {
    LiftOffQuarterCar::jacobian(t, x, u, J);
    J[3 + 4 * 1] = -parameters().ks / parameters().mu;
    return 0;
  }
};

TEST(NonlinearJacobian, CheckFindsAWrongEntry) {
  WrongJacobianCar car;
  const auto c = eomc::rt::compare_jacobian(car, 0.0, Eigen::Vector4d(-0.15, 0.005, 0, 0), Eigen::Vector2d(0.01, 0), 0.01);
  ASSERT_TRUE(c.ok);
  EXPECT_EQ(c.row, 3);
  EXPECT_EQ(c.col, 1);
  // Hand: -(ks + kt)/mu = -5500 against -ks/mu = -500: relative error 5000 / 5500.
  EXPECT_NEAR(c.max_error, 5000.0 / 5500.0, 1e-6);
}

// A damped quarter car hopping off the drop (non-stiff): CVODE, rk4 and dopri5 agree.
TEST(NonlinearQuarterCar, CvodeAgreesWithDopri5AndRk4) {
  QuarterCarParameters p;
  p.cs = 400;
  LiftOffQuarterCar car(p);
  const NonlinearProblem prob = drop_problem(car);
  const NonlinearResult ref = simulate_nonlinear(car, prob, adaptive(Method::dopri5, 1e-12, 1e-14, 5e-3));
  const NonlinearResult cv = simulate_nonlinear(car, prob, adaptive(Method::cvode, 1e-9, 1e-11, 5e-3));
  NonlinearOptions o;
  o.method = Method::rk4;
  o.h = 1e-4;
  o.output_interval = 5e-3;
  const NonlinearResult rk = simulate_nonlinear(car, prob, o);
  ASSERT_EQ(ref.status, NonlinearStatus::ok) << ref.message;
  ASSERT_EQ(cv.status, NonlinearStatus::ok) << cv.message;
  ASSERT_EQ(rk.status, NonlinearStatus::ok) << rk.message;
  ASSERT_GE(ref.events.size(), 2u);  // it does lift and land
  ASSERT_EQ(cv.events.size(), ref.events.size());
  ASSERT_EQ(rk.events.size(), ref.events.size());
  ASSERT_EQ(cv.samples.size(), ref.samples.size());
  ASSERT_EQ(rk.samples.size(), ref.samples.size());
  double d_cv = 0, d_rk = 0;
  for (size_t i = 0; i < ref.samples.size(); ++i) {
    ASSERT_NEAR(cv.samples[i].t, ref.samples[i].t, 1e-12);
    ASSERT_NEAR(rk.samples[i].t, ref.samples[i].t, 1e-12);
    d_cv = std::max(d_cv, (cv.samples[i].x.head<2>() - ref.samples[i].x.head<2>()).cwiseAbs().maxCoeff());
    d_rk = std::max(d_rk, (rk.samples[i].x.head<2>() - ref.samples[i].x.head<2>()).cwiseAbs().maxCoeff());
  }
  // CVODE at rtol 1e-9: global error a few hundred times that on 0.2 m (as in the undamped
  // case): 1e-7 m. rk4 at h = 0.1 ms steps across the kinks, which costs it its order there
  // (a jump in the third derivative: an O(h^3) local error per crossing, ~1e-9 m): 1e-7 m.
  std::printf("damped: %zu events; cvode %.3g m, rk4 %.3g m from dopri5\n", ref.events.size(), d_cv, d_rk);
  EXPECT_LT(d_cv, 1e-7);
  EXPECT_LT(d_rk, 1e-7);
  for (size_t k = 0; k < ref.events.size(); ++k) {
    EXPECT_NEAR(cv.events[k].t, ref.events[k].t, 1e-7);
    EXPECT_LE(rk.events[k].step_start - 1e-9, ref.events[k].t);
    EXPECT_GE(rk.events[k].t + 1e-9, ref.events[k].t);
  }
}

// A stiff tyre (kt x 1e4, heavily damped: eigenvalues near -2.2e3 and -2.3e4 1/s) on a smooth
// bump. dopri5's steps are bounded by its stability region (|h lambda| <~ 3.3, h <~ 0.14 ms),
// BDF's only by the accuracy of the slow motion: far fewer steps, the same answer.
QuarterCarParameters stiff_tyre() {
  QuarterCarParameters p;
  p.kt *= 1e4;
  p.ct = 1e6;
  p.cs = 1500;
  return p;
}

NonlinearProblem bump_problem(const LiftOffQuarterCar& car) {
  NonlinearProblem p;
  // A 20 mm (1 - cos) bump from 0.1 s to 0.3 s (road acceleration at most 10 m/s^2: the tyre,
  // pressed by 4.3 kN, stays on the road).
  p.inputs = [](double t, Eigen::VectorXd& u) {
    const double a = 0.02, t0 = 0.1, T = 0.2, w = 2 * M_PI / T;
    const bool on = t > t0 && t < t0 + T;
    u << (on ? 0.5 * a * (1 - std::cos(w * (t - t0))) : 0.0), (on ? 0.5 * a * w * std::sin(w * (t - t0)) : 0.0);
  };
  p.breakpoints = {0.1, 0.3};
  p.x0 = car.static_equilibrium();
  p.t1 = 1.0;
  return p;
}

TEST(NonlinearStiffTyre, CvodeTakesFarFewerStepsThanDopri5) {
  LiftOffQuarterCar car(stiff_tyre());
  const NonlinearProblem prob = bump_problem(car);
  const NonlinearResult dp = simulate_nonlinear(car, prob, adaptive(Method::dopri5, 1e-7, 1e-10, 5e-3));
  const NonlinearResult cv = simulate_nonlinear(car, prob, adaptive(Method::cvode, 1e-7, 1e-10, 5e-3));
  ASSERT_EQ(dp.status, NonlinearStatus::ok) << dp.message;
  ASSERT_EQ(cv.status, NonlinearStatus::ok) << cv.message;
  EXPECT_TRUE(dp.events.empty());
  EXPECT_TRUE(cv.events.empty());
  // dopri5 needs at least 1 s / 0.14 ms ~ 7000 steps whatever the tolerance.
  EXPECT_GT(dp.accepted_steps, 5000);
  EXPECT_GT(static_cast<double>(dp.accepted_steps), 10.0 * static_cast<double>(cv.accepted_steps))
      << "dopri5 " << dp.accepted_steps << " steps, cvode " << cv.accepted_steps;
  ASSERT_EQ(cv.samples.size(), dp.samples.size());
  double d = 0;
  for (size_t i = 0; i < dp.samples.size(); ++i)
    d = std::max(d, (cv.samples[i].x.head<2>() - dp.samples[i].x.head<2>()).cwiseAbs().maxCoeff());
  std::printf("stiff: dopri5 %ld steps, cvode %ld steps (ratio %.3g), states %.3g m apart\n", dp.accepted_steps,
              cv.accepted_steps, static_cast<double>(dp.accepted_steps) / static_cast<double>(cv.accepted_steps), d);
  // Both at rtol 1e-7 on displacements of 0.2 m: 1e-5 m.
  EXPECT_LT(d, 1e-5);
  EXPECT_EQ(cv.restarts, 2);  // the two kinks of the road input
}

TEST(NonlinearSimulation, LossIntervalsFromInitialSignsAndEvents) {
  // Hand: function 0 lifted at t0, lands at 1, lifts at 2 (open at t_end 5); function 1 in
  // contact throughout; function 2 lifts at 3 and lands at 4.
  std::vector<ContactEvent> ev = {{0, 1.0, true, true, 0.9, 1.0}, {0, 2.0, false, true, 1.9, 2.0},
                                  {2, 3.0, false, true, 2.9, 3.0}, {2, 4.0, true, true, 3.9, 4.0}};
  const auto li = eomc::rt::loss_intervals({-1.0, 2.0, 0.0}, ev, 0.0, 5.0);
  ASSERT_EQ(li.size(), 3u);
  const double want[3][3] = {{0, 0.0, 1.0}, {0, 2.0, 5.0}, {2, 3.0, 4.0}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(li[i].event, static_cast<int>(want[i][0]));
    EXPECT_EQ(li[i].t_begin, want[i][1]);
    EXPECT_EQ(li[i].t_end, want[i][2]);
  }
}

TEST(NonlinearSimulation, BadProblemAndFailingModelGiveADiagnosis) {
  LiftOffQuarterCar car;
  NonlinearProblem p = drop_problem(car);
  p.x0 = Eigen::Vector2d(0, 0);
  NonlinearResult r = simulate_nonlinear(car, p, NonlinearOptions{});
  EXPECT_EQ(r.status, NonlinearStatus::invalid_problem);
  EXPECT_NE(r.message.find("2 entries"), std::string::npos) << r.message;

  // A rhs that fails from t = 0.1 s on: every method stops there with the cause, no throw.
  class Failing : public LiftOffQuarterCar {
   public:
    int rhs(double t, const double* x, const double* u, double* dx) const override {
      return t > 0.1 ? -1 : LiftOffQuarterCar::rhs(t, x, u, dx);
    }
  } failing;
  for (Method m : {Method::rk4, Method::dopri5, Method::cvode}) {
    NonlinearOptions o = adaptive(m, 1e-8, 1e-10);
    r = simulate_nonlinear(failing, drop_problem(failing), o);
    EXPECT_EQ(r.status, NonlinearStatus::rhs_failed) << eomc::rt::method_name(m) << ": " << r.message;
    EXPECT_NE(r.message.find("right-hand side failed"), std::string::npos) << r.message;
    EXPECT_LE(r.t_stop, 0.1 + 1e-9);
    EXPECT_GE(r.t_stop, 0.09);
  }
}

// CVODE's failures reach the result as a status and a message with CVODE's flag; the step
// limit stops any method with its own diagnosis.
TEST(NonlinearSimulation, CvodeFailuresAndTheStepLimitAreDiagnosed) {
  class NoJacobian : public LiftOffQuarterCar {
   public:
    int jacobian(double, const double*, const double*, double*) const override { return -1; }
  } no_jacobian;
  NonlinearResult r = simulate_nonlinear(no_jacobian, drop_problem(no_jacobian), adaptive(Method::cvode, 1e-8, 1e-10));
  EXPECT_EQ(r.status, NonlinearStatus::solver_failed) << r.message;
  EXPECT_NE(r.message.find("cvode stopped at t = "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("CV_LSETUP_FAIL"), std::string::npos) << r.message;

  LiftOffQuarterCar car;
  for (Method m : {Method::rk4, Method::dopri5, Method::cvode}) {
    NonlinearOptions o = adaptive(m, 1e-8, 1e-10);
    o.max_steps = 20;
    r = simulate_nonlinear(car, drop_problem(car), o);
    EXPECT_EQ(r.status, NonlinearStatus::too_many_steps) << eomc::rt::method_name(m);
    EXPECT_NE(r.message.find("more than 20 steps"), std::string::npos) << r.message;
    EXPECT_LT(r.t_stop, t_end);
  }
}

}  // namespace
