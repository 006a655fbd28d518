// GiNaC expressions to expression tapes, and a large-motion model's program.
#include "output/multibody_program.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

namespace eomc {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using rt::TapeOp;

TapeBuilder::TapeBuilder(int n_variables, int n_invariant) : n_invariant_(n_invariant) { tape_.n_variables = n_variables; }

void TapeBuilder::bind(const ex& s, int variable) { variables_[s] = variable; }
void TapeBuilder::bind_slot(const ex& s, int slot) { symbols_[s] = slot; }
void TapeBuilder::angle(const ex& s) { angles_[s] = true; }

int TapeBuilder::intern(const rt::TapeInstruction& in) {
  auto key = std::make_tuple(static_cast<int>(in.op), static_cast<int>(in.a), static_cast<int>(in.b), std::bit_cast<std::uint64_t>(in.value));
  auto [it, fresh] = interned_.emplace(key, tape_.n_slots());
  if (fresh) {
    tape_.code.push_back(in);
    const int arity = rt::tape_op_arity(in.op);
    bool inv = in.op == TapeOp::variable ? in.a < n_invariant_ : true;
    if (arity >= 1) inv = inv && invariant_[static_cast<size_t>(in.a)];
    if (arity == 2 && in.op != TapeOp::ipow) inv = inv && invariant_[static_cast<size_t>(in.b)];
    invariant_.push_back(inv ? 1 : 0);
  }
  return it->second;
}

int TapeBuilder::constant(double v) { return intern({TapeOp::constant, 0, 0, v}); }
int TapeBuilder::unary(TapeOp op, int a) { return intern({op, a, 0, 0.0}); }
int TapeBuilder::binary(TapeOp op, int a, int b) {
  // Commutative operations with their operands in slot order: a*b and b*a are one slot.
  if ((op == TapeOp::add || op == TapeOp::mul) && b < a) std::swap(a, b);
  return intern({op, a, b, 0.0});
}

int TapeBuilder::slot(const ex& e) { return emit(e, false); }

int TapeBuilder::output(const ex& e) {
  const int s = slot(e);
  tape_.outputs.push_back(s);
  return s;
}

void TapeBuilder::end_section() { tape_.section_ends.push_back(tape_.n_slots()); }

rt::ExpressionTape TapeBuilder::finish() {
  if (!tape_.section_ends.empty() && tape_.section_ends.back() != tape_.n_slots()) end_section();
  if (n_invariant_ == 0) return tape_;
  // Stable partition: the parameter-only slots (their operands are too) keep their order first.
  const int n = tape_.n_slots();
  std::vector<std::int32_t> to(static_cast<size_t>(n));
  int next = 0;
  for (int i = 0; i < n; ++i)
    if (invariant_[static_cast<size_t>(i)]) to[static_cast<size_t>(i)] = next++;
  const int hoisted = next;
  std::vector<std::int32_t> ends{hoisted};
  size_t section = 0;
  for (int i = 0; i < n; ++i) {
    while (section < tape_.section_ends.size() && tape_.section_ends[section] <= i) ends.push_back(next), ++section;
    if (!invariant_[static_cast<size_t>(i)]) to[static_cast<size_t>(i)] = next++;
  }
  while (ends.size() < tape_.section_ends.size() + 1) ends.push_back(next);
  if (tape_.section_ends.empty()) ends.push_back(next);
  rt::ExpressionTape out;
  out.n_variables = tape_.n_variables;
  out.code.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    rt::TapeInstruction in = tape_.code[static_cast<size_t>(i)];
    const int arity = rt::tape_op_arity(in.op);
    if (arity >= 1) in.a = to[static_cast<size_t>(in.a)];
    if (arity == 2 && in.op != TapeOp::ipow) in.b = to[static_cast<size_t>(in.b)];
    out.code[static_cast<size_t>(to[static_cast<size_t>(i)])] = in;
  }
  for (std::int32_t o : tape_.outputs) out.outputs.push_back(to[static_cast<size_t>(o)]);
  out.section_ends = ends;
  return out;
}

int TapeBuilder::positive_power(int base, int n) {
  switch (n) {
    case 1: return base;
    case 2: return binary(TapeOp::mul, base, base);
    case 3: return binary(TapeOp::mul, binary(TapeOp::mul, base, base), base);
    default: return intern({TapeOp::ipow, base, n, 0.0});
  }
}

namespace {

// n as an int if it is an integer of modest size.
bool small_integer(const GiNaC::numeric& n, int limit, int& out) {
  if (!n.is_integer() || GiNaC::abs(n) > limit) return false;
  out = n.to_int();
  return true;
}

}  // namespace

