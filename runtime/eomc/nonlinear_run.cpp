// The shared bookkeeping of a nonlinear run: validation, inputs, samples, trace, failures.
#include "eomc/nonlinear_run.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "eomc/stability.hpp"

namespace eomc::rt::detail {

NonlinearRun::NonlinearRun(const NonlinearModel& model_, const NonlinearProblem& problem_,
                           const NonlinearOptions& options_, NonlinearResult& result_)
    : model(model_),
      problem(problem_),
      options(options_),
      result(result_),
      n(model_.n_states()),
      m(model_.n_inputs()),
      n_events(model_.n_events()) {
  const bool fixed = options.method == Method::rkg || options.method == Method::rk4;
  dt_out_ = options.output_interval > 0 ? options.output_interval : options.h;
  if (fixed) dt_out_ = 0;  // the fixed-step loop samples every n-th step itself
  const double span = problem.t1 - problem.t0;
  if (fixed && options.h > 0) progress_every_ = std::max(1L, std::lround(span / options.h) / 100);
}

bool NonlinearRun::valid() {
  const char* method = method_name(options.method);
  auto bad = [&](const std::string& why) {
    result.status = NonlinearStatus::invalid_problem;
    result.message = fmt::format("{}: {}", method, why);
    result.t_stop = problem.t0;
    return false;
  };
  if (options.method == Method::exponential)
    return bad("the exponential method integrates linear models; a nonlinear run takes rkg, rk4, dopri5 or cvode");
  if (problem.x0.size() != n)
    return bad(fmt::format("the initial state has {} entries, the model {} has {} states", problem.x0.size(),
                           model.model_name(), n));
  if (!problem.x0.allFinite()) return bad(fmt::format("the initial state is not finite: {}", non_finite_entry(problem.x0)));
  if (!(std::isfinite(problem.t0) && std::isfinite(problem.t1) && problem.t1 > problem.t0))
    return bad(fmt::format("the time span [{}, {}] s is empty or not finite", problem.t0, problem.t1));
  const bool fixed = options.method == Method::rkg || options.method == Method::rk4;
  const double span = problem.t1 - problem.t0;
  if (!(options.h > 0 && std::isfinite(options.h)))
    return bad(fmt::format("the step h = {} s must be positive and finite", options.h));
  if (!fixed) {
    const std::string why = tolerance_problem(options.rtol, options.atol, problem.x0);
    if (!why.empty()) return bad(why);
  }
  if (!(options.output_interval >= 0 && std::isfinite(options.output_interval)))
    return bad(fmt::format("the output interval {} s must be finite and not negative", options.output_interval));
  // The run's size, before anything is allocated: the fixed steps, the samples, the trace.
  const double words_per_sample = sample_words(n, m), words_per_step = options.record_steps ? step_point_words(n) : 0;
  double samples = 0;
  if (fixed) {
    const double steps = std::max(1.0, std::round(span / options.h));
    if (steps > max_run_steps)
      return bad(fmt::format("the step h = {:g} s over {:g} s is {:g} steps; a run may have at most {:g} (max_run_steps)", options.h,
                             span, steps, max_run_steps));
    const double every = options.output_interval > 0 ? std::max(1.0, std::round(options.output_interval / options.h)) : 1;
    samples = std::floor(steps / every) + 2;
    trace_limit_ = static_cast<long>(steps) + 1;
  } else {
    samples = std::floor(span / dt_out_) + 2;
  }
  const double words = samples * words_per_sample + (fixed ? static_cast<double>(trace_limit_) * words_per_step : 0);
  if (words > max_stored_words)
    return bad(fmt::format("{:g} output samples of {} states and {} inputs{} would store {:.3g} GB; a run may store at most {:.3g} GB "
                           "(max_stored_words); give a longer output interval{}",
                           samples, n, m, fixed && options.record_steps ? " and the trace of every step" : "", 8e-9 * words,
                           8e-9 * max_stored_words, fixed ? " or a longer step" : ""));
  words_ = samples * words_per_sample;
  u_.setZero(m);
  if (problem.inputs) {
    problem.inputs(problem.t0, u_);
    if (u_.size() != m)
      return bad(fmt::format("the inputs have {} entries, the model {} has {} inputs", u_.size(), model.model_name(), m));
    if (!u_.allFinite()) return bad(fmt::format("the inputs at t0 = {} s are not finite", problem.t0));
  }
  events(problem.t0, problem.x0, g0);
  // An explicit method at a step beyond its stability limit at the initial state (the tangent
  // there, the Jacobian of the branch the model is on) grows without bound while the model stays
  // near that state: refused, as the linear path stops such a run.
  if (fixed) {
    StabilityLimit s;
    if (!tangent_limit(problem.t0, problem.x0, s))
      return bad(fmt::format("the model's Jacobian at the initial state is not available (it failed or is not finite)"));
    if (options.h > s.h_max)
      return bad(fmt::format("the step h = {:g} s is beyond {}'s stability limit at the initial state: the tangent (Jacobian) at t = {:g} s "
                             "has the eigenvalue {:.6g}{:+.6g}i 1/s (largest magnitude {:.6g} 1/s), which needs h < {:.6g} s; use a "
                             "smaller step, dopri5 or cvode",
                             options.h, method, problem.t0, s.limiting_eigenvalue.real(), s.limiting_eigenvalue.imag(),
                             s.max_eigenvalue_magnitude, s.h_max));
  }
  result.t_stop = problem.t0;
  return true;
}

bool NonlinearRun::tangent_limit(double t, const Eigen::VectorXd& x, StabilityLimit& limit) {
  Eigen::MatrixXd J(n, n);
  if (model.jacobian(t, x.data(), inputs(t).data(), J.data()) != 0 || !J.allFinite()) return false;
  limit = rk4_step_limit(J);
  return true;
}

std::string NonlinearRun::non_finite_entry(const Eigen::VectorXd& x) const {
  std::string out;
  int listed = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (std::isfinite(x[i])) continue;
    if (++listed > 4) {
      out += ", ...";
      break;
    }
    const char* name = i < n ? model.state_name(static_cast<int>(i)) : "?";
    out += fmt::format("{}state {} ('{}') = {}", out.empty() ? "" : ", ", i, name, std::isnan(x[i]) ? "NaN" : x[i] > 0 ? "+inf" : "-inf");
  }
  return out;
}

