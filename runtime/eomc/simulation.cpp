// The simulation driver: steps, samples, splits at input breakpoints, diagnoses instability.
#include "eomc/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "eomc/dormand_prince.hpp"
#include "eomc/runge_kutta.hpp"
#include "eomc/stability.hpp"

namespace eomc::rt {

const char* method_name(Method m) {
  switch (m) {
    case Method::rkg: return "rkg";
    case Method::rk4: return "rk4";
    case Method::dopri5: return "dopri5";
    case Method::exponential: return "exponential";
    case Method::cvode: return "cvode";
  }
  return "?";
}

bool parse_method(const std::string& name, Method& out) {
  for (Method m : {Method::rkg, Method::rk4, Method::dopri5, Method::exponential, Method::cvode})
    if (name == method_name(m)) {
      out = m;
      return true;
    }
  return false;
}

std::string tolerance_problem(double rtol, double atol, const Eigen::VectorXd& x0) {
  if (!(rtol >= min_rtol && rtol <= max_rtol))
    return fmt::format("the relative tolerance rtol = {:g} must be in [{:g}, {:g}] (below {:g} the error test asks for less than "
                       "rounding; above {:g} it controls nothing)",
                       rtol, min_rtol, max_rtol, min_rtol, max_rtol);
  const double atol_max = max_atol_fraction * std::max(1.0, x0.size() ? x0.cwiseAbs().maxCoeff() : 0.0);
  if (!(atol > 0 && atol <= atol_max))
    return fmt::format("the absolute tolerance atol = {:g} must be positive and at most {:g} ({:g} times the larger of 1 and the "
                       "initial state's largest entry)",
                       atol, atol_max, max_atol_fraction);
  return "";
}


namespace {

// The explanation of an explicit method's blow-up, from the state matrix's eigenvalues.
std::string instability_message(const SimulationProblem& p, const SimulationOptions& o, double t, double size) {
  StabilityLimit s = rk4_step_limit(p.A);
  std::string out = fmt::format("{} became unstable at t = {:.6g} s (|x| = {:.3g}): the state matrix's largest eigenvalue magnitude is "
                                "{:.6g} 1/s",
                                method_name(o.method), t, size, s.max_eigenvalue_magnitude);
  if (s.system_unstable) return out + "; the model itself is unstable (an eigenvalue has a positive real part)";
  return out + fmt::format("; {} needs h < {:.6g} s (given {:.6g} s, limited by the eigenvalue {:.6g}{:+.6g}i); use a smaller step "
                           "or method = \"exponential\"",
                           method_name(o.method), s.h_max, o.h, s.limiting_eigenvalue.real(), s.limiting_eigenvalue.imag());
}

}  // namespace

namespace {

// Why a linear run is refused before it starts (empty if it is not): the sizes, the span, the
// step, the tolerances and the run's size against max_run_steps and max_stored_words.
std::string problem_error(const SimulationProblem& p, const SimulationOptions& o) {
  const Eigen::Index n = p.A.rows(), m = p.B.cols();
  if (o.method == Method::cvode) return "cvode integrates nonlinear models (simulate_nonlinear); a linear run takes rkg, rk4, dopri5 or exponential";
  if (p.A.cols() != n || p.B.rows() != n)
    return fmt::format("A is {}x{} and B {}x{}: A must be square and B have its rows", n, p.A.cols(), p.B.rows(), m);
  if (p.x0.size() != n) return fmt::format("the initial state has {} entries, the model {} states", p.x0.size(), n);
  if (!p.x0.allFinite()) return "the initial state is not finite";
  if (!(std::isfinite(p.t0) && std::isfinite(p.t1) && p.t1 > p.t0))
    return fmt::format("the time span [{}, {}] s is empty or not finite", p.t0, p.t1);
  const double span = p.t1 - p.t0;
  if (!(o.h > 0 && std::isfinite(o.h))) return fmt::format("the step h = {} s must be positive and finite", o.h);
  if (o.h > span) return fmt::format("the step h = {:g} s is longer than the time span {:g} s", o.h, span);
  if (o.output_every < 1) return fmt::format("output_every = {} must be at least 1", o.output_every);
  if (!(o.output_interval >= 0 && std::isfinite(o.output_interval)))
    return fmt::format("the output interval {} s must be finite and not negative", o.output_interval);
  double samples = 0;
  if (o.method == Method::dopri5) {
    const std::string why = tolerance_problem(o.rtol, o.atol, p.x0);
    if (!why.empty()) return why;
    const double dt_out = o.output_interval > 0 ? o.output_interval : o.h * o.output_every;
    samples = std::floor(span / dt_out) + 2;
  } else {
    const double steps = std::round(span / o.h);
    if (steps > max_run_steps)
      return fmt::format("the step h = {:g} s over {:g} s is {:g} steps; a run may have at most {:g} (max_run_steps)", o.h, span, steps,
                         max_run_steps);
    samples = std::floor(steps / o.output_every) + 2;
  }
  const double words = samples * sample_words(static_cast<int>(n), static_cast<int>(m));
  if (words > max_stored_words)
    return fmt::format("{:g} output samples of {} states and {} inputs would store {:.3g} GB; a run may store at most {:.3g} GB "
                       "(max_stored_words); keep fewer samples (output_every, output_interval) or take a longer step",
                       samples, n, m, 8e-9 * words, 8e-9 * max_stored_words);
  return "";
}

}  // namespace

SimulationResult simulate(const SimulationProblem& p, const SimulationOptions& o) {
  SimulationResult res;
  res.t_stop = p.t0;
  if (const std::string why = problem_error(p, o); !why.empty()) {
    res.status = StepStatus::invalid_problem;
    res.message = fmt::format("{}: {}", method_name(o.method), why);
    return res;
  }
  const Eigen::Index m = p.B.cols();
  Eigen::VectorXd x = p.x0;
  // u is a function of t alone, so its last value is kept: a Runge-Kutta step asks for it at
  // t + h/2 twice and at t + h, where the next step and the driver's checks ask again.
  double cached_t = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd cached_u = Eigen::VectorXd::Zero(m);
  auto input_at = [&](double t) -> const Eigen::VectorXd& {
    if (t != cached_t) {  // NaN at first: never equal
      if (p.inputs) p.inputs(t, cached_u);
      else cached_u.setZero();
      cached_t = t;
    }
    return cached_u;
  };
  Rhs f = [&](double t, const Eigen::VectorXd& xs, Eigen::VectorXd& dx) {
    const Eigen::VectorXd& us = input_at(t);
    if (p.rhs) return p.rhs(t, xs, us, dx);
    dx.noalias() = p.A * xs;
    dx.noalias() += p.B * us;
    return 0;
  };
  auto record = [&](double t, const Eigen::VectorXd& xs) { res.samples.push_back({t, xs, input_at(t)}); };
  const double span = p.t1 - p.t0;
  auto report = [&](double t) {
    if (o.progress) o.progress(std::clamp((t - p.t0) / span, 0.0, 1.0));
  };

  double t = p.t0;
  record(t, x);
  if (o.method == Method::dopri5) {
    DormandPrince54 dp(o.rtol, o.atol);
    // Restart at each breakpoint so that no step straddles a kink of the input.
    std::vector<double> stops;
    for (double b : p.breakpoints)
      if (b > p.t0 && b < p.t1) stops.push_back(b);
    stops.push_back(p.t1);
    std::sort(stops.begin(), stops.end());
    double dt_out = o.output_interval > 0 ? o.output_interval : o.h * o.output_every;
    double next_out = p.t0 + dt_out;
    for (double stop : stops) {
      double h = o.h;
      while (t < stop - 1e-15 * std::max(1.0, std::fabs(stop))) {
        StepStatus st = dp.step(f, t, x, h, stop);
        ++res.steps;
        if (st != StepStatus::ok) {
          res.status = st;
          res.t_stop = t;
          res.message = fmt::format("dopri5 stopped at t = {:.6g} s: {}", t,
                                    st == StepStatus::step_too_small ? "the step became too small for the tolerance"
                                    : st == StepStatus::rhs_failed   ? "the right-hand side failed"
                                                                     : "the state is not finite");
          return res;
        }
        while (next_out <= t + 1e-12 * dt_out) {
          record(next_out, dp.interpolate(std::min(next_out, t)));
          next_out += dt_out;
        }
        report(t);
      }
    }
    if (res.samples.back().t < p.t1 - 1e-12) record(p.t1, x);
    res.t_stop = t;
    return res;
  }

  const long n_steps = std::lround(span / o.h);
  double scale = std::max(1e-300, x.cwiseAbs().maxCoeff());
  StabilityLimit limit;
  bool have_limit = false;
  RungeKuttaGill rkg(x.size());
  ClassicRK4 rk4(x.size());
  LtiExponential* expo = nullptr;
  std::unique_ptr<LtiExponential> expo_owner;
  // The exponential method's cost grows with the inputs it carries: keep the active ones only.
  std::vector<int> active = p.active_inputs;
  if (active.empty())
    for (int k = 0; k < static_cast<int>(m); ++k) active.push_back(k);
  InputFunction active_inputs = [&](double t, Eigen::VectorXd& ua) {
    const Eigen::VectorXd& full = input_at(t);
    ua.resize(static_cast<Eigen::Index>(active.size()));
    for (size_t k = 0; k < active.size(); ++k) ua[static_cast<Eigen::Index>(k)] = full[active[k]];
  };
  if (o.method == Method::exponential) {
    Eigen::MatrixXd B_active(p.B.rows(), static_cast<Eigen::Index>(active.size()));
    for (size_t k = 0; k < active.size(); ++k) B_active.col(static_cast<Eigen::Index>(k)) = p.B.col(active[k]);
    expo_owner = std::make_unique<LtiExponential>(p.A, B_active, o.input_degree);
    expo = expo_owner.get();
  }
  for (long k = 1; k <= n_steps; ++k) {
    const double t_target = p.t0 + static_cast<double>(k) * o.h;
    StepStatus st;
    if (expo) {
      // Split the step at input breakpoints: the interpolating polynomial needs a smooth input.
      // An unsplit step is o.h itself, so that every one reuses one discretization however
      // the grid's times round; the parts of a split step are met once, and applied without
      // forming their exponentials.
      st = StepStatus::ok;
      bool split = false;
      for (double b : p.breakpoints)
        if (b > t + 1e-12 && b < t_target - 1e-12 && st == StepStatus::ok) {
          st = expo->step(active_inputs, t, x, b - t, false);
          split = true;
        }
      if (st == StepStatus::ok) st = split ? expo->step(active_inputs, t, x, t_target - t, false) : expo->step(active_inputs, t, x, o.h);
    } else if (o.method == Method::rkg) {
      st = rkg.step(f, t, x, o.h);
    } else {
      st = rk4.step(f, t, x, o.h);
    }
    t = t_target;  // no drift of the time grid
    ++res.steps;
    if (m > 0) scale = std::max(scale, input_at(t).cwiseAbs().maxCoeff());
    const double size = x.cwiseAbs().maxCoeff();
    bool runaway = false;
    if (st == StepStatus::ok && !expo && size > 1e3 * scale) {
      if (!have_limit) {
        limit = rk4_step_limit(p.A);
        have_limit = true;
      }
      runaway = o.h > limit.h_max || limit.system_unstable;
    }
    if (st != StepStatus::ok || runaway) {
      res.status = st == StepStatus::rhs_failed ? st : StepStatus::blew_up;
      res.t_stop = t;
      res.message = st == StepStatus::rhs_failed ? fmt::format("the right-hand side failed at t = {:.6g} s", t)
                                                 : instability_message(p, o, t, size);
      return res;
    }
    if (k % o.output_every == 0 || k == n_steps) record(t, x);
    if (k % std::max(1L, n_steps / 100) == 0) report(t);
  }
  res.t_stop = t;
  return res;
}

}  // namespace eomc::rt
