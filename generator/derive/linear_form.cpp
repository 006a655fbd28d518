// Linear-form checks with diagnostics that name the offending term.
#include "derive/linear_form.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "model/model_error.hpp"

namespace eomc {

std::string to_text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << GiNaC::dflt << e;
  return os.str();
}

SymbolIndex::SymbolIndex(const std::vector<GiNaC::symbol>& vars) : vars_(vars) {
  for (size_t i = 0; i < vars_.size(); ++i)
    if (find(vars_[i]) == npos) position_.emplace(GiNaC::ex(vars_[i]).gethash(), i);  // the first of repeats
}

size_t SymbolIndex::find(const GiNaC::ex& s) const {
  if (!GiNaC::is_a<GiNaC::symbol>(s)) return npos;
  auto [from, to] = position_.equal_range(s.gethash());
  for (auto it = from; it != to; ++it)
    if (s.is_equal(vars_[it->second])) return it->second;
  return npos;
}

std::vector<size_t> SymbolIndex::present_in(const GiNaC::ex& e) const {
  std::vector<size_t> out;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    size_t i = find(*it);
    if (i != npos) out.push_back(i);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<GiNaC::ex> terms_of(const GiNaC::ex& ex) {
  std::vector<GiNaC::ex> terms;
  if (GiNaC::is_a<GiNaC::add>(ex))
    for (size_t i = 0; i < ex.nops(); ++i) terms.push_back(ex.op(i));
  else
    terms.push_back(ex);
  return terms;
}

void require_linear_form(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars,
                         const SourceLoc& loc, const std::string& what) {
  require_linear_form(e, SymbolIndex(vars), loc, what);
}

void require_linear_form(const GiNaC::ex& e, const SymbolIndex& vars, const SourceLoc& loc, const std::string& what) {
  GiNaC::ex ex = e.expand();
  for (const auto& t : terms_of(ex)) {
    if (t.is_zero()) continue;
    // Total degree of the term in the vars (-1 when it is not a polynomial in them).
    int d = 0;
    for (size_t i : vars.present_in(t)) {
      if (!t.is_polynomial(vars[i])) {
        d = -1;
        break;
      }
      d += t.degree(vars[i]);
    }
    if (d == 1) continue;
    if (d < 0)
      throw ModelError(loc, fmt::format("nonlinear term '{}' in {}: a small-motion model needs expressions linear in the coordinates", to_text(t), what));
    if (d == 0)
      throw ModelError(loc, fmt::format("constant term '{}' in {}: motions and deflections are measured from equilibrium and must vanish there", to_text(t), what));
    throw ModelError(loc, fmt::format("nonlinear term '{}' in {}: a product of coordinates makes the energy non-quadratic", to_text(t), what));
  }
  // Coefficients may still hide a coordinate inside a non-polynomial factor, e.g. x1/x2.
  for (size_t i : vars.present_in(ex)) {
    GiNaC::ex c = linear_coefficient(ex, vars[i]);
    if (!vars.present_in(c).empty())
      throw ModelError(loc, fmt::format("nonlinear term in {}: the coefficient of {} is '{}'", what, vars[i].get_name(), to_text(c)));
  }
}

std::map<size_t, GiNaC::ex> linear_coefficients(const GiNaC::ex& e, const SymbolIndex& vars) {
  std::map<size_t, GiNaC::exvector> parts;
  for (const auto& t : terms_of(e.expand()))
    for (size_t i : vars.present_in(t)) {
      GiNaC::ex c = t.coeff(vars[i], 1);
      if (!c.is_zero()) parts[i].push_back(c);
    }
  std::map<size_t, GiNaC::ex> out;
  for (auto& [i, cs] : parts) {
    GiNaC::ex sum = GiNaC::add(cs);
    if (!sum.is_zero()) out.emplace(i, sum);
  }
  return out;
}

GiNaC::ex linear_coefficient(const GiNaC::ex& e, const GiNaC::symbol& var) {
  return e.expand().coeff(var, 1);
}

}  // namespace eomc