int TapeBuilder::emit(const ex& x, bool negate) {
  auto& memo = memo_[negate ? 1 : 0];
  if (auto it = memo.find(x); it != memo.end()) return it->second;
  int result = -1;
  if (is_a<GiNaC::numeric>(x)) {
    const GiNaC::numeric& n = ex_to<GiNaC::numeric>(x);
    if (!n.is_real()) throw std::invalid_argument("complex number " + canonical_text(x) + " in a tape");
    result = constant((negate ? -n : n).to_double());
  } else if (is_a<GiNaC::add>(x)) {
    // Term by term in canonical order; a negative term is subtracted (its magnitude shared
    // with the positive occurrences of the same product).
    for (const ex& t : form_.terms(x)) {
      const bool negative_coefficient = form_.coefficient(t).is_negative();
      const int magnitude = emit(t, negative_coefficient);
      const bool subtract = negative_coefficient != negate;
      if (result < 0) result = subtract ? unary(TapeOp::neg, magnitude) : magnitude;
      else result = binary(subtract ? TapeOp::sub : TapeOp::add, result, magnitude);
    }
  } else {
    // coefficient * (numerator factors) / (factors with negative exponents, as positive powers)
    const CanonicalForm::Product& p = form_.product(x);
    const GiNaC::numeric c = negate ? -p.coefficient : p.coefficient;
    std::vector<int> nums;
    int den = -1;
    for (const CanonicalForm::Factor& f : p.factors) {
      const bool inverse = is_a<GiNaC::power>(f.e) && is_a<GiNaC::numeric>(f.e.op(1)) && ex_to<GiNaC::numeric>(f.e.op(1)).is_negative();
      int s;
      if (inverse) {
        const ex base = f.e.op(0);
        const int b = is_a<GiNaC::add>(base) ? emit(base, f.flip) : emit(base, false);
        const GiNaC::numeric e = -ex_to<GiNaC::numeric>(f.e.op(1));
        int k;
        if (small_integer(e, 64, k)) s = positive_power(b, k);
        else if (e.is_equal(GiNaC::numeric(1, 2))) s = unary(TapeOp::sqrt, b);
        else s = binary(TapeOp::pow, b, constant(e.to_double()));
        den = den < 0 ? s : binary(TapeOp::mul, den, s);
      } else {
        nums.push_back(emit_factor(f));
      }
    }
    // The parameter-only part first (coefficient, numerator and denominator factors): one
    // slot computed when the parameters change; then the varying factors, in canonical order.
    int inv = -1, var = -1;
    const bool den_inv = den >= 0 && invariant_[static_cast<size_t>(den)];
    for (int s : nums)
      if (invariant_[static_cast<size_t>(s)]) inv = inv < 0 ? s : binary(TapeOp::mul, inv, s);
    if (den_inv) inv = binary(TapeOp::div, inv < 0 ? constant(1.0) : inv, den);
    const bool sign_only = c.is_equal(1) || c.is_equal(-1);
    if (!sign_only) inv = inv < 0 ? constant(c.to_double()) : binary(TapeOp::mul, constant(c.to_double()), inv);
    for (int s : nums)
      if (!invariant_[static_cast<size_t>(s)]) var = var < 0 ? s : binary(TapeOp::mul, var, s);
    if (den >= 0 && !den_inv) var = binary(TapeOp::div, var < 0 ? constant(1.0) : var, den);
    if (inv < 0 && var < 0) result = constant(c.to_double());
    else if (inv < 0) result = var;
    else if (var < 0) result = inv;
    else result = binary(TapeOp::mul, inv, var);
    if (c.is_equal(-1) && (inv >= 0 || var >= 0)) result = unary(TapeOp::neg, result);
  }
  memo.emplace(x, result);
  return result;
}

