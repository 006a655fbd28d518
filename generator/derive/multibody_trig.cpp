// Canonical forms of trigonometric polynomials.
#include "derive/multibody_trig.hpp"

namespace eomc {

TrigForms::TrigForms(const SymbolTable& symbols, const std::vector<bool>& is_angle) : symbols_(symbols), is_angle_(is_angle) {
  for (size_t i = 0; i < is_angle.size(); ++i) {
    const std::string n = symbols.model().coordinates[i].name;
    s_.emplace_back("s_" + n);
    c_.emplace_back("c_" + n);
    if (!is_angle[i]) continue;
    to_sc_[GiNaC::sin(symbols.x(i))] = s_[i];
    to_sc_[GiNaC::cos(symbols.x(i))] = c_[i];
    from_sc_[s_[i]] = GiNaC::sin(symbols.x(i));
    from_sc_[c_[i]] = GiNaC::cos(symbols.x(i));
    squares_[GiNaC::pow(s_[i], 2)] = 1 - GiNaC::pow(c_[i], 2);
  }
}

GiNaC::ex TrigForms::to_sc(const GiNaC::ex& e) const { return e.subs(to_sc_, GiNaC::subs_options::no_pattern); }

GiNaC::ex TrigForms::from_sc(const GiNaC::ex& e) const { return e.subs(from_sc_, GiNaC::subs_options::no_pattern); }

bool TrigForms::canonical(const GiNaC::ex& e, GiNaC::ex& out, size_t max_terms) const {
  GiNaC::ex x = to_sc(e).expand();
  for (int round = 0; round < 64; ++round) {
    if (GiNaC::is_a<GiNaC::add>(x) && x.nops() > max_terms) return false;
    // s^n -> s^(n-2) (1 - c^2): algebraic substitution matches the square inside higher powers.
    GiNaC::ex y = x.subs(squares_, GiNaC::subs_options::algebraic).expand();
    if (y.is_equal(x)) break;
    x = y;
  }
  if (GiNaC::is_a<GiNaC::add>(x) && x.nops() > max_terms) return false;
  out = x;
  return true;
}

namespace {

// The number of nodes of e's tree, counted up to `cap` (shared subtrees counted each time).
size_t tree_size(const GiNaC::ex& e, size_t cap) {
  size_t count = 1;
  for (size_t i = 0; i < e.nops() && count < cap; ++i) count += tree_size(e.op(i), cap - count);
  return count;
}

}  // namespace

GiNaC::ex TrigForms::reduced(const GiNaC::ex& e) const {
  // Expanding a large tree only to find its expansion over budget costs more than the rest of
  // the derivation of a long chain: such expressions stay as derived.
  if (tree_size(e, 4000) >= 4000) return from_sc(e);
  GiNaC::ex c;
  if (!canonical(e, c, 2000)) return from_sc(e);
  return from_sc(c);
}

GiNaC::ex TrigForms::rate_along_motion(const GiNaC::ex& e) const {
  GiNaC::symbol eps("eps");
  GiNaC::exmap moved;
  for (size_t i = 0; i < is_angle_.size(); ++i) {
    const GiNaC::symbol& v = symbols_.v(i);
    moved[symbols_.x(i)] = symbols_.x(i) + eps * v;
    if (!is_angle_[i]) continue;
    moved[s_[i]] = s_[i] + eps * c_[i] * v;
    moved[c_[i]] = c_[i] - eps * s_[i] * v;
  }
  GiNaC::exmap at_zero{{eps, 0}};
  return e.subs(moved, GiNaC::subs_options::no_pattern).diff(eps).subs(at_zero, GiNaC::subs_options::no_pattern);
}

GiNaC::ex TrigForms::diff_q(const GiNaC::ex& e, size_t i) const {
  GiNaC::ex d = e.diff(symbols_.x(i));
  if (is_angle_[i]) d += e.diff(s_[i]) * c_[i] - e.diff(c_[i]) * s_[i];
  return d;
}

}  // namespace eomc
