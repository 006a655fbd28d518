// GiNaC expressions to expression tapes (rt::ExpressionTape): common subexpressions shared by
// hash-consing, sin and cos of each angle once (and of sums of angles by the addition formulas,
// in those), many outputs in one tape; and a large-motion model's equations as the
// rt::MultibodyProgram that rt::MultibodyModel interprets and emit_multibody.hpp prints.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "derive/multibody_equations.hpp"
#include "eomc/expression_tape.hpp"
#include "eomc/multibody_model.hpp"
#include "output/canonical_order.hpp"

namespace eomc {

// Builds one tape from many expressions. Every expression is read through its canonical form
// (canonical_order.hpp): operands in the order of their keys, never GiNaC's hash order, so the
// same expressions give the same tape, slot for slot, in every process. Equal instructions are
// one slot (structural hash-consing over the tape), and each GiNaC subexpression is translated
// once (a map by GiNaC::ex_is_less).
class TapeBuilder {
 public:
  // Variables [0, n_invariant) are parameters: the slots that read only them (and constants) are
  // hoisted by finish() into a first section of their own, which a model evaluates when its
  // parameters change, not at every call; products multiply their parameter factors first.
  explicit TapeBuilder(int n_variables, int n_invariant = 0);
  // `s` reads variable i.
  void bind(const GiNaC::ex& s, int variable);
  // `s` stands for the value already in `slot` (a derived parameter defined in the same tape).
  void bind_slot(const GiNaC::ex& s, int slot);
  // `s` is an angle: sin and cos of s and of integer combinations of angles (q1 - q2, 2 q1) are
  // read from sin(s) and cos(s) by the addition formulas.
  void angle(const GiNaC::ex& s);
  // The slot of `e`. A symbol not bound, a complex number or a function without a runtime
  // counterpart throws std::invalid_argument naming it.
  int slot(const GiNaC::ex& e);
  // Appends `e` to the outputs; returns its slot.
  int output(const GiNaC::ex& e);
  // Closes the current section (rt::ExpressionTape::section_ends).
  void end_section();
  // The tape; with n_invariant > 0 its slots reordered, the parameter-only ones first as section
  // 0 and the sections given after it (their slots in the order they were made).
  rt::ExpressionTape finish();

 private:
  int intern(const rt::TapeInstruction& in);
  int constant(double v);
  int unary(rt::TapeOp op, int a);
  int binary(rt::TapeOp op, int a, int b);
  int emit(const GiNaC::ex& e, bool negate);
  int emit_factor(const CanonicalForm::Factor& f);
  int positive_power(int base, int n);
  int trig(bool sine, const GiNaC::ex& arg);

  rt::ExpressionTape tape_;
  int n_invariant_ = 0;
  std::vector<char> invariant_;  // per slot: reads only parameters and constants
  CanonicalForm form_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> symbols_;  // symbol -> slot
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> variables_;  // symbol -> variable (slot made on use)
  std::map<GiNaC::ex, bool, GiNaC::ex_is_less> angles_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> memo_[2], sin_memo_, cos_memo_;
  // Structural hash-consing: the instruction's fields (the constant's bits) to its slot.
  std::map<std::tuple<int, int, int, std::uint64_t>, int> interned_;
};

// The interpreted model's program: the tapes of the derived parameters and of the dynamics
// (the parameter-only slots; M's packed lower triangle, f; the outputs; dr/dq, dr/dq' of
// r = M(q) q'' - f by GiNaC diff),
// in the variable layout of rt::MultibodyProgram. Deterministic. Throws std::invalid_argument
// if an expression reads a symbol outside the equations' own, or M is not n x n, f not n x 1.
rt::MultibodyProgram multibody_program(const MultibodyEquations& eq);

// The symbol -> variable map of that layout, for other tapes over the same variables.
std::map<GiNaC::ex, int, GiNaC::ex_is_less> multibody_variables(const MultibodyEquations& eq);

}  // namespace eomc