int TapeBuilder::emit_factor(const CanonicalForm::Factor& f) {
  const ex& x = f.e;
  if (is_a<GiNaC::add>(x)) return emit(x, f.flip);
  if (is_a<GiNaC::power>(x)) {
    const ex base = x.op(0), expo = x.op(1);
    const int b = is_a<GiNaC::add>(base) ? emit(base, f.flip) : emit(base, false);
    if (is_a<GiNaC::numeric>(expo)) {
      const GiNaC::numeric& e = ex_to<GiNaC::numeric>(expo);
      int k;
      if (small_integer(e, 64, k) && k > 0) return positive_power(b, k);
      if (e.is_equal(GiNaC::numeric(1, 2))) return unary(TapeOp::sqrt, b);
      if (!e.is_real()) throw std::invalid_argument("complex exponent in " + canonical_text(x));
      return binary(TapeOp::pow, b, constant(e.to_double()));
    }
    return binary(TapeOp::pow, b, emit(expo, false));
  }
  if (is_a<GiNaC::symbol>(x)) {
    if (auto it = symbols_.find(x); it != symbols_.end()) return it->second;
    if (auto it = variables_.find(x); it != variables_.end()) return intern({TapeOp::variable, it->second, 0, 0.0});
    throw std::invalid_argument("symbol '" + canonical_text(x) + "' is not one of the tape's variables");
  }
  if (is_a<GiNaC::function>(x)) {
    const std::string name = ex_to<GiNaC::function>(x).get_name();
    if (name == "sin" || name == "cos") return trig(name == "sin", x.op(0));
    if (name == "atan2" && x.nops() == 2) return binary(TapeOp::atan2, emit(x.op(0), false), emit(x.op(1), false));
    static const std::map<std::string, TapeOp> ops = {{"tan", TapeOp::tan},   {"exp", TapeOp::exp},   {"log", TapeOp::log},
                                                      {"abs", TapeOp::abs},   {"sinh", TapeOp::sinh}, {"cosh", TapeOp::cosh},
                                                      {"tanh", TapeOp::tanh}, {"asin", TapeOp::asin}, {"acos", TapeOp::acos},
                                                      {"atan", TapeOp::atan}};
    auto it = ops.find(name);
    if (it == ops.end() || x.nops() != 1) throw std::invalid_argument("function '" + name + "' has no tape operation");
    return unary(it->second, emit(x.op(0), false));
  }
  if (is_a<GiNaC::constant>(x)) return constant(ex_to<GiNaC::numeric>(x.evalf()).to_double());
  throw std::invalid_argument("cannot put '" + canonical_text(x) + "' in a tape");
}

int TapeBuilder::trig(bool sine, const ex& arg) {
  auto& memo = sine ? sin_memo_ : cos_memo_;
  if (auto it = memo.find(arg); it != memo.end()) return it->second;
  const TapeOp op = sine ? TapeOp::sin : TapeOp::cos;
  // An integer combination of angles: its terms as (coefficient, angle).
  std::vector<std::pair<int, ex>> terms;
  bool combination = true;
  const std::vector<ex> parts = is_a<GiNaC::add>(arg) ? form_.terms(arg) : std::vector<ex>{arg};
  for (const ex& t : parts) {
    ex s = t;
    int k = 1;
    if (is_a<GiNaC::mul>(t) && t.nops() == 2 && is_a<GiNaC::numeric>(t.op(1)) && small_integer(ex_to<GiNaC::numeric>(t.op(1)), 8, k)) s = t.op(0);
    else if (is_a<GiNaC::mul>(t) && t.nops() == 2 && is_a<GiNaC::numeric>(t.op(0)) && small_integer(ex_to<GiNaC::numeric>(t.op(0)), 8, k)) s = t.op(1);
    if (!is_a<GiNaC::symbol>(s) || !angles_.count(s) || k == 0) {
      combination = false;
      break;
    }
    terms.emplace_back(k, s);
  }
  int result;
  if (!combination) {
    result = unary(op, emit(arg, false));
  } else if (terms.size() == 1 && terms[0].first == 1) {
    result = unary(op, emit(terms[0].second, false));
  } else if (std::none_of(terms.begin(), terms.end(), [](const auto& t) { return t.first > 0; })) {
    // sin(-a) = -sin(a), cos(-a) = cos(a)
    const int s = trig(sine, -arg);
    result = sine ? unary(TapeOp::neg, s) : s;
  } else {
    // sin(A + B) = sA cB + cA sB, cos(A + B) = cA cB - sA sB: A the first term with a positive
    // coefficient (k a, read further as a + (k - 1) a when k > 1), B the rest.
    const auto first = std::find_if(terms.begin(), terms.end(), [](const auto& t) { return t.first > 0; });
    const ex a = terms.size() == 1 ? first->second : first->first * first->second;
    const ex b = arg - a;
    // B with only negative terms is read as A - C (C = -B), without negated sines.
    bool minus = terms.size() > 1;
    for (const auto& t : terms)
      if (&t != &*first && t.first > 0) minus = false;
    const ex c = minus ? -b : b;
    const int sa = trig(true, a), ca = trig(false, a), sc = trig(true, c), cc = trig(false, c);
    if (!minus)
      result = sine ? binary(TapeOp::add, binary(TapeOp::mul, sa, cc), binary(TapeOp::mul, ca, sc))
                    : binary(TapeOp::sub, binary(TapeOp::mul, ca, cc), binary(TapeOp::mul, sa, sc));
    else
      result = sine ? binary(TapeOp::sub, binary(TapeOp::mul, sa, cc), binary(TapeOp::mul, ca, sc))
                    : binary(TapeOp::add, binary(TapeOp::mul, ca, cc), binary(TapeOp::mul, sa, sc));
  }
  memo.emplace(arg, result);
  return result;
}

