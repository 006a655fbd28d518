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

enum class Method { rkg, rk4, dopri5, exponential };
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

struct SimulationResult {
  StepStatus status = StepStatus::ok;
  std::string message;  // empty on success; the diagnosis otherwise
  double t_stop = 0;
  std::vector<Sample> samples;
  long steps = 0;
};

SimulationResult simulate(const SimulationProblem& problem, const SimulationOptions& options);

}  // namespace eomc::rt
