// Bookkeeping shared by the nonlinear integrators (internal to the runtime): inputs, the output
// grid, the step trace, event sides, failures, so that dopri5, the fixed-step methods and the
// CVODE adapter record a run the same way.
#pragma once

#include <functional>
#include <string>

#include <Eigen/Dense>

#include "eomc/nonlinear_simulation.hpp"
#include "eomc/stability.hpp"

namespace eomc::rt::detail {

// The side of a switching function: true in contact (g >= 0, the branch whose Jacobian the model
// gives on the surface), false lifted. An event is a change of side.
inline bool contact_side(double g) { return g >= 0; }

class NonlinearRun {
 public:
  NonlinearRun(const NonlinearModel& model, const NonlinearProblem& problem, const NonlinearOptions& options,
               NonlinearResult& result);

  // Checks the problem and options (see NonlinearOptions: the step, the tolerances, the run's
  // size against max_run_steps and max_stored_words, a fixed step against the stability limit
  // at the initial state); on failure sets the result's status and message.
  bool valid();
  // The RK4 step limit of the model's tangent (Jacobian) at (t, x); false if it is not available.
  bool tangent_limit(double t, const Eigen::VectorXd& x, StabilityLimit& limit);
  // "state i ('name') = NaN, ..." for the non-finite entries of a state vector (the first four);
  // empty if there are none.
  std::string non_finite_entry(const Eigen::VectorXd& x) const;

  const NonlinearModel& model;
  const NonlinearProblem& problem;
  const NonlinearOptions& options;
  NonlinearResult& result;
  const int n, m, n_events;

  // u(t) in a buffer of this run (valid until the next call).
  const Eigen::VectorXd& inputs(double t);
  // g(t, x) into g (resized to n_events).
  void events(double t, const Eigen::VectorXd& x, Eigen::VectorXd& g);
  // The samples at the output grid times in (last sample, t_end], the state from state_at.
  void samples_until(double t_end, const std::function<Eigen::VectorXd(double)>& state_at);
  void sample(double t, const Eigen::VectorXd& x);
  void step_point(double t, const Eigen::VectorXd& x);
  // Counts a step; false (and the run failed with too_many_steps) past options.max_steps.
  bool count_step(double t);
  void fail(NonlinearStatus status, double t, std::string message);
  // The last sample at t_end (if not on the grid already), the loss intervals up to t_end.
  void finish(double t_end, const Eigen::VectorXd& x);
  void report_progress(double t);

  Eigen::VectorXd g0;  // the switching functions at (t0, x0)

 private:
  Eigen::VectorXd u_, u_sample_;
  double dt_out_ = 0;  // output grid spacing (adaptive methods)
  long k_out_ = 1;     // index of the next grid time t0 + k * dt_out
  long progress_every_ = 100;  // adaptive methods: every 100 steps; fixed: 1 % of the run
  long trace_limit_ = 0;       // fixed-step methods: the trace's length
  double words_ = 0;           // the samples' size, as counted against max_stored_words
};

// "<method> stopped at t = ... s: <cause>" in the runtime's diagnosis style.
std::string stopped_message(Method method, double t, const std::string& cause);

}  // namespace eomc::rt::detail