const Eigen::VectorXd& NonlinearRun::inputs(double t) {
  u_.resize(m);
  if (problem.inputs) problem.inputs(t, u_);
  else u_.setZero();
  return u_;
}

void NonlinearRun::events(double t, const Eigen::VectorXd& x, Eigen::VectorXd& g) {
  g.resize(n_events);
  if (n_events > 0) model.events(t, x.data(), inputs(t).data(), g.data());
}

void NonlinearRun::sample(double t, const Eigen::VectorXd& x) {
  result.samples.push_back({t, x, inputs(t)});
}

void NonlinearRun::samples_until(double t_end, const std::function<Eigen::VectorXd(double)>& state_at) {
  // Grid times closer than this to t1 are t1's own sample (finish), up to rounding of k * dt.
  const double tie = 1e-9 * dt_out_;
  for (;;) {
    const double tk = problem.t0 + static_cast<double>(k_out_) * dt_out_;
    if (tk > t_end || tk >= problem.t1 - tie) break;
    sample(tk, state_at(tk));
    ++k_out_;
  }
}

void NonlinearRun::step_point(double t, const Eigen::VectorXd& x) {
  if (options.record_steps) result.steps.push_back({t, x});
}

bool NonlinearRun::count_step(double t) {
  ++result.accepted_steps;
  if (result.accepted_steps > options.max_steps) {
    fail(NonlinearStatus::too_many_steps, t,
         fmt::format("the run needed more than {} steps (max_steps); the model may chatter at a switching surface "
                     "or the tolerance is too tight",
                     options.max_steps));
    return false;
  }
  // An adaptive run's trace grows with its steps, which no check before the run can bound.
  if (options.record_steps && static_cast<double>(result.accepted_steps) * step_point_words(n) + words_ > max_stored_words) {
    fail(NonlinearStatus::too_many_steps, t,
         fmt::format("the trace of {} steps and the samples would store more than {:.3g} GB (max_stored_words); record fewer steps "
                     "(record_steps) or loosen the tolerance",
                     result.accepted_steps, 8e-9 * max_stored_words));
    return false;
  }
  return true;
}

void NonlinearRun::fail(NonlinearStatus status, double t, std::string message) {
  result.status = status;
  result.t_stop = t;
  result.message = stopped_message(options.method, t, message);
  std::vector<double> g(g0.data(), g0.data() + g0.size());
  result.loss_intervals = loss_intervals(g, result.events, problem.t0, t);
}

void NonlinearRun::finish(double t_end, const Eigen::VectorXd& x) {
  if (result.samples.empty() || result.samples.back().t < t_end) sample(t_end, x);
  result.t_stop = t_end;
  std::vector<double> g(g0.data(), g0.data() + g0.size());
  result.loss_intervals = loss_intervals(g, result.events, problem.t0, t_end);
  if (options.progress) options.progress(1.0);
}

void NonlinearRun::report_progress(double t) {
  if (!options.progress || result.accepted_steps % progress_every_ != 0) return;
  options.progress(std::clamp((t - problem.t0) / (problem.t1 - problem.t0), 0.0, 1.0));
}

std::string stopped_message(Method method, double t, const std::string& cause) {
  return fmt::format("{} stopped at t = {:.9g} s: {}", method_name(method), t, cause);
}

}  // namespace eomc::rt::detail
