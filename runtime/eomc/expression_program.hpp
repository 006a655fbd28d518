// A compiled scalar function for scenario inputs (of time) and for model programs (of the
// parameters): a small stack program of doubles.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "eomc/instruction.hpp"

namespace eomc::rt {

// Runs the postfix code [begin, end) with a stack of `max_depth` values: time t, variables[i]
// for each Op::variable i. Emitted solvers evaluate their constant matrices from such tables.
// Inline, so that emitted solvers (also when compiled on the fly and loaded with dlopen) need
// only this header.
inline double evaluate_instructions(const Instruction* begin, const Instruction* end, double t, const double* variables, int max_depth = 64);

// f(t) for one input, active on [from, to] and zero outside (the thesis's bump is
// -0.416 sin(4.61 t) for 0 <= t <= 0.6815, else 0).
struct ExpressionProgram {
  std::vector<Instruction> code;
  double from = -1e300, to = 1e300;
  int max_depth = 64;  // stack depth the code needs (set by the compiler)
  double operator()(double t) const;
  // The program at time t with variables[i] for each Op::variable i (no [from, to] window).
  double evaluate(double t, const double* variables) const;
};

inline double evaluate_instructions(const Instruction* begin, const Instruction* end, double t, const double* variables, int max_depth) {
  double small[64];
  std::vector<double> large;
  double* stack = small;
  if (max_depth > 64) {
    large.resize(static_cast<size_t>(max_depth));
    stack = large.data();
  }
  int sp = 0;
  for (const Instruction* in = begin; in != end; ++in) {
    const Instruction& ins = *in;
    switch (ins.op) {
      case Op::constant: stack[sp++] = ins.value; break;
      case Op::time: stack[sp++] = t; break;
      case Op::variable: stack[sp++] = variables[ins.arity]; break;
      case Op::add: {
        double s = 0;
        for (int i = 0; i < ins.arity; ++i) s += stack[--sp];
        stack[sp++] = s;
        break;
      }
      case Op::mul: {
        double p = 1;
        for (int i = 0; i < ins.arity; ++i) p *= stack[--sp];
        stack[sp++] = p;
        break;
      }
      case Op::pow: {
        double e = stack[--sp], b = stack[--sp];
        stack[sp++] = std::pow(b, e);
        break;
      }
      case Op::sin: stack[sp - 1] = std::sin(stack[sp - 1]); break;
      case Op::cos: stack[sp - 1] = std::cos(stack[sp - 1]); break;
      case Op::tan: stack[sp - 1] = std::tan(stack[sp - 1]); break;
      case Op::exp: stack[sp - 1] = std::exp(stack[sp - 1]); break;
      case Op::log: stack[sp - 1] = std::log(stack[sp - 1]); break;
      case Op::sqrt: stack[sp - 1] = std::sqrt(stack[sp - 1]); break;
      case Op::sinh: stack[sp - 1] = std::sinh(stack[sp - 1]); break;
      case Op::cosh: stack[sp - 1] = std::cosh(stack[sp - 1]); break;
      case Op::tanh: stack[sp - 1] = std::tanh(stack[sp - 1]); break;
      case Op::abs: stack[sp - 1] = std::fabs(stack[sp - 1]); break;
      case Op::bessel_i0: stack[sp - 1] = std::cyl_bessel_i(0.0, stack[sp - 1]); break;
      case Op::bessel_i1: stack[sp - 1] = std::cyl_bessel_i(1.0, stack[sp - 1]); break;
    }
  }
  return sp == 1 ? stack[0] : std::nan("");
}

}  // namespace eomc::rt
