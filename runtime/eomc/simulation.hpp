// Time integration of a linear model x' = A x + B u(t) with a chosen method, sampled outputs,
// and a diagnosis instead of a blow-up.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "eomc/lti_exponential.hpp"
#include "eomc/ode.hpp"

namespace eomc::rt {

// The integrators, linear and nonlinear alike: rkg, rk4 (fixed step), dopri5 (adaptive),
// exponential (exact for x' = A x + B u: linear runs only), cvode (BDF: nonlinear runs only).
enum class Method { rkg, rk4, dopri5, exponential, cvode };
inline bool is_fixed_step(Method m) { return m == Method::rkg || m == Method::rk4; }
const char* method_name(Method m);
bool parse_method(const std::string& name, Method& out);

// x' = f(t, x, u): the model's right-hand side (emitted code or the generic A x + B u).
using LtiRhs = std::function<int(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx)>;

struct SimulationProblem {
  Eigen::MatrixXd A, B;          // constant state matrices (exponential method, stability)
  LtiRhs rhs;                    // if empty: A x + B u
  InputFunction inputs;          // u(t), size B.cols()
  std::vector<double> breakpoints;  // times where u has a kink (exponential, dopri5 restart there)
  std::vector<int> active_inputs;   // inputs that may be nonzero (empty: all); the exponential
                                    // method discretizes only these columns of B
  Eigen::VectorXd x0;
  double t0 = 0, t1 = 1;
};

struct SimulationOptions {
  Method method = Method::rkg;
  double h = 1e-3;                 // fixed step (rkg, rk4, exponential); first step guess (dopri5)
  int output_every = 1;            // fixed-step methods: keep every n-th step
  double output_interval = 0;      // dopri5: sampling interval (0: h * output_every)
  double rtol = 1e-8, atol = 1e-10;  // dopri5
  int input_degree = 7;            // exponential: input interpolation degree
  std::function<void(double fraction)> progress;  // called as the run advances
};

struct Sample {
  double t;
  Eigen::VectorXd x, u;
};

// The limits of a run, checked by simulate() and simulate_nonlinear() before anything is
// allocated (a step given on the command line bypasses the scenario's own check; at --step 1e-12
// the samples alone would need terabytes):
//   - a fixed-step run takes at most max_run_steps steps, round((t1 - t0) / h) (the scenario's
//     max_scenario_steps is the same number);
//   - the stored samples (and a nonlinear run's trace of every step) hold at most
//     max_stored_words 8-byte words, 2 GiB: a Sample counts sample_words(n, m) = n + m + 9 (its
//     time, x and u, the two vectors' headers and heap bookkeeping), a StepPoint n + 5.
inline constexpr double max_run_steps = 1e8;
inline constexpr double max_stored_words = 268435456.0;  // 2^28
constexpr double sample_words(int n_states, int n_inputs) { return n_states + n_inputs + 9.0; }
constexpr double step_point_words(int n_states) { return n_states + 5.0; }

// The tolerances of the adaptive methods (dopri5, cvode): rtol in [min_rtol, max_rtol] (below
// 1e-14, a few hundred rounding errors, the error test cannot be met and the step collapses;
// above 0.1 the error is not controlled at all), atol > 0 (a component passing through zero
// has no other error scale) and at most max_atol_fraction times max(1, |x0|_inf), 1 mm for a
// model in metres near its reference (a looser atol lets every small motion go uncontrolled).
inline constexpr double min_rtol = 1e-14, max_rtol = 0.1, max_atol_fraction = 1e-3;
// Why the tolerances are refused, in words; empty if they are accepted.
std::string tolerance_problem(double rtol, double atol, const Eigen::VectorXd& x0);

struct SimulationResult {
  StepStatus status = StepStatus::ok;
  std::string message;  // empty on success; the diagnosis otherwise
  double t_stop = 0;
  std::vector<Sample> samples;
  long steps = 0;
};

// Refuses (status invalid_problem, "<method>: <why>" in the message, no samples) before
// stepping: A, B and x0 of inconsistent sizes, x0 not finite, t1 <= t0, h not positive or
// finite or longer than t1 - t0, output_every < 1, dopri5's tolerances outside
// tolerance_problem()'s rules, more than max_run_steps fixed steps, samples above
// max_stored_words.
SimulationResult simulate(const SimulationProblem& problem, const SimulationOptions& options);

}  // namespace eomc::rt
