// Sines and cosines of the angle coordinates as symbols s_i, c_i: the canonical form of a
// large-motion expression is a polynomial in them (and in the other coordinates and the rates),
// reduced by s_i^2 + c_i^2 = 1, with rational coefficients in the parameters.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "model/symbols.hpp"

namespace eomc {

class TrigForms {
 public:
  TrigForms(const SymbolTable& symbols, const std::vector<bool>& is_angle);

  // sin(q_i) -> s_i, cos(q_i) -> c_i for every angle q_i.
  GiNaC::ex to_sc(const GiNaC::ex& e) const;
  GiNaC::ex from_sc(const GiNaC::ex& e) const;
  // Expanded, every s_i^2 replaced by 1 - c_i^2 (so the form is unique: at most linear in each
  // s_i). Returns false (e untouched) when the expanded form would pass `max_terms`.
  bool canonical(const GiNaC::ex& e, GiNaC::ex& out, size_t max_terms = 20000) const;
  // The same back in sin and cos: a shorter, exact form of a derived expression.
  GiNaC::ex reduced(const GiNaC::ex& e) const;

  // d/dq_i of an expression in s, c form: the chain rule through s_i' = c_i, c_i' = -s_i, on
  // polynomials. (GiNaC's own diff of sin(q) finds its derivative by throwing and catching an
  // exception per call, which dominated the derivation of long chains.)
  GiNaC::ex diff_q(const GiNaC::ex& sc_form, size_t i) const;
  // sum_j d/dq_j (e) q'_j, the rate of an s, c form along the motion with q'' = 0, in one pass:
  // the derivative in eps at 0 of e at q + eps q' (s_j + eps c_j q'_j, c_j - eps s_j q'_j).
  GiNaC::ex rate_along_motion(const GiNaC::ex& sc_form) const;

  const std::vector<bool>& is_angle() const { return is_angle_; }
  const GiNaC::symbol& s(size_t i) const { return s_[i]; }
  const GiNaC::symbol& c(size_t i) const { return c_[i]; }

 private:
  const SymbolTable& symbols_;
  std::vector<bool> is_angle_;
  std::vector<GiNaC::symbol> s_, c_;
  GiNaC::exmap to_sc_, from_sc_, squares_;
};

}  // namespace eomc