std::map<ex, int, GiNaC::ex_is_less> multibody_variables(const MultibodyEquations& eq) {
  std::map<ex, int, GiNaC::ex_is_less> v;
  int k = 0;
  for (const auto& p : eq.parameters) v[p] = k++;
  for (const auto& d : eq.derived) v[d.first] = k++;
  v[eq.time] = k++;
  for (const auto& s : eq.q) v[s] = k++;
  for (const auto& s : eq.qd) v[s] = k++;
  for (const auto& s : eq.inputs) v[s] = k++;
  for (const auto& s : eq.qdd) v[s] = k++;
  return v;
}

namespace {

// The coordinates each expression contains (to skip derivatives that are zero).
std::vector<bool> contains(const ex& e, const std::vector<GiNaC::symbol>& q) {
  std::vector<bool> has(q.size());
  for (size_t i = 0; i < q.size(); ++i) has[i] = e.has(q[i]);
  return has;
}

}  // namespace

rt::MultibodyProgram multibody_program(const MultibodyEquations& eq) {
  const size_t n = eq.q.size();
  if (eq.qd.size() != n || eq.qdd.size() != n || eq.coordinate_names.size() != n)
    throw std::invalid_argument(eq.model_name + ": coordinates, rates, accelerations and names differ in number");
  if (eq.M.rows() != n || eq.M.cols() != n || eq.f.rows() != n || eq.f.cols() != 1)
    throw std::invalid_argument(fmt::format("{}: M is {}x{} and f {}x{} for {} coordinates", eq.model_name, eq.M.rows(), eq.M.cols(),
                                            eq.f.rows(), eq.f.cols(), n));
  if (eq.parameter_names.size() != eq.parameters.size() || eq.parameter_values.size() != eq.parameters.size() ||
      eq.input_names.size() != eq.inputs.size())
    throw std::invalid_argument(eq.model_name + ": parameters or inputs and their names differ in number");
  rt::MultibodyProgram p;
  p.name = eq.model_name;
  p.coordinates = eq.coordinate_names;
  p.inputs = eq.input_names;
  p.parameters = eq.parameter_names;
  p.defaults = eq.parameter_values;
  for (const auto& o : eq.outputs) p.outputs.push_back(o.name);
  for (const auto& d : eq.derived) p.derived_names.push_back(canonical_text(d.first));

  // Derived parameters: each definition reads the plain parameters and the earlier derived ones.
  {
    TapeBuilder b(static_cast<int>(eq.parameters.size()));
    for (size_t i = 0; i < eq.parameters.size(); ++i) b.bind(eq.parameters[i], static_cast<int>(i));
    for (const auto& [s, def] : eq.derived) b.bind_slot(s, b.output(def));
    p.derived = b.finish();
  }

  TapeBuilder b(p.n_variables(), p.time_offset());
  for (const auto& [s, i] : multibody_variables(eq)) b.bind(s, i);
  for (size_t i = 0; i < n; ++i)
    if (i < eq.is_angle.size() && eq.is_angle[i]) b.angle(eq.q[i]);
  // (0) M's lower triangle, row by row, then f.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j <= i; ++j) b.output(eq.M(i, j));
  for (size_t i = 0; i < n; ++i) b.output(eq.f(i, 0));
  b.end_section();
  // (1) The outputs.
  for (const auto& o : eq.outputs) b.output(o.value);
  b.end_section();
  // (2) dr_i/dz_j = sum_k dM_ik/dz_j a_k - df_i/dz_j for z = q, then q'; only the entries that
  // contain z_j are differentiated.
  std::vector<std::vector<bool>> M_has_q(n * n), M_has_qd(n * n), f_has_q(n), f_has_qd(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < n; ++k) {
      M_has_q[i * n + k] = contains(eq.M(i, k), eq.q);
      M_has_qd[i * n + k] = contains(eq.M(i, k), eq.qd);
    }
    f_has_q[i] = contains(eq.f(i, 0), eq.q);
    f_has_qd[i] = contains(eq.f(i, 0), eq.qd);
  }
  for (int half = 0; half < 2; ++half) {
    const auto& z = half ? eq.qd : eq.q;
    const auto& M_has = half ? M_has_qd : M_has_q;
    const auto& f_has = half ? f_has_qd : f_has_q;
    for (size_t j = 0; j < n; ++j)
      for (size_t i = 0; i < n; ++i) {
        ex r = 0;
        for (size_t k = 0; k < n; ++k)
          if (M_has[i * n + k][j]) r += eq.M(i, k).diff(z[j]) * eq.qdd[k];
        if (f_has[i][j]) r -= eq.f(i, 0).diff(z[j]);
        b.output(r);
      }
  }
  b.end_section();
  p.dynamics = b.finish();
  if (std::string e = p.validate(); !e.empty()) throw std::logic_error("eomc bug: multibody program of " + p.name + ": " + e);
  return p;
}

}  // namespace eomc
