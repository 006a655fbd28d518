// Linearization of M(q) q'' = f about the static equilibrium.
#include "derive/multibody_linearization.hpp"

#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "model/model_error.hpp"

namespace eomc {

namespace {

// The rates and inputs at zero, the parameters at `values` and, with `with_q`, the coordinates at q.
GiNaC::exmap at_rest(const MultibodyEquations& eq, const GiNaC::exmap& values, const std::vector<GiNaC::numeric>& q, bool with_q = true) {
  GiNaC::exmap m = values;
  for (size_t i = 0; i < eq.q.size(); ++i) {
    if (with_q) m[eq.q[i]] = q[i];
    m[eq.qd[i]] = 0;
  }
  for (const auto& u : eq.inputs) m[u] = 0;
  return m;
}

GiNaC::ex value(const GiNaC::ex& e, const GiNaC::exmap& m) { return e.subs(m, GiNaC::subs_options::no_pattern); }

// NaN where the value is not a real number (Newton stops on it), unlike solve.hpp's to_double.
double real_or_nan(const GiNaC::ex& e) {
  GiNaC::ex v = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return NAN;
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace

MultibodyEquilibrium multibody_equilibrium(const SymbolTable& sy, const TrigForms& trig, const MultibodyEquations& eq,
                                          const GiNaC::exmap& values) {
  const size_t n = eq.q.size();
  MultibodyEquilibrium e;
  e.q.assign(n, 0);
  bool zero = true;
  for (size_t i = 0; i < n; ++i) zero = zero && value(eq.f(static_cast<unsigned>(i), 0), at_rest(eq, values, e.q)).is_zero();
  if (zero) return e;
  e.at_reference = false;
  // Newton on f(q) = 0 with the exact Jacobian df/dq.
  // f at rest (q' = 0, inputs 0) first: the velocity terms drop before anything is differentiated.
  std::vector<std::vector<GiNaC::ex>> J(n, std::vector<GiNaC::ex>(n));
  for (size_t i = 0; i < n; ++i) {
    const GiNaC::ex f0 = trig.to_sc(value(eq.f(static_cast<unsigned>(i), 0), at_rest(eq, {}, std::vector<GiNaC::numeric>(n, 0), false)));
    for (size_t j = 0; j < n; ++j) J[i][j] = trig.from_sc(trig.diff_q(f0, j));
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<long>(n));
  for (e.iterations = 1; e.iterations <= 50; ++e.iterations) {
    std::vector<GiNaC::numeric> qn(n);
    for (size_t i = 0; i < n; ++i) qn[i] = GiNaC::numeric(q(static_cast<long>(i)));
    GiNaC::exmap m = at_rest(eq, values, qn);
    Eigen::VectorXd f(static_cast<long>(n));
    Eigen::MatrixXd A(static_cast<long>(n), static_cast<long>(n));
    for (size_t i = 0; i < n; ++i) {
      f(static_cast<long>(i)) = real_or_nan(value(eq.f(static_cast<unsigned>(i), 0), m));
      for (size_t j = 0; j < n; ++j) A(static_cast<long>(i), static_cast<long>(j)) = real_or_nan(value(J[i][j], m));
    }
    Eigen::VectorXd step = A.fullPivLu().solve(-f);
    if (!step.allFinite()) break;
    q += step;
    if (step.norm() <= 1e-13 * std::max(1.0, q.norm())) {
      for (size_t i = 0; i < n; ++i) e.q[i] = GiNaC::numeric(q(static_cast<long>(i)));
      return e;
    }
  }
  const Model& model = sy.model();
  SourceLoc at = model.gravity ? (*model.gravity)[0].loc : SourceLoc{model.file, 1, 1};
  throw ModelError(at, fmt::format("no static equilibrium found by Newton's method from the reference configuration of '{}' "
                                   "(the linearization that modes and frf use needs one)", model.name));
}

LinearSystem multibody_linearization(const SymbolTable& sy, const TrigForms& trig, const MultibodyEquations& eq,
                                     const MultibodyEquilibrium& at, const GiNaC::exmap& values) {
  const unsigned n = static_cast<unsigned>(eq.q.size());
  LinearSystem s = zero_system("Lagrange (linearized)", eq.coordinate_names, {}, eq.input_names);
  GiNaC::exmap m = at_rest(eq, values, at.q);
  auto entry = [&](const GiNaC::ex& e) { return at.at_reference ? value(e, m) : value(e, m).evalf(); };
  // Each partial from f with everything it does not differentiate already set: K from f at rest
  // (q' = 0, F = 0), C and B_F from f at q* (then polynomials in q' and F).
  GiNaC::exmap at_q;
  for (unsigned i = 0; i < n; ++i) at_q[eq.q[i]] = at.q[i];
  GiNaC::exmap rest_only = at_rest(eq, {}, at.q, false);
  GiNaC::exmap inputs_zero, rates_zero;
  for (const auto& u : eq.inputs) inputs_zero[u] = 0;
  for (const auto& v : eq.qd) rates_zero[v] = 0;
  for (unsigned i = 0; i < n; ++i) {
    const GiNaC::ex f_rest = trig.to_sc(value(eq.f(i, 0), rest_only));
    const GiNaC::ex f_at = value(eq.f(i, 0), at_q);
    const GiNaC::ex f_rates = value(f_at, inputs_zero), f_inputs = value(f_at, rates_zero);
    for (unsigned j = 0; j < n; ++j) {
      s.M(i, j) = entry(eq.M(i, j));
      s.K(i, j) = entry(-trig.from_sc(trig.diff_q(f_rest, j)));
      s.C(i, j) = entry(-f_rates.diff(eq.qd[j]));
    }
    for (unsigned k = 0; k < eq.inputs.size(); ++k) s.B_load(i, k) = entry(f_inputs.diff(eq.inputs[k]));
  }
  (void)sy;
  return s;
}

}  // namespace eomc
