// The shared bookkeeping of a nonlinear run: validation, inputs, samples, trace, failures.
#include "eomc/nonlinear_run.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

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
  const bool fixed = options.method == NonlinearMethod::rkg || options.method == NonlinearMethod::rk4;
  dt_out_ = options.output_interval > 0 ? options.output_interval : options.h;
  if (fixed) dt_out_ = 0;  // the fixed-step loop samples every n-th step itself
  const double span = problem.t1 - problem.t0;
  if (fixed && options.h > 0) progress_every_ = std::max(1L, std::lround(span / options.h) / 100);
}

bool NonlinearRun::valid() {
  const char* method = nonlinear_method_name(options.method);
  auto bad = [&](const std::string& why) {
    result.status = NonlinearStatus::invalid_problem;
    result.message = fmt::format("{}: {}", method, why);
    result.t_stop = problem.t0;
    return false;
  };
  if (problem.x0.size() != n)
    return bad(fmt::format("the initial state has {} entries, the model {} has {} states", problem.x0.size(),
                           model.model_name(), n));
  if (!problem.x0.allFinite()) return bad("the initial state is not finite");
  if (!(std::isfinite(problem.t0) && std::isfinite(problem.t1) && problem.t1 > problem.t0))
    return bad(fmt::format("the time span [{}, {}] s is empty or not finite", problem.t0, problem.t1));
  const bool fixed = options.method == NonlinearMethod::rkg || options.method == NonlinearMethod::rk4;
  if (fixed && !(options.h > 0 && std::isfinite(options.h)))
    return bad(fmt::format("the step h = {} s must be positive", options.h));
  if (!fixed && !(options.rtol > 0 && options.atol > 0))
    return bad(fmt::format("the tolerances rtol = {} and atol = {} must be positive", options.rtol, options.atol));
  if (!(options.output_interval >= 0)) return bad("the output interval must not be negative");
  if (!fixed && !(dt_out_ > 0)) return bad("the output interval (or h) must be positive");
  u_.setZero(m);
  if (problem.inputs) {
    problem.inputs(problem.t0, u_);
    if (u_.size() != m)
      return bad(fmt::format("the inputs have {} entries, the model {} has {} inputs", u_.size(), model.model_name(), m));
  }
  events(problem.t0, problem.x0, g0);
  result.t_stop = problem.t0;
  return true;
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
  if (result.accepted_steps <= options.max_steps) return true;
  fail(NonlinearStatus::too_many_steps, t,
       fmt::format("the run needed more than {} steps (max_steps); the model may chatter at a switching surface "
                   "or the tolerance is too tight",
                   options.max_steps));
  return false;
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

std::string stopped_message(NonlinearMethod method, double t, const std::string& cause) {
  return fmt::format("{} stopped at t = {:.9g} s: {}", nonlinear_method_name(method), t, cause);
}

}  // namespace eomc::rt::detail
