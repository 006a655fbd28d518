// The large-motion model: M and f from a tape (or emitted code), q'' by LDL^T.
#include "eomc/multibody_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace eomc::rt {

namespace {

// a . b with four partial sums: the factorization's inner loop is a dot product, and one running
// sum is a chain of dependent adds (latency-bound: at n = 80 it was 70 % of the rhs).
inline double dot(const double* a, const double* b, int n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += a[k] * b[k];
    s1 += a[k + 1] * b[k + 1];
    s2 += a[k + 2] * b[k + 2];
    s3 += a[k + 3] * b[k + 3];
  }
  for (; k < n; ++k) s0 += a[k] * b[k];
  return (s0 + s1) + (s2 + s3);
}

}  // namespace

int ldlt_factor(int n, double* A, double* d) {
  for (int j = 0; j < n; ++j) {
    double* Lj = A + packed_index(j, 0);
    // d_j = A_jj - sum_k L_jk^2 d_k; row j's L_jk d_k kept in place of L_jk until the row ends.
    double djj = Lj[j];
    for (int k = 0; k < j; ++k) {
      const double v = Lj[k];
      Lj[k] = v / d[k];  // L_jk (Lj held L_jk d_k)
      djj -= Lj[k] * v;
    }
    if (!(djj > 1e-13 * std::fabs(Lj[j])) || !std::isfinite(djj)) return j;
    d[j] = djj;
    Lj[j] = 1;
    // Rows below: A_ij - sum_k (L_ik d_k) L_jk, left as L_ij d_j for row i's own pass.
    for (int i = j + 1; i < n; ++i) {
      double* Li = A + packed_index(i, 0);
      Li[j] -= dot(Li, Lj, j);
    }
  }
  return -1;
}

void ldlt_solve(int n, const double* L, const double* d, double* b) {
  for (int i = 0; i < n; ++i) {
    b[i] -= dot(L + packed_index(i, 0), b, i);
  }
  for (int i = 0; i < n; ++i) b[i] /= d[i];
  for (int i = n - 1; i >= 0; --i) {
    const double* Li = L + packed_index(i, 0);
    const double bi = b[i];
    for (int k = 0; k < i; ++k) b[k] -= Li[k] * bi;
  }
}

std::string MultibodyProgram::validate() const {
  if (defaults.size() != parameters.size()) return fmt::format("{} parameters but {} defaults", parameters.size(), defaults.size());
  if (derived.n_variables != n_parameters() || static_cast<int>(derived.outputs.size()) != n_derived())
    return "the derived-parameter tape does not match the parameters";
  if (std::string e = derived.validate(); !e.empty()) return "derived parameters: " + e;
  if (dynamics.code.empty() && dynamics.outputs.empty()) return {};  // an emitted solver's program
  const int nn = n();
  const size_t expected = static_cast<size_t>(nn * (nn + 1) / 2 + nn) + outputs.size() + static_cast<size_t>(2 * nn * nn);
  if (dynamics.n_variables != n_variables()) return fmt::format("the dynamics tape reads {} variables, the layout has {}", dynamics.n_variables, n_variables());
  if (dynamics.outputs.size() != expected) return fmt::format("the dynamics tape has {} outputs, not {}", dynamics.outputs.size(), expected);
  if (dynamics.n_sections() != 4) return "the dynamics tape does not have its four sections";
  return dynamics.validate();
}

MultibodyModel::MultibodyModel(std::shared_ptr<const MultibodyProgram> program, std::vector<double> values)
    : program_(std::move(program)) {
  if (std::string e = program_->validate(); !e.empty()) throw std::invalid_argument("multibody program of " + program_->name + ": " + e);
  if (program_->dynamics.code.empty() && program_->n() > 0) throw std::invalid_argument("multibody program of " + program_->name + " has no dynamics tape");
  init();
  set_parameters(values.empty() ? program_->defaults : values);
}

