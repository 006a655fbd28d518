// One instruction of the runtime's postfix programs: all that an emitted solver's tables need,
// without <cmath>, <string> or <vector> (emitted sources stay quick to compile).
#pragma once

namespace eomc::rt {

// Operations of an ExpressionProgram (postfix). `arity` pops that many values for add/mul.
enum class Op { constant, time, variable, add, mul, pow, sin, cos, tan, exp, log, sqrt, sinh, cosh, tanh, abs, bessel_i0, bessel_i1 };

struct Instruction {
  Op op;
  double value = 0;  // constant
  int arity = 0;     // add, mul; the index of a variable
};

}  // namespace eomc::rt
