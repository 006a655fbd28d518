// Compilation of GiNaC expressions to postfix stack programs of doubles.
#include "output/program_compiler.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "derive/linear_form.hpp"
#include "model/model_error.hpp"
#include "output/canonical_order.hpp"

namespace eomc {

rt::ExpressionProgram compile_expression(const GiNaC::ex& e, const ProgramSymbols& symbols, const SourceLoc& loc,
                                         const std::string& what) {
  rt::ExpressionProgram prog;
  int depth = 0, max_depth = 0;
  // The expression as read canonically (canonical_order.hpp), never in GiNaC's (hash) order:
  // the operands of sums and products by their keys, a sum that is a factor or an integer
  // power's base negated when it leads negative, that sign in the product's coefficient. The
  // same model gives the same program, instruction for instruction, in every process.
  CanonicalForm form;
  auto push = [&](rt::Instruction ins, int pops) {
    prog.code.push_back(ins);
    depth += 1 - pops;
    max_depth = std::max(max_depth, depth);
  };
  auto push_number = [&](const GiNaC::numeric& n) {
    if (!n.is_real()) throw ModelError(loc, fmt::format("complex number in {}", what));
    push({rt::Op::constant, n.to_double(), 0}, 0);
  };
  std::function<void(const GiNaC::ex&, bool)> emit;
  // One factor of a canonical product (a flipped sum, or a power of one, negated).
  std::function<void(const CanonicalForm::Factor&)> emit_factor = [&](const CanonicalForm::Factor& f) {
    using namespace GiNaC;
    const ex& x = f.e;
    if (is_a<add>(x)) {
      emit(x, f.flip);
    } else if (is_a<power>(x)) {
      emit(x.op(0), f.flip);
      emit(x.op(1), false);
      push({rt::Op::pow, 0, 0}, 2);
    } else if (is_a<symbol>(x)) {
      if (symbols.time && x.is_equal(*symbols.time)) {
        push({rt::Op::time, 0, 0}, 0);
        return;
      }
      auto v = symbols.variables.find(x);
      if (v == symbols.variables.end())
        throw ModelError(loc, fmt::format("{} may only use {}, not '{}'", what, symbols.allowed, to_text(x)));
      push({rt::Op::variable, 0, v->second}, 0);
    } else if (is_a<function>(x)) {
      static const std::map<std::string, rt::Op> ops = {
          {"sin", rt::Op::sin},   {"cos", rt::Op::cos},   {"tan", rt::Op::tan},   {"exp", rt::Op::exp},
          {"log", rt::Op::log},   {"sinh", rt::Op::sinh}, {"cosh", rt::Op::cosh}, {"tanh", rt::Op::tanh},
          {"abs", rt::Op::abs},   {"besselI0", rt::Op::bessel_i0}, {"besselI1", rt::Op::bessel_i1}};
      std::string name = ex_to<function>(x).get_name();
      auto it = ops.find(name);
      if (it == ops.end() || x.nops() != 1) throw ModelError(loc, fmt::format("function '{}' is not available in {}", name, what));
      emit(x.op(0), false);
      push({it->second, 0, 0}, 1);
    } else if (is_a<constant>(x)) {
      push({rt::Op::constant, ex_to<numeric>(x.evalf()).to_double(), 0}, 0);
    } else {
      throw ModelError(loc, fmt::format("cannot evaluate '{}' in {}", to_text(x), what));
    }
  };
  // `x`, or -x when `negate`.
  emit = [&](const GiNaC::ex& x, bool negate) {
    using namespace GiNaC;
    if (is_a<numeric>(x)) {
      const numeric& n = ex_to<numeric>(x);
      push_number(negate ? -n : n);
    } else if (is_a<add>(x)) {
      std::vector<std::pair<std::string, ex>> terms;
      for (size_t i = 0; i < x.nops(); ++i) terms.emplace_back(form.key(x.op(i), negate), x.op(i));
      std::stable_sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [k, t] : terms) emit(t, negate);
      push({rt::Op::add, 0, static_cast<int>(terms.size())}, static_cast<int>(terms.size()));
    } else {
      const CanonicalForm::Product& p = form.product(x);
      const numeric c = negate ? -p.coefficient : p.coefficient;
      if (c.is_equal(1) && p.factors.size() == 1) {
        emit_factor(p.factors[0]);
        return;
      }
      // The coefficient (unless 1) and the factors, by key, as one product.
      std::vector<std::pair<std::string, const CanonicalForm::Factor*>> ops;
      const std::string coefficient = c.is_equal(1) ? "" : to_text(c);
      if (!c.is_equal(1)) ops.emplace_back(coefficient, nullptr);
      for (const auto& f : p.factors) ops.emplace_back(form.factor_key(f), &f);
      std::stable_sort(ops.begin(), ops.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [k, f] : ops) {
        if (f) emit_factor(*f);
        else push_number(c);
      }
      push({rt::Op::mul, 0, static_cast<int>(ops.size())}, static_cast<int>(ops.size()));
    }
  };
  emit(e, false);
  prog.max_depth = std::max(max_depth, 1);
  return prog;
}

}  // namespace eomc
