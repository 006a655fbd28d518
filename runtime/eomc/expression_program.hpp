// A compiled scalar function of time for scenario inputs: a small stack program of doubles.
#pragma once

#include <string>
#include <vector>

namespace eomc::rt {

// Operations of an ExpressionProgram (postfix). `arity` pops that many values for add/mul.
enum class Op { constant, time, add, mul, pow, sin, cos, tan, exp, log, sqrt, sinh, cosh, tanh, abs };

struct Instruction {
  Op op;
  double value = 0;  // constant
  int arity = 0;     // add, mul
};

// f(t) for one input, active on [from, to] and zero outside (the thesis's bump is
// -0.416 sin(4.61 t) for 0 <= t <= 0.6815, else 0).
struct ExpressionProgram {
  std::vector<Instruction> code;
  double from = -1e300, to = 1e300;
  double operator()(double t) const;
};

}  // namespace eomc::rt
