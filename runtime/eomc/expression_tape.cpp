// Interpretation of expression tapes.
#include "eomc/expression_tape.hpp"

#include <cmath>

#include <fmt/format.h>

namespace eomc::rt {

const char* tape_op_name(TapeOp op) {
  switch (op) {
    case TapeOp::constant: return "constant";
    case TapeOp::variable: return "variable";
    case TapeOp::add: return "add";
    case TapeOp::sub: return "sub";
    case TapeOp::mul: return "mul";
    case TapeOp::div: return "div";
    case TapeOp::neg: return "neg";
    case TapeOp::ipow: return "ipow";
    case TapeOp::pow: return "pow";
    case TapeOp::sin: return "sin";
    case TapeOp::cos: return "cos";
    case TapeOp::tan: return "tan";
    case TapeOp::exp: return "exp";
    case TapeOp::log: return "log";
    case TapeOp::sqrt: return "sqrt";
    case TapeOp::abs: return "abs";
    case TapeOp::sinh: return "sinh";
    case TapeOp::cosh: return "cosh";
    case TapeOp::tanh: return "tanh";
    case TapeOp::asin: return "asin";
    case TapeOp::acos: return "acos";
    case TapeOp::atan: return "atan";
    case TapeOp::atan2: return "atan2";
  }
  return "?";
}

int tape_op_arity(TapeOp op) {
  switch (op) {
    case TapeOp::constant:
    case TapeOp::variable: return 0;
    case TapeOp::add:
    case TapeOp::sub:
    case TapeOp::mul:
    case TapeOp::div:
    case TapeOp::pow:
    case TapeOp::atan2: return 2;
    default: return 1;
  }
}

namespace {

// x^n by squaring (n may be negative): exact for the small exponents GiNaC leaves.
double integer_power(double x, int n) {
  unsigned m = n < 0 ? static_cast<unsigned>(-static_cast<long>(n)) : static_cast<unsigned>(n);
  double r = 1, b = x;
  while (m) {
    if (m & 1u) r *= b;
    b *= b;
    m >>= 1;
  }
  return n < 0 ? 1.0 / r : r;
}

}  // namespace

void ExpressionTape::evaluate(const double* variables, double* r, int begin, int end) const {
  const TapeInstruction* c = code.data();
  for (int i = begin; i < end; ++i) {
    const TapeInstruction& in = c[i];
    switch (in.op) {
      case TapeOp::constant: r[i] = in.value; break;
      case TapeOp::variable: r[i] = variables[in.a]; break;
      case TapeOp::add: r[i] = r[in.a] + r[in.b]; break;
      case TapeOp::sub: r[i] = r[in.a] - r[in.b]; break;
      case TapeOp::mul: r[i] = r[in.a] * r[in.b]; break;
      case TapeOp::div: r[i] = r[in.a] / r[in.b]; break;
      case TapeOp::neg: r[i] = -r[in.a]; break;
      case TapeOp::ipow: r[i] = integer_power(r[in.a], in.b); break;
      case TapeOp::pow: r[i] = std::pow(r[in.a], r[in.b]); break;
      case TapeOp::sin: r[i] = std::sin(r[in.a]); break;
      case TapeOp::cos: r[i] = std::cos(r[in.a]); break;
      case TapeOp::tan: r[i] = std::tan(r[in.a]); break;
      case TapeOp::exp: r[i] = std::exp(r[in.a]); break;
      case TapeOp::log: r[i] = std::log(r[in.a]); break;
      case TapeOp::sqrt: r[i] = std::sqrt(r[in.a]); break;
      case TapeOp::abs: r[i] = std::fabs(r[in.a]); break;
      case TapeOp::sinh: r[i] = std::sinh(r[in.a]); break;
      case TapeOp::cosh: r[i] = std::cosh(r[in.a]); break;
      case TapeOp::tanh: r[i] = std::tanh(r[in.a]); break;
      case TapeOp::asin: r[i] = std::asin(r[in.a]); break;
      case TapeOp::acos: r[i] = std::acos(r[in.a]); break;
      case TapeOp::atan: r[i] = std::atan(r[in.a]); break;
      case TapeOp::atan2: r[i] = std::atan2(r[in.a], r[in.b]); break;
    }
  }
}

void ExpressionTape::gather(const double* registers, double* out, int first, int last) const {
  for (int k = first; k < last; ++k) out[k - first] = registers[outputs[static_cast<size_t>(k)]];
}

std::string ExpressionTape::validate() const {
  for (int i = 0; i < n_slots(); ++i) {
    const TapeInstruction& in = code[static_cast<size_t>(i)];
    if (in.op == TapeOp::variable && (in.a < 0 || in.a >= n_variables))
      return fmt::format("slot {} reads variable {} of {}", i, in.a, n_variables);
    const int arity = tape_op_arity(in.op);
    if ((arity >= 1 && (in.a < 0 || in.a >= i)) || (arity == 2 && in.op != TapeOp::ipow && (in.b < 0 || in.b >= i)))
      return fmt::format("slot {} ({}) reads a slot that is not earlier", i, tape_op_name(in.op));
  }
  for (size_t k = 0; k < outputs.size(); ++k)
    if (outputs[k] < 0 || outputs[k] >= n_slots()) return fmt::format("output {} is slot {} of {}", k, outputs[k], n_slots());
  int prev = 0;
  for (size_t k = 0; k < section_ends.size(); ++k) {
    if (section_ends[k] < prev || section_ends[k] > n_slots()) return fmt::format("section {} ends at {}", k, section_ends[k]);
    prev = section_ends[k];
  }
  if (!section_ends.empty() && section_ends.back() != n_slots()) return "the last section does not end at the code's end";
  return {};
}

}  // namespace eomc::rt
