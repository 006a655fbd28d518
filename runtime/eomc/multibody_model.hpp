// A large-motion model, M(q) q'' = f(t, q, q', u), as an rt::NonlinearModel: state x = [q; q'],
// the accelerations from a dense LDL^T of M at each call (never M^-1 symbolically), the exact
// Jacobian from the residual's partials, outputs after the accelerations. Interpreted from a
// MultibodyProgram (expression tapes built by output/multibody_program.hpp) or, in an emitted
// solver, from straight-line code that overrides the evaluation hooks.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "eomc/expression_tape.hpp"
#include "eomc/nonlinear_model.hpp"

namespace eomc::rt {

// The packed lower triangle of a symmetric n x n matrix, row by row: (i, j), j <= i.
inline int packed_index(int i, int j) { return i * (i + 1) / 2 + j; }

// In-place LDL^T of the packed lower triangle A (n x n): L's strict lower part over A's, D in d.
// Returns -1 when done, else the first pivot that is not positive (d[k] <= 0, or below 1e-13 of
// A's diagonal there: M has lost positive definiteness to rounding) or not finite. No allocation.
int ldlt_factor(int n, double* A, double* d);
// Solves L D L^T x = b in place (b becomes x) with the factor of ldlt_factor.
void ldlt_solve(int n, const double* L, const double* d, double* b);

// What the interpreted model runs. The dynamics tape reads the variables
// [plain parameters, derived parameters, t, q, q', u, q''] (offsets below) and has four
// sections: (0) the slots that read only parameters (evaluated when they change), (1) M's packed
// lower triangle then f, (2) the outputs (which may read q''), (3) the residual's partials dr/dq
// then dr/dq' (n x n each, column-major: entry (i, j) at i + n j) of r(q, q', q'') = M(q) q'' - f.
// Its outputs are M's n(n+1)/2 entries, f's n, the outputs, then the 2 n^2 partials.
struct MultibodyProgram {
  std::string name;
  std::vector<std::string> coordinates, inputs, outputs;
  std::vector<std::string> parameters;  // plain (settable), model order
  std::vector<double> defaults;
  std::vector<std::string> derived_names;
  ExpressionTape derived;   // variables: the plain parameters; outputs: the derived ones in order
  ExpressionTape dynamics;  // empty in an emitted solver's program (its code is the rest)

  int n() const { return static_cast<int>(coordinates.size()); }
  int n_parameters() const { return static_cast<int>(parameters.size()); }
  int n_derived() const { return static_cast<int>(derived_names.size()); }
  int time_offset() const { return n_parameters() + n_derived(); }
  int q_offset() const { return time_offset() + 1; }
  int qd_offset() const { return q_offset() + n(); }
  int u_offset() const { return qd_offset() + n(); }
  int qdd_offset() const { return u_offset() + static_cast<int>(inputs.size()); }
  int n_variables() const { return qdd_offset() + n(); }
  // The invariants (names and defaults of one size, the tapes' variables and outputs as the
  // layout says, tapes valid); empty when sound, else what is wrong.
  std::string validate() const;
};

class MultibodyModel : public NonlinearModel {
 public:
  // The interpreted model, with the plain parameters given (program order; empty: defaults).
  // Throws std::invalid_argument if the program is not valid.
  explicit MultibodyModel(std::shared_ptr<const MultibodyProgram> program, std::vector<double> values = {});

  const char* model_name() const override { return program_->name.c_str(); }
  int n_states() const override { return 2 * n_; }
  int n_inputs() const override { return static_cast<int>(program_->inputs.size()); }
  int n_outputs() const override { return static_cast<int>(program_->outputs.size()); }
  const char* state_name(int i) const override { return state_names_[static_cast<size_t>(i)].c_str(); }
  const char* input_name(int i) const override { return program_->inputs[static_cast<size_t>(i)].c_str(); }
  const char* output_name(int i) const override { return program_->outputs[static_cast<size_t>(i)].c_str(); }
  // x' = [q'; q''] with q'' from M q'' = f. Returns 1 (recoverable: a smaller step may stay where
  // M is positive definite) if M is not positive definite, -1 if M or f is not finite; the
  // message (with t and the pivot) is then last_error().
  int rhs(double t, const double* x, const double* u, double* dx) const override;
  // J = [[0, I], [-M^-1 dr/dq, -M^-1 dr/dq']] at q'' = M^-1 f; the same returns as rhs.
  int jacobian(double t, const double* x, const double* u, double* J) const override;
  // The outputs at q'' = M^-1 f (NaN if M is not positive definite).
  void outputs(double t, const double* x, const double* u, double* out) const override;
  int n_events() const override { return 0; }
  const char* event_name(int) const override { return ""; }
  void events(double, const double*, const double*, double*) const override {}

  // Plain parameters by name (false: no such parameter); the derived ones follow.
  bool set_parameter(std::string_view name, double value);
  void set_parameters(const std::vector<double>& values);  // program order, all of them
  const std::vector<double>& parameter_values() const { return values_; }
  const std::vector<double>& derived_values() const { return derived_; }
  const MultibodyProgram& program() const { return *program_; }
  const std::string& last_error() const { return error_; }

  // M (full n x n, column-major) and f at (t, x, u), as the model evaluates them.
  void mass_matrix_and_forces(double t, const double* x, const double* u, double* M, double* f) const;

 protected:
  // An emitted solver: `program` holds names and defaults, no tapes; the hooks below are its code.
  struct Emitted {};
  MultibodyModel(std::shared_ptr<const MultibodyProgram> program, Emitted);
  // M's packed lower triangle and f at (t, q, q', u).
  virtual void evaluate_dynamics(double t, const double* q, const double* qd, const double* u, double* M_packed, double* f) const;
  // The outputs at (t, q, q', u, q'').
  virtual void evaluate_outputs(double t, const double* q, const double* qd, const double* u, const double* qdd, double* out) const;
  // dr/dq and dr/dq' (column-major n x n) at (t, q, q', u, q'').
  virtual void evaluate_partials(double t, const double* q, const double* qd, const double* u, const double* qdd, double* dr_dq,
                                 double* dr_dqd) const;
  // The plain parameters changed (values_): recompute what depends on them (derived_).
  virtual void parameters_changed();

  std::vector<double> values_, derived_;

 private:
  void init();
  // M and f evaluated and M factored; q'' in qdd. 0, or the rhs's failure codes.
  int solve_accelerations(double t, const double* x, const double* u, double* qdd) const;
  void load_state(double t, const double* q, const double* qd, const double* u) const;

  std::shared_ptr<const MultibodyProgram> program_;
  int n_ = 0;
  std::vector<std::string> state_names_;
  // Work buffers (the model is used by one thread at a time, as every NonlinearModel).
  mutable std::vector<double> variables_, registers_, M_, f_, d_, qdd_, Pq_, Pqd_, column_;
  std::vector<double> derived_registers_, zero_inputs_;
  mutable std::string error_;
};

}  // namespace eomc::rt