MultibodyModel::MultibodyModel(std::shared_ptr<const MultibodyProgram> program, Emitted) : program_(std::move(program)) {
  init();
  values_ = program_->defaults;  // the emitted constructor computes its derived parameters
}

void MultibodyModel::init() {
  n_ = program_->n();
  for (const auto& c : program_->coordinates) state_names_.push_back(c);
  for (const auto& c : program_->coordinates) state_names_.push_back(c + "_dot");
  const size_t n = static_cast<size_t>(n_);
  variables_.assign(static_cast<size_t>(program_->n_variables()), 0.0);
  registers_.assign(static_cast<size_t>(program_->dynamics.n_slots()), 0.0);
  derived_registers_.assign(static_cast<size_t>(program_->derived.n_slots()), 0.0);
  M_.assign(n * (n + 1) / 2, 0.0);
  f_.assign(n, 0.0);
  d_.assign(n, 0.0);
  qdd_.assign(n, 0.0);
  Pq_.assign(n * n, 0.0);
  Pqd_.assign(n * n, 0.0);
  column_.assign(n, 0.0);
  zero_inputs_.assign(program_->inputs.size(), 0.0);
  derived_.assign(static_cast<size_t>(program_->n_derived()), 0.0);
}

bool MultibodyModel::set_parameter(std::string_view name, double value) {
  for (size_t i = 0; i < program_->parameters.size(); ++i)
    if (program_->parameters[i] == name) {
      values_[i] = value;
      parameters_changed();
      return true;
    }
  return false;
}

void MultibodyModel::set_parameters(const std::vector<double>& values) {
  if (values.size() != program_->parameters.size())
    throw std::invalid_argument(fmt::format("{} takes {} parameters, not {}", program_->name, program_->parameters.size(), values.size()));
  values_ = values;
  parameters_changed();
}

void MultibodyModel::parameters_changed() {
  const ExpressionTape& dt = program_->derived;
  dt.evaluate(values_.data(), derived_registers_.data());
  dt.gather(derived_registers_.data(), derived_.data(), 0, static_cast<int>(dt.outputs.size()));
  std::copy(values_.begin(), values_.end(), variables_.begin());
  std::copy(derived_.begin(), derived_.end(), variables_.begin() + program_->n_parameters());
  // The parameter-only slots, once per change.
  const ExpressionTape& tape = program_->dynamics;
  if (!tape.code.empty()) tape.evaluate(variables_.data(), registers_.data(), 0, tape.section_end(0));
}

void MultibodyModel::load_state(double t, const double* q, const double* qd, const double* u) const {
  double* v = variables_.data();
  v[program_->time_offset()] = t;
  std::copy(q, q + n_, v + program_->q_offset());
  std::copy(qd, qd + n_, v + program_->qd_offset());
  const int ni = n_inputs();
  for (int i = 0; i < ni; ++i) v[program_->u_offset() + i] = u ? u[i] : 0.0;
}

void MultibodyModel::evaluate_dynamics(double t, const double* q, const double* qd, const double* u, double* M, double* f) const {
  load_state(t, q, qd, u);
  const ExpressionTape& tape = program_->dynamics;
  tape.evaluate(variables_.data(), registers_.data(), tape.section_begin(1), tape.section_end(1));
  const int nm = n_ * (n_ + 1) / 2;
  tape.gather(registers_.data(), M, 0, nm);
  tape.gather(registers_.data(), f, nm, nm + n_);
}

void MultibodyModel::evaluate_outputs(double, const double*, const double*, const double*, const double* qdd, double* out) const {
  // Registers of section 0 and the state are those of the evaluate_dynamics call just made.
  const ExpressionTape& tape = program_->dynamics;
  std::copy(qdd, qdd + n_, variables_.begin() + program_->qdd_offset());
  tape.evaluate(variables_.data(), registers_.data(), tape.section_begin(2), tape.section_end(2));
  const int first = n_ * (n_ + 1) / 2 + n_;
  tape.gather(registers_.data(), out, first, first + n_outputs());
}

