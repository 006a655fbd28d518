// Model items evaluated at the parameter values, with every fault (division by zero, log or root of a negative number, overflow) named.
#pragma once

#include <functional>
#include <string>

#include <ginac/ginac.h>

#include "model/model_ir.hpp"

namespace eomc {

class SymbolTable;

// `e` (parsed from `text`) with the parameter `values` substituted, evaluated bottom-up so
// that a fault is caught where it arises: a division by zero, an even root or a non-integer
// power of a negative number, log of a number that is not positive, a function that
// overflows (besselI0 of 1000) or has a pole there (tan(Pi/2)), a power too large to
// compute exactly, a number beyond the range of a double. Throws ModelError at `text.loc`:
//   "{what} '{text}' cannot be evaluated at the parameter values: division by zero ('-250+ms' is 0)".
// Symbols without a value (coordinates, inputs) stay symbols.
// `at` says where in the message ("the parameter values and the reference e = 0, e_dot = 0").
GiNaC::ex evaluate_at(const GiNaC::ex& e, const GiNaC::exmap& values, const ExprText& text, const std::string& what,
                      const std::string& at = "the parameter values");

// Calls f(expression, "body 'wheel' mass") for every expression of the model's bodies, elements
// and loads (derived parameters and conditions are evaluated where they are read).
void for_each_item_expression(const Model& model, const std::function<void(const ExprText&, const std::string&)>& f);

// Every expression of the model that the parser accepts, evaluated at `values` by evaluate_at:
// body masses, inertias, motions and points; element stiffnesses, dampings, lengths, EI, JG and
// deflections; force-law parameters (clearance, coefficients, bound, rebound); loads; [model]
// gravity; and each `expression` law's force with its slopes in e and e_dot at the reference
// e = 0, e_dot = 0, where the static equilibrium starts. An expression that does not parse is
// left to the stage that reads it (its diagnostic names the item the same way).
void require_evaluable_items(const SymbolTable& symbols, const GiNaC::exmap& values);

// Values no element can have, each a ModelError at its key: a negative EI (beam, beam2) or JG
// (beam, torsion) whatever `negative` says (a negative spring rate may be intended, a negative
// section stiffness is impossible; zero is a hinge), a torsion section's length that is not
// positive, a gap law's negative clearance. Expressions that do not parse or evaluate are left
// to require_evaluable_items and the stages that read them.
void require_possible_values(const SymbolTable& symbols, const GiNaC::exmap& values);

// The tension of an `expression` law, or one of its slopes, at numeric `values` (parameters,
// e and e_dot): a number, or a ModelError at the law's force naming the fault and `at`.
double law_expression_value(const GiNaC::ex& e, const GiNaC::exmap& values, const ExprText& force, const std::string& what,
                            const std::string& at);

}  // namespace eomc
