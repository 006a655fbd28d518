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
  }
  return "?";
}

bool parse_method(const std::string& name, Method& out) {
  for (Method m : {Method::rkg, Method::rk4, Method::dopri5, Method::exponential})
    if (name == method_name(m)) {
      out = m;
      return true;
    }
  return false;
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

SimulationResult simulate(const SimulationProblem& p, const SimulationOptions& o) {
  SimulationResult res;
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
