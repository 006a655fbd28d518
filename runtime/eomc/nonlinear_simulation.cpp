// The nonlinear simulation driver: dopri5 with event location on its dense output and restarts,
// the fixed-step methods stepping across events, CVODE through its adapter; loss intervals.
#include "eomc/nonlinear_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "eomc/cvode_integration.hpp"
#include "eomc/dormand_prince.hpp"
#include "eomc/nonlinear_run.hpp"
#include "eomc/runge_kutta.hpp"
#include "eomc/stability.hpp"

namespace eomc::rt {


const char* nonlinear_status_name(NonlinearStatus s) {
  switch (s) {
    case NonlinearStatus::ok: return "ok";
    case NonlinearStatus::invalid_problem: return "invalid_problem";
    case NonlinearStatus::rhs_failed: return "rhs_failed";
    case NonlinearStatus::step_too_small: return "step_too_small";
    case NonlinearStatus::blew_up: return "blew_up";
    case NonlinearStatus::solver_failed: return "solver_failed";
    case NonlinearStatus::too_many_steps: return "too_many_steps";
  }
  return "?";
}

std::vector<LossInterval> loss_intervals(const std::vector<double>& g0, const std::vector<ContactEvent>& events,
                                         double t0, double t_end) {
  std::vector<LossInterval> out;
  for (int k = 0; k < static_cast<int>(g0.size()); ++k) {
    bool lifted = !detail::contact_side(g0[static_cast<size_t>(k)]);
    double begin = t0;
    for (const ContactEvent& e : events) {
      if (e.event != k || e.t > t_end) continue;
      if (!e.rising && !lifted) {
        lifted = true;
        begin = e.t;
      } else if (e.rising && lifted) {
        lifted = false;
        out.push_back({k, begin, e.t});
      }
    }
    if (lifted) out.push_back({k, begin, t_end});
  }
  std::stable_sort(out.begin(), out.end(), [](const LossInterval& a, const LossInterval& b) { return a.t_begin < b.t_begin; });
  return out;
}

namespace {

using detail::contact_side;
using detail::NonlinearRun;

Rhs model_rhs(NonlinearRun& run) {
  return [&run](double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
    dx.resize(run.n);
    return run.model.rhs(t, x.data(), run.inputs(t).data(), dx.data());
  };
}

// The first time in (a, b] where switching function k is on the side opposite to old_side, on
// the dense output state_at: Illinois (modified regula falsi) keeping a bracket [a, b] with a
// on the old side and b on the new one, to a width of tol. Returns b, the first point known to
// be on the new side. g exactly zero counts as contact (contact_side), so a release (falling)
// ends on a point with g < 0 and a touch-down (rising) may end on g = 0. When g at a is not on
// old_side (the restart after an event put the state a rounding error back across: the side was
// decided by the event, not by g's sign there) the function is back across already at a.
double locate_root(NonlinearRun& run, int k, bool old_side, double a, double b, double ga, double gb,
                   const std::function<Eigen::VectorXd(double)>& state_at, double tol) {
  if (contact_side(ga) != old_side) return a;
  Eigen::VectorXd g;
  int last = 0;  // which end moved last: -1 a, +1 b (the Illinois halving of the other end's value)
  for (int iter = 0; iter < 200 && b - a > tol; ++iter) {
    double c = gb != ga ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
    // Keep c inside the bracket and away from its ends, so each iteration shrinks it.
    const double margin = 0.25 * tol;
    if (!(c > a + margin && c < b - margin)) c = 0.5 * (a + b);
    if (c <= a || c >= b) break;  // the bracket is down to adjacent doubles
    run.events(c, state_at(c), g);
    const double gc = g[k];
    if (contact_side(gc) == old_side) {
      a = c;
      ga = gc;
      if (last == -1) gb *= 0.5;
      last = -1;
    } else {
      b = c;
      gb = gc;
      if (last == 1) ga *= 0.5;
      last = 1;
    }
  }
  return b;
}

std::string dopri5_cause(StepStatus st) {
  switch (st) {
    case StepStatus::step_too_small: return "the step became too small for the tolerance";
    case StepStatus::rhs_failed: return "the model's right-hand side failed";
    case StepStatus::blew_up: return "the state is not finite";
    case StepStatus::invalid_problem: return "the problem is not valid";
    case StepStatus::ok: break;
  }
  return "?";
}

// dopri5's cause of a failed step; a blow-up names the column that went non-finite: in the
// trial state of the step, else in the derivative at the last accepted state.
std::string dopri5_failure(NonlinearRun& run, const DormandPrince54& dp, double t, const Eigen::VectorXd& x, StepStatus st) {
  if (st != StepStatus::blew_up) return dopri5_cause(st);
  const std::string trial = run.non_finite_entry(dp.trial_state());
  if (!trial.empty())
    return fmt::format("the state is not finite: the step from t = {:.9g} s to {:.9g} s gives {}", t, dp.trial_time(), trial);
  Eigen::VectorXd dx(run.n);
  if (run.model.rhs(t, x.data(), run.inputs(t).data(), dx.data()) == 0) {
    const std::string rate = run.non_finite_entry(dx);
    if (!rate.empty()) return fmt::format("the state's derivative is not finite at t = {:.9g} s: d/dt of {}", t, rate);
  }
  return "the state or its error estimate is not finite";
}

NonlinearStatus from_step_status(StepStatus st) {
  switch (st) {
    case StepStatus::step_too_small: return NonlinearStatus::step_too_small;
    case StepStatus::rhs_failed: return NonlinearStatus::rhs_failed;
    case StepStatus::blew_up: return NonlinearStatus::blew_up;
    case StepStatus::invalid_problem: return NonlinearStatus::invalid_problem;
    case StepStatus::ok: break;
  }
  return NonlinearStatus::ok;
}

// The integration stops: t0, every breakpoint inside the span, t1.
std::vector<double> stop_times(const NonlinearProblem& p) {
  std::vector<double> stops;
  for (double b : p.breakpoints)
    if (b > p.t0 && b < p.t1) stops.push_back(b);
  stops.push_back(p.t1);
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
  return stops;
}

void run_dopri5(NonlinearRun& run) {
  const NonlinearOptions& o = run.options;
  DormandPrince54 dp(o.rtol, o.atol);
  Rhs f = model_rhs(run);
  double t = run.problem.t0;
  Eigen::VectorXd x = run.problem.x0, x_start, g_now = run.g0, g_new, g_at;
  // The side of each switching function, changed only by a located event (not by the sign of g
  // at the restart, which the step to the event may leave a rounding error on the old side, or
  // exactly zero: a release located at g = 0 is still "contact" by its sign).
  std::vector<bool> side(static_cast<size_t>(run.n_events));
  for (int k = 0; k < run.n_events; ++k) side[static_cast<size_t>(k)] = contact_side(run.g0[k]);
  std::vector<double> t_root(static_cast<size_t>(run.n_events));
  long discarded = 0;  // steps that crossed a surface, replaced by steps to the event
  auto dense = [&dp](double s) { return dp.interpolate(s); };
  double h = o.h > 0 ? o.h : 0;
  auto counters = [&] {
    run.result.rejected_steps = dp.rejected_steps() + discarded;
    run.result.rhs_evaluations = dp.rhs_evaluations();
  };
  for (double stop : stop_times(run.problem)) {
    if (t > run.problem.t0) ++run.result.restarts;  // a breakpoint: no step straddles the kink of u
    while (t < stop) {
      if (o.max_step > 0 && h > o.max_step) h = o.max_step;
      x_start = x;
      const StepStatus st = dp.step(f, t, x, h, stop);
      if (st != StepStatus::ok) {
        counters();
        return run.fail(from_step_status(st), t, dopri5_failure(run, dp, t, x, st));
      }
      if (!run.count_step(t)) return counters();
      run.events(t, x, g_new);
      // The earliest root among the functions that changed side over the step.
      const double a = dp.t_prev(), b = dp.t_curr();
      const double tol = o.event_rtol * std::max(std::abs(b), b - a);
      double t_event = b;
      bool crossed = false;
      for (int k = 0; k < run.n_events; ++k) {
        const size_t i = static_cast<size_t>(k);
        t_root[i] = std::numeric_limits<double>::infinity();
        if (contact_side(g_new[k]) == side[i]) continue;
        t_root[i] = locate_root(run, k, side[i], a, b, g_now[k], g_new[k], dense, tol);
        t_event = std::min(t_event, t_root[i]);
        crossed = true;
      }
      if (crossed) {
        // Restart from the event: the step that crossed is discarded and the integration steps
        // again from its start to the event, entirely on the old side of the kink, where f is
        // smooth (so the state there has the method's full order, which the dense output of the
        // crossing step has not); the next step starts on the new side. Every function whose
        // root is within the location tolerance of the earliest (simultaneous roots) changes
        // side there; a later root in the same step is met again by the next step.
        --run.result.accepted_steps;
        ++discarded;
        t = a;
        x = x_start;
        double h_event = t_event - a;
        while (t < t_event) {
          const StepStatus sr = dp.step(f, t, x, h_event, t_event);
          if (sr != StepStatus::ok) {
            counters();
            return run.fail(from_step_status(sr), t, dopri5_failure(run, dp, t, x, sr));
          }
          if (!run.count_step(t)) return counters();
          run.samples_until(t, [&](double s) { return s == t ? x : dp.interpolate(s); });
          if (t < t_event) run.step_point(t, x);
        }
        for (int k = 0; k < run.n_events; ++k) {
          const size_t i = static_cast<size_t>(k);
          if (t_root[i] - t_event > tol) continue;
          side[i] = !side[i];
          run.result.events.push_back({k, t, side[i], true, a, t});
        }
        run.events(t, x, g_at);
        g_now = g_at;
        ++run.result.restarts;
        // An event at the start of the step (a function back across at once) ends no step.
        if (t_event == a) {
          run.report_progress(t);
          continue;
        }
      } else {
        run.samples_until(t, [&](double s) { return s == t ? x : dp.interpolate(s); });
        g_now = g_new;
      }
      run.step_point(t, x);
      run.report_progress(t);
    }
  }
  counters();
  run.finish(t, x);
}

// The explanation of an explicit method's blow-up: the column that went non-finite and where,
// and the Jacobian at the last finite state.
std::string fixed_step_blow_up(NonlinearRun& run, double t, const Eigen::VectorXd& x, double t_next, const Eigen::VectorXd& x_next) {
  const NonlinearOptions& o = run.options;
  std::string out = fmt::format("the state is not finite: the step from t = {:.9g} s to {:.9g} s gives {}", t, t_next,
                                run.non_finite_entry(x_next));
  StabilityLimit s;
  if (!run.tangent_limit(t, x, s)) return out + " (the model's Jacobian at the last finite state is not available)";
  out += fmt::format("; the Jacobian at the last finite state has the largest eigenvalue magnitude {:.6g} 1/s", s.max_eigenvalue_magnitude);
  if (o.h > s.h_max)
    return out + fmt::format("; {} needs h < {:.6g} s there (given {:.6g} s); use a smaller step, dopri5 or cvode",
                             method_name(o.method), s.h_max, o.h);
  if (s.system_unstable) return out + " and an eigenvalue with a positive real part (the model is locally unstable there)";
  return out;
}

// Growth of a fixed-step run: an explicit method beyond its stability limit on some branch the
// run visits (contact, lifted, a stop engaged) grows geometrically there while the truth stays
// near the inputs' scale. The watch: once |x|_inf exceeds growth_factor times the scale (the
// largest |x0| or |u| so far), the tangents at the current state and at every branch met so
// far (their smallest step limit) decide; within the limits the growth is the model's own and
// the watch waits for the next factor of 10.
constexpr double growth_factor = 1e3;

void run_fixed_step(NonlinearRun& run) {
  const NonlinearOptions& o = run.options;
  const NonlinearProblem& p = run.problem;
  Rhs f = model_rhs(run);
  RungeKuttaGill rkg(run.n);
  ClassicRK4 rk4(run.n);
  const long n_steps = std::max(1L, std::lround((p.t1 - p.t0) / o.h));
  const long every = o.output_interval > 0 ? std::max(1L, std::lround(o.output_interval / o.h)) : 1;
  double t = p.t0;
  Eigen::VectorXd x = p.x0, x_prev, g_now = run.g0, g_new;
  double scale = std::max(1e-300, std::max(x.cwiseAbs().maxCoeff(), run.inputs(t).size() ? run.inputs(t).cwiseAbs().maxCoeff() : 0.0));
  double watch = growth_factor * scale;
  // The smallest step limit of the tangents at t0 and at the end of each step that crossed a
  // surface (a new branch), and where it was.
  StabilityLimit worst;
  double worst_t = p.t0;
  run.tangent_limit(p.t0, p.x0, worst);  // available: valid() checked it
  auto note_tangent = [&](double at, const Eigen::VectorXd& xs) {
    StabilityLimit s;
    if (run.tangent_limit(at, xs, s) && s.h_max < worst.h_max) {
      worst = s;
      worst_t = at;
    }
  };
  for (long k = 1; k <= n_steps; ++k) {
    // The grid t0 + k h without drift; the last step ends on t1.
    const double t_prev = t, t_target = k == n_steps ? p.t1 : p.t0 + static_cast<double>(k) * o.h;
    x_prev = x;
    const StepStatus st = o.method == Method::rkg ? rkg.step(f, t, x, t_target - t_prev)
                                                           : rk4.step(f, t, x, t_target - t_prev);
    t = t_target;
    // Failures are reported at the last good point, t_prev.
    if (st == StepStatus::rhs_failed)
      return run.fail(NonlinearStatus::rhs_failed, t_prev, "the model's right-hand side failed");
    if (st != StepStatus::ok || !x.allFinite())
      return run.fail(NonlinearStatus::blew_up, t_prev, fixed_step_blow_up(run, t_prev, x_prev, t, x));
    if (!run.count_step(t)) return;
    run.events(t, x, g_new);
    bool crossed = false;
    for (int e = 0; e < run.n_events; ++e) {
      if (contact_side(g_new[e]) == contact_side(g_now[e])) continue;
      // Stepped across: the crossing is somewhere in [t_prev, t]; g's linear interpolant places it.
      const double est = t_prev + (t - t_prev) * g_now[e] / (g_now[e] - g_new[e]);
      run.result.events.push_back({e, t, contact_side(g_new[e]), false, t_prev, std::clamp(est, t_prev, t)});
      crossed = true;
    }
    if (crossed) note_tangent(t, x);
    g_now = g_new;
    if (run.m > 0) scale = std::max(scale, run.inputs(t).cwiseAbs().maxCoeff());
    watch = std::max(watch, growth_factor * scale);
    Eigen::Index big = 0;
    const double size = x.cwiseAbs().maxCoeff(&big);
    if (size > watch) {
      note_tangent(t, x);
      if (o.h > worst.h_max)
        return run.fail(
            NonlinearStatus::blew_up, t,
            fmt::format("{} is unstable at this step: state {} ('{}') grew to {:.6g}, {:.3g} times the scale of the initial state and "
                        "the inputs ({:.3g}); the tangent (Jacobian) at t = {:.6g} s has the eigenvalue {:.6g}{:+.6g}i 1/s, which "
                        "needs h < {:.6g} s (given {:.6g} s); use a smaller step, dopri5 or cvode",
                        method_name(o.method), big, run.model.state_name(static_cast<int>(big)), x[big], size / scale,
                        scale, worst_t, worst.limiting_eigenvalue.real(), worst.limiting_eigenvalue.imag(), worst.h_max, o.h));
      while (watch < size) watch *= 10;
    }
    run.step_point(t, x);
    if (k % every == 0 && k != n_steps) run.sample(t, x);
    run.report_progress(t);
  }
  run.result.rhs_evaluations = 4 * run.result.accepted_steps;
  run.finish(t, x);
}

}  // namespace

NonlinearResult simulate_nonlinear(const NonlinearModel& model, const NonlinearProblem& problem,
                                   const NonlinearOptions& options) {
  NonlinearResult result;
  NonlinearRun run(model, problem, options, result);
  if (!run.valid()) return result;
  run.sample(problem.t0, problem.x0);
  run.step_point(problem.t0, problem.x0);
  switch (options.method) {
    case Method::dopri5: run_dopri5(run); break;
    case Method::rkg:
    case Method::rk4: run_fixed_step(run); break;
    case Method::cvode: detail::run_cvode(run); break;
    case Method::exponential: break;  // refused by valid()
  }
  return result;
}

}  // namespace eomc::rt