void MultibodyModel::evaluate_partials(double, const double*, const double*, const double*, const double* qdd, double* dr_dq,
                                       double* dr_dqd) const {
  const ExpressionTape& tape = program_->dynamics;
  std::copy(qdd, qdd + n_, variables_.begin() + program_->qdd_offset());
  tape.evaluate(variables_.data(), registers_.data(), tape.section_begin(2), tape.section_end(3));
  const int first = n_ * (n_ + 1) / 2 + n_ + n_outputs();
  tape.gather(registers_.data(), dr_dq, first, first + n_ * n_);
  tape.gather(registers_.data(), dr_dqd, first + n_ * n_, first + 2 * n_ * n_);
}

int MultibodyModel::solve_accelerations(double t, const double* x, const double* u, double* qdd) const {
  if (!u && n_inputs() > 0) u = zero_inputs_.data();
  evaluate_dynamics(t, x, x + n_, u, M_.data(), f_.data());
  for (double v : f_)
    if (!std::isfinite(v)) {
      error_ = fmt::format("{}: the generalized forces are not finite at t = {}", program_->name, t);
      return -1;
    }
  const int k = ldlt_factor(n_, M_.data(), d_.data());
  if (k >= 0) {
    error_ = fmt::format("{}: the mass matrix is not positive definite at t = {} (pivot {}, coordinate {})", program_->name, t, k,
                         program_->coordinates[static_cast<size_t>(k)]);
    return std::isfinite(M_[static_cast<size_t>(packed_index(k, k))]) ? 1 : -1;
  }
  std::copy(f_.begin(), f_.end(), qdd);
  ldlt_solve(n_, M_.data(), d_.data(), qdd);
  return 0;
}

int MultibodyModel::rhs(double t, const double* x, const double* u, double* dx) const {
  const int s = solve_accelerations(t, x, u, dx + n_);
  if (s) return s;
  std::copy(x + n_, x + 2 * n_, dx);
  return 0;
}

int MultibodyModel::jacobian(double t, const double* x, const double* u, double* J) const {
  const int s = solve_accelerations(t, x, u, qdd_.data());
  if (s) return s;
  evaluate_partials(t, x, x + n_, u, qdd_.data(), Pq_.data(), Pqd_.data());
  const int N = 2 * n_;
  std::fill(J, J + static_cast<size_t>(N) * static_cast<size_t>(N), 0.0);
  for (int i = 0; i < n_; ++i) J[i + N * (n_ + i)] = 1.0;
  for (int half = 0; half < 2; ++half) {
    const double* P = half ? Pqd_.data() : Pq_.data();
    for (int j = 0; j < n_; ++j) {
      for (int i = 0; i < n_; ++i) column_[static_cast<size_t>(i)] = P[i + n_ * j];
      ldlt_solve(n_, M_.data(), d_.data(), column_.data());
      for (int i = 0; i < n_; ++i) J[(n_ + i) + N * (half * n_ + j)] = -column_[static_cast<size_t>(i)];
    }
  }
  return 0;
}

void MultibodyModel::outputs(double t, const double* x, const double* u, double* out) const {
  if (solve_accelerations(t, x, u, qdd_.data()) != 0) {
    std::fill(out, out + n_outputs(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  evaluate_outputs(t, x, x + n_, u, qdd_.data(), out);
}

void MultibodyModel::mass_matrix_and_forces(double t, const double* x, const double* u, double* M, double* f) const {
  if (!u && n_inputs() > 0) u = zero_inputs_.data();
  evaluate_dynamics(t, x, x + n_, u, M_.data(), f);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j <= i; ++j) M[i + n_ * j] = M[j + n_ * i] = M_[static_cast<size_t>(packed_index(i, j))];
}

}  // namespace eomc::rt
