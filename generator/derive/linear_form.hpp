// Checks that model expressions are linear forms, the premise of a small-motion model.
#pragma once

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <ginac/ginac.h>

#include "model/model_ir.hpp"

namespace eomc {

// Symbols by position, so that an expression's terms are walked once (each symbol looked up
// where it stands) instead of asking every symbol of a large model about every expression.
class SymbolIndex {
 public:
  explicit SymbolIndex(const std::vector<GiNaC::symbol>& vars);
  static constexpr size_t npos = static_cast<size_t>(-1);
  size_t find(const GiNaC::ex& s) const;  // position of `s` among the vars, or npos
  const GiNaC::symbol& operator[](size_t i) const { return vars_[i]; }
  size_t size() const { return vars_.size(); }
  const std::vector<GiNaC::symbol>& symbols() const { return vars_; }
  // Positions of the vars that occur in `e`, ascending and without repeats.
  std::vector<size_t> present_in(const GiNaC::ex& e) const;

 private:
  std::vector<GiNaC::symbol> vars_;
  std::unordered_multimap<unsigned, size_t> position_;  // by hash (cached in each symbol), then compared
};

// Requires `e` to be linear and homogeneous in `vars`: no product of two of them, no
// function of one, no constant term, coefficients free of them. Throws ModelError at `loc`
// naming `what` and the offending term.
void require_linear_form(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& vars,
                         const SourceLoc& loc, const std::string& what);

void require_linear_form(const GiNaC::ex& e, const SymbolIndex& vars, const SourceLoc& loc, const std::string& what);

// Coefficient of `var` in a linear form.
GiNaC::ex linear_coefficient(const GiNaC::ex& e, const GiNaC::symbol& var);

// The nonzero coefficients of every var in a linear form, by position: one walk over the
// terms of e.expand(), each entry equal to linear_coefficient(e, vars[position]).
std::map<size_t, GiNaC::ex> linear_coefficients(const GiNaC::ex& e, const SymbolIndex& vars);

// An expression's terms: the operands of an expanded sum, or the expression itself.
std::vector<GiNaC::ex> terms_of(const GiNaC::ex& expanded);

// A GiNaC expression as one line of text, for diagnostics.
std::string to_text(const GiNaC::ex& e);

}  // namespace eomc
