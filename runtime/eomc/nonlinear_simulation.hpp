// Time integration of a nonlinear model (rt::NonlinearModel) with contact events: the adaptive
// method and CVODE locate each root of a switching function and restart there, so no step
// straddles a kink of the force law; the fixed-step methods step across and say so. A root is
// found when g has changed side at the ends of a step: a contact that closes and opens again
// within one step goes unseen (bound the step with max_step if that matters). Each function's
// side (contact for g >= 0) is kept by the run and changed only by its events: a located root
// decides the new side by its direction (CVODE's root direction; dopri5's bracket), not by the
// sign of g at the restart point, which may be exactly zero or a rounding error back across.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "eomc/lti_exponential.hpp"
#include "eomc/nonlinear_model.hpp"
#include "eomc/simulation.hpp"

namespace eomc::rt {

// The nonlinear runs take rt::Method (simulation.hpp) like the linear ones; the earlier name
// stays for applications written against it.
using NonlinearMethod = Method;

struct NonlinearProblem {
  InputFunction inputs;             // u(t), size model.n_inputs(); empty: u = 0
  std::vector<double> breakpoints;  // times where u kinks: dopri5 and CVODE restart there
  Eigen::VectorXd x0;
  double t0 = 0, t1 = 1;
};

struct NonlinearOptions {
  Method method = Method::dopri5;
  double h = 1e-3;               // fixed step (rkg, rk4); first step tried by dopri5; cvode
                                 // chooses its own. Positive and finite for every method (it is
                                 // the output spacing when output_interval is 0); a fixed-step
                                 // run has at most max_run_steps steps and h within the RK4
                                 // stability limit of the model's tangent at (t0, x0)
  double output_interval = 0;    // samples at t0 + k * output_interval (0: every h); fixed-step
                                 // methods sample every round(output_interval / h)-th step. The
                                 // samples and the trace may hold at most max_stored_words
  double rtol = 1e-8, atol = 1e-10;  // dopri5, cvode: the rules of tolerance_problem()
                                     // (simulation.hpp): rtol in [1e-14, 0.1], 0 < atol <=
                                     // 1e-3 max(1, |x0|_inf)
  double max_step = 0;           // dopri5, cvode: largest step (<= 0: unbounded)
  double event_rtol = 1e-12;     // dopri5: root bracket width relative to max(|t|, step)
  long max_steps = 10'000'000;   // all methods: the run stops with a diagnosis after this many steps
  bool record_steps = true;      // keep every step's (t, x) in NonlinearResult::steps
  std::function<void(double fraction)> progress;  // called as the run advances
};

enum class NonlinearStatus {
  ok = 0,
  invalid_problem,  // refused before stepping: x0 of the wrong size or not finite, t1 <= t0,
                    // h not positive or not finite, a tolerance outside its rule, the run
                    // above max_run_steps or max_stored_words, a fixed step beyond the
                    // stability limit at the initial state
  rhs_failed,       // the model's rhs, jacobian or events failed (returned non-zero)
  step_too_small,   // an adaptive method could not meet its tolerance
  blew_up,          // the state became non-finite (the message names the columns and the
                    // time), or a fixed-step run grew beyond 1e3 times the scale of x0 and u
                    // at a step beyond the stability limit of a branch it met
  solver_failed,    // CVODE: Newton or linear solver failure, or another CVODE error
  too_many_steps,   // options.max_steps reached, or an adaptive run's trace past max_stored_words
};
const char* nonlinear_status_name(NonlinearStatus s);

// One integration step's end point (the plots draw these, not the output samples).
struct StepPoint {
  double t;
  Eigen::VectorXd x;
};

struct NonlinearResult {
  NonlinearStatus status = NonlinearStatus::ok;
  std::string message;  // empty on success; the diagnosis otherwise (the method, t, the cause)
  double t_stop = 0;    // where the run ended (t1 on success)
  std::vector<Sample> samples;          // (t, x, u) at t0, the output grid, and t_stop
  std::vector<StepPoint> steps;         // (t0, x0) and every step's end; a step cut short by an
                                        // event ends at the event (the restart point)
  std::vector<ContactEvent> events;     // in time order
  std::vector<LossInterval> loss_intervals;  // per switching function, in time order
  long accepted_steps = 0;              // the steps of the trace: fixed, all; dopri5, accepted
                                        // and kept; cvode, one per CVode(CV_ONE_STEP) return
  long rejected_steps = 0;              // dopri5: error-test and rhs retries, and the steps that
                                        // crossed a surface (replaced by a step to the event);
                                        // cvode: error-test and Newton convergence failures
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;        // cvode
  long restarts = 0;                    // dopri5, cvode: restarts at events and breakpoints
};

NonlinearResult simulate_nonlinear(const NonlinearModel& model, const NonlinearProblem& problem,
                                   const NonlinearOptions& options);

// The intervals where a switching function was negative (its contact lifted): from the initial
// values g0 (g0[k] < 0: lifted at t0) and the events in time order (a falling event opens an
// interval, a rising one closes it); an interval still open at t_end ends there.
std::vector<LossInterval> loss_intervals(const std::vector<double>& g0,
                                         const std::vector<ContactEvent>& events, double t0,
                                         double t_end);

}  // namespace eomc::rt
