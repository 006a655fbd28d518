// The runtime's contract for nonlinear models: x' = f(t, x, u) with its exact state Jacobian
// and switching functions. The first users are small-motion models with nonlinear force laws
// (contacts that lift off, bump stops, progressive springs); the same contract carries
// large-motion models, M(q) q'' = f(q, q', t), whose rhs solves the mass matrix at q.
#pragma once

#include <string>
#include <vector>

namespace eomc::rt {

class NonlinearModel {
 public:
  virtual ~NonlinearModel() = default;
  virtual const char* model_name() const = 0;
  virtual int n_states() const = 0;
  virtual int n_inputs() const = 0;
  virtual int n_outputs() const = 0;
  virtual const char* state_name(int i) const = 0;
  virtual const char* input_name(int i) const = 0;
  virtual const char* output_name(int i) const = 0;

  // x' = f(t, x, u); returns 0 (the CVODE convention: > 0 recoverable, < 0 stop).
  virtual int rhs(double t, const double* x, const double* u, double* dx) const = 0;
  // J = df/dx at (t, x, u), n_states x n_states, column-major (J[i + n * j] = dfi/dxj). On a
  // switching surface the Jacobian is that of the branch where g >= 0 (see events()).
  virtual int jacobian(double t, const double* x, const double* u, double* J) const = 0;
  // Outputs (interaction forces, element forces) at (t, x, u).
  virtual void outputs(double t, const double* x, const double* u, double* out) const = 0;

  // Switching functions: f is smooth in x wherever no g_k changes sign. For a contact, g_k is
  // its penetration (> 0 in contact, < 0 lifted): a root of g_k is a contact event. Integrators
  // locate the roots (adaptive methods, CVODE) or report the steps that cross them (fixed step).
  virtual int n_events() const = 0;
  virtual const char* event_name(int k) const = 0;
  virtual void events(double t, const double* x, const double* u, double* g) const = 0;
};

// What happened at a switching surface during a run.
struct ContactEvent {
  int event = 0;     // index of the switching function
  double t = 0;      // located time (adaptive methods, CVODE); the crossing step's end (fixed step)
  bool rising = false;  // g went from < 0 to > 0 (a lifted contact touching down)
  bool located = true;  // false: a fixed-step method stepped across it (t is the step's end)
  double step_start = 0;  // the step that crossed it: [step_start, t]
  // Fixed step: the root of g interpolated linearly over [step_start, t] (an estimate, not a
  // located root); located events: equal to t.
  double t_estimate = 0;
};

// The intervals where switching function k was negative (a contact lifted), from the events of a
// run and the initial signs.
struct LossInterval {
  int event = 0;
  double t_begin = 0, t_end = 0;
};

}  // namespace eomc::rt
