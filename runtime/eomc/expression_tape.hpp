// A straight-line program in SSA form (an expression tape): each instruction computes one slot
// from earlier slots, variables or a constant, so that a subexpression shared by many outputs
// (M, f, their partials, the outputs of a large-motion model) is computed once. Plain data,
// built by the generator (output/multibody_program.hpp) and interpreted here; emitted solvers
// print the same instructions as C++ (output/emit_multibody.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eomc::rt {

enum class TapeOp : std::uint8_t {
  constant,  // value
  variable,  // variables[a]
  add, sub, mul, div,  // slot a (op) slot b
  neg,       // -slot a
  ipow,      // slot a ^ b (b an integer, |b| > 2)
  pow,       // slot a ^ slot b
  sin, cos, tan, exp, log, sqrt, abs, sinh, cosh, tanh, asin, acos, atan,
  atan2,     // atan2(slot a, slot b)
};
const char* tape_op_name(TapeOp op);
// Number of slot operands (0 for constant and variable, 2 for the binary ops but ipow).
int tape_op_arity(TapeOp op);

struct TapeInstruction {
  TapeOp op = TapeOp::constant;
  std::int32_t a = 0, b = 0;  // operand slots (or the variable's index, or ipow's exponent in b)
  double value = 0;           // constant
  bool operator==(const TapeInstruction&) const = default;
};

struct ExpressionTape {
  int n_variables = 0;
  std::vector<TapeInstruction> code;  // code[i] computes slot i, from slots < i
  std::vector<std::int32_t> outputs;  // the slot of each output, in order
  // The code in consecutive sections: section k is [section_ends[k-1], section_ends[k]) (the first
  // starts at 0), so that a caller evaluates only the prefix it needs (a model's rhs reads M and
  // f, its outputs the next section, its Jacobian the last). Empty: one section, the whole code.
  std::vector<std::int32_t> section_ends;

  int n_slots() const { return static_cast<int>(code.size()); }
  int n_sections() const { return section_ends.empty() ? 1 : static_cast<int>(section_ends.size()); }
  int section_begin(int k) const { return k == 0 ? 0 : section_ends[static_cast<size_t>(k - 1)]; }
  int section_end(int k) const { return section_ends.empty() ? n_slots() : section_ends[static_cast<size_t>(k)]; }

  // Slots [begin, end) into registers (n_slots() doubles; the slots below begin already hold
  // their values). No allocation.
  void evaluate(const double* variables, double* registers, int begin, int end) const;
  void evaluate(const double* variables, double* registers) const { evaluate(variables, registers, 0, n_slots()); }
  // The outputs [first, last) of evaluated registers.
  void gather(const double* registers, double* out, int first, int last) const;

  // The structural invariant (operands before their slot, variables in range, outputs and
  // sections valid); empty when sound, else what is wrong.
  std::string validate() const;
};

}  // namespace eomc::rt
