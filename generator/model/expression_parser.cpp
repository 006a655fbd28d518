// Model expressions to GiNaC: a recursive-descent parser with exact numbers, located errors and stated limits.
#include "model/expression_parser.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "model/model_error.hpp"
#include "model/special_functions.hpp"
#include "model/symbols.hpp"

namespace eomc {

namespace {

using GiNaC::ex;

// Functions by name and number of arguments.
const std::map<std::string, std::pair<size_t, ex (*)(const std::vector<ex>&)>>& functions() {
  static const std::map<std::string, std::pair<size_t, ex (*)(const std::vector<ex>&)>> f = {
      {"sin", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::sin(a[0]); }}},
      {"cos", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::cos(a[0]); }}},
      {"tan", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::tan(a[0]); }}},
      {"exp", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::exp(a[0]); }}},
      {"log", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::log(a[0]); }}},
      {"sqrt", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::sqrt(a[0]); }}},
      {"pow", {2, +[](const std::vector<ex>& a) -> ex { return GiNaC::pow(a[0], a[1]); }}},
      {"abs", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::abs(a[0]); }}},
      {"sinh", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::sinh(a[0]); }}},
      {"cosh", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::cosh(a[0]); }}},
      {"tanh", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::tanh(a[0]); }}},
      {"asin", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::asin(a[0]); }}},
      {"acos", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::acos(a[0]); }}},
      {"atan", {1, +[](const std::vector<ex>& a) -> ex { return GiNaC::atan(a[0]); }}},
      {"besselI0", {1, +[](const std::vector<ex>& a) -> ex { return ex(besselI0(a[0])); }}},
      {"besselI1", {1, +[](const std::vector<ex>& a) -> ex { return ex(besselI1(a[0])); }}},
  };
  return f;
}

class Parser {
 public:
  Parser(const ExprText& e, const std::string& what, const NameResolver& resolve, const NameSize& name_size)
      : e_(e), s_(e.text), what_(what), resolve_(resolve), name_size_(name_size) {}

  ExpandedSize size;  // of the expression run() returns

  ex run() {
    if (s_.size() > max_expression_length)
      throw ModelError(e_.loc, fmt::format("{} is {} characters long; an expression may have at most {}", what_, s_.size(),
                                           max_expression_length));
    skip();
    if (i_ == s_.size()) fail(0, "it is empty");
    auto [v, whole] = sum();
    size = whole;
    if (i_ < s_.size()) {
      if (s_[i_] == ')') fail(i_, "')' without a matching '('");
      fail(i_, fmt::format("expected an operator or the end at '{}'", token_at(i_)));
    }
    return v;
  }

 private:
  SourceLoc at(size_t offset) const {
    SourceLoc l = e_.loc;
    l.column += static_cast<int>(offset);
    return l;
  }
  [[noreturn]] void fail(size_t offset, const std::string& why) const {
    std::string text = s_.size() <= 120 ? fmt::format(" '{}'", s_) : std::string();
    throw ModelError(at(offset), fmt::format("cannot parse {}{}: {}", what_, text, why));
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  // The token starting at `k`, for messages.
  std::string token_at(size_t k) const {
    if (k >= s_.size()) return "";
    if (identifier_start(s_[k])) {
      size_t j = k;
      while (j < s_.size() && identifier_char(s_[j])) ++j;
      return s_.substr(k, j - k);
    }
    if (std::isdigit(static_cast<unsigned char>(s_[k])) || s_[k] == '.') return s_.substr(k, number_literal_end(s_, k) - k);
    return s_.substr(k, 1);
  }
  // Entered once per nesting level (parentheses, signs, calls, exponents).
  struct Level {
    Parser& p;
    Level(Parser& parser, size_t offset) : p(parser) {
      if (++p.depth_ > max_expression_depth)
        throw ModelError(p.at(offset), fmt::format("{} is nested more than {} levels deep (parentheses, signs and calls)", p.what_,
                                                   max_expression_depth));
    }
    ~Level() { --p.depth_; }
  };

  // A parsed subexpression with the estimate of its expanded size (expanded_size).
  struct Node {
    ex v;
    ExpandedSize size;
  };
  // The size of a new node from its operands', refused at `offset` beyond the limits. A
  // numeric result is sized by its exact value (GiNaC has computed it).
  Node checked(ex v, const ExpandedSize& estimate, size_t from, size_t offset) const {
    ExpandedSize size = GiNaC::is_a<GiNaC::numeric>(v) ? number_size(GiNaC::ex_to<GiNaC::numeric>(v)) : estimate;
    require_within_limits(size, from, offset);
    return {std::move(v), size};
  }
  void require_within_limits(const ExpandedSize& estimate, size_t from, size_t offset) const {
    if (std::string why = expansion_beyond_limits(estimate); !why.empty()) {
      size_t to = i_;
      while (to > from && (s_[to - 1] == ' ' || s_[to - 1] == '\t')) --to;
      fail(offset, fmt::format("'{}': {} (nested powers and products of sums multiply)", s_.substr(from, to - from), why));
    }
  }

  Node sum() {
    size_t from = i_;
    Node v = product();
    while (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) {
      size_t op_at = i_;
      char op = s_[i_++];
      skip();
      Node r = product();
      ExpandedSize size = sum_size(v.size, r.size);
      require_within_limits(size, from, op_at);
      v = checked(op == '+' ? v.v + r.v : v.v - r.v, size, from, op_at);
    }
    return v;
  }

  Node product() {
    size_t from = i_;
    Node v = signed_power();
    while (i_ < s_.size() && (s_[i_] == '*' || s_[i_] == '/')) {
      size_t op_at = i_;
      char op = s_[i_++];
      skip();
      size_t where = i_;
      Node r = signed_power();
      if (op == '/' && r.v.is_zero()) fail(where, fmt::format("division by zero ('{}' is 0)", s_.substr(where, i_ - where)));
      // A quotient expands as the product with the divisor's expansion: (a + b)/(c + d) is
      // counted as (a + b)(c + d), an upper bound.
      ExpandedSize size = product_size(v.size, r.size);
      require_within_limits(size, from, op_at);
      v = checked(op == '*' ? v.v * r.v : v.v / r.v, size, from, op_at);
    }
    return v;
  }

  Node signed_power() {
    if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) {
      Level level(*this, i_);
      char op = s_[i_++];
      skip();
      Node v = signed_power();
      if (op == '-') v.v = -v.v;
      return v;
    }
    return power();
  }

  Node power() {
    size_t base_at = i_;
    Node base = primary();
    if (i_ >= s_.size() || s_[i_] != '^') return base;
    size_t caret = i_++;
    skip();
    size_t exp_at = i_;
    ex exponent;
    {
      Level level(*this, exp_at);
      if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) {
        char op = s_[i_++];
        skip();
        exponent = primary().v;
        if (op == '-') exponent = -exponent;
      } else {
        exponent = primary().v;
      }
    }
    if (i_ < s_.size() && s_[i_] == '^') fail(i_, "chained powers: write a^(b^c) or (a^b)^c");
    if (GiNaC::is_a<GiNaC::numeric>(base.v) && GiNaC::is_a<GiNaC::numeric>(exponent)) {
      const auto& b = GiNaC::ex_to<GiNaC::numeric>(base.v);
      const auto& x = GiNaC::ex_to<GiNaC::numeric>(exponent);
      if (!exact_power_fits(b, x))
        fail(caret, fmt::format("'{}' is too large to compute exactly (more than {} bits)", s_.substr(base_at, i_ - base_at), max_exact_bits));
    }
    if (GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(exponent)) > max_exponent)
      fail(exp_at, fmt::format("the exponent '{}' is beyond ±{}", s_.substr(exp_at, i_ - exp_at), max_exponent));
    if (std::string why = undefined_power(base.v, exponent); !why.empty()) fail(base_at, why);
    // Before GiNaC builds it: (c x)^n holds c^n, and a power of a power multiplies the exponents.
    ExpandedSize size = power_size(base.size, exponent);
    require_within_limits(size, base_at, caret);
    ex v;
    try {
      v = GiNaC::pow(base.v, exponent);
    } catch (const std::exception& x) {
      fail(base_at, fmt::format("'{}' cannot be evaluated ({})", s_.substr(base_at, i_ - base_at), x.what()));
    }
    return checked(std::move(v), size, base_at, caret);
  }

  Node primary() {
    if (i_ >= s_.size()) fail(i_, "expected a number, a name or '(' at the end");
    char c = s_[i_];
    size_t start = i_;
    if (c == '(') {
      Level level(*this, i_);
      ++i_;
      skip();
      if (i_ < s_.size() && s_[i_] == ')') fail(i_, "expected a number, a name or '(' at ')'");
      Node v = sum();
      if (i_ >= s_.size() || s_[i_] != ')') {
        if (i_ >= s_.size()) fail(start, "'(' without a matching ')'");
        fail(i_, fmt::format("expected an operator or ')' at '{}'", token_at(i_)));
      }
      ++i_;
      skip();
      return v;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      i_ = number_literal_end(s_, i_);
      std::string literal = s_.substr(start, i_ - start);
      auto epos = literal.find_first_of("eE");
      std::string mantissa = literal.substr(0, epos);
      if (std::count(literal.begin(), literal.end(), '.') > 1 || mantissa.find_first_of("0123456789") == std::string::npos)
        throw ModelError(at(start), fmt::format("malformed number '{}' in {}", literal, what_));
      if (epos != std::string::npos) {
        std::string digits = literal.substr(epos + 1);
        if (!digits.empty() && (digits[0] == '+' || digits[0] == '-')) digits = digits.substr(1);
        if (digits.size() > 4 || std::stol(digits) > max_decimal_exponent)
          throw ModelError(at(start), fmt::format("number '{}' in {} is out of range (a decimal exponent may be at most {})", literal,
                                                  what_, max_decimal_exponent));
      }
      skip();
      GiNaC::numeric n = exact_rational(literal);
      return {n, number_size(n)};
    }
    if (identifier_start(c)) {
      while (i_ < s_.size() && identifier_char(s_[i_])) ++i_;
      std::string name = s_.substr(start, i_ - start);
      skip();
      auto f = functions().find(name);
      if (f != functions().end()) {
        if (i_ >= s_.size() || s_[i_] != '(') fail(start, fmt::format("'{}' is a function: write {}(...)", name, name));
        Level level(*this, i_);
        size_t open = i_++;
        skip();
        std::vector<ex> args;
        std::vector<ExpandedSize> sizes;
        if (i_ < s_.size() && s_[i_] == ')') fail(i_, fmt::format("'{}' needs {} argument(s)", name, f->second.first));
        while (true) {
          Node a = sum();
          args.push_back(a.v);
          sizes.push_back(a.size);
          if (i_ < s_.size() && s_[i_] == ',') {
            ++i_;
            skip();
            continue;
          }
          if (i_ < s_.size() && s_[i_] == ')') break;
          if (i_ >= s_.size()) fail(open, "'(' without a matching ')'");
          fail(i_, fmt::format("expected ',' or ')' at '{}'", token_at(i_)));
        }
        ++i_;
        skip();
        if (args.size() != f->second.first)
          fail(start, fmt::format("'{}' takes {} argument(s), not {}", name, f->second.first, args.size()));
        if (name == "pow" && GiNaC::is_a<GiNaC::numeric>(args[0]) && GiNaC::is_a<GiNaC::numeric>(args[1]) &&
            !exact_power_fits(GiNaC::ex_to<GiNaC::numeric>(args[0]), GiNaC::ex_to<GiNaC::numeric>(args[1])))
          fail(start, fmt::format("'{}' is too large to compute exactly (more than {} bits)", s_.substr(start, i_ - start), max_exact_bits));
        if (name == "pow" && GiNaC::is_a<GiNaC::numeric>(args[1]) && GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(args[1])) > max_exponent)
          fail(start, fmt::format("the exponent of '{}' is beyond ±{}", s_.substr(start, i_ - start), max_exponent));
        std::string why = name == "pow" ? undefined_power(args[0], args[1]) : undefined_call(name, args[0]);
        if (!why.empty()) fail(start, why);
        // pow and sqrt are powers (GiNaC's sqrt(x) is x^(1/2)); any other call is one factor
        // whose arguments were sized where they were built.
        ExpandedSize size;
        if (name == "pow") size = power_size(sizes[0], args[1]);
        else if (name == "sqrt") size = power_size(sizes[0], GiNaC::numeric(1, 2));
        require_within_limits(size, start, start);
        ex v;
        try {
          v = f->second.second(args);
        } catch (const std::exception& x) {  // GiNaC's eval of e.g. log(0), tan(Pi/2): not a ModelError here
          fail(start, fmt::format("'{}' cannot be evaluated ({})", s_.substr(start, i_ - start), x.what()));
        }
        return checked(std::move(v), size, start, start);
      }
      if (name == "Pi") return {GiNaC::Pi, {}};
      ex v = resolve_(name, start);
      ExpandedSize size = name_size_ ? name_size_(v) : expanded_size(v);
      require_within_limits(size, start, start);
      return {v, size};
    }
    if (c == ')') fail(i_, "expected a number, a name or '(' at ')'");
    if (std::string("+-*/^,").find(c) != std::string::npos) fail(i_, fmt::format("expected a number, a name or '(' at '{}'", c));
    throw ModelError(at(i_), fmt::format("unexpected character '{}' in {}", c, what_));
  }

  const ExprText& e_;
  const std::string& s_;
  const std::string& what_;
  const NameResolver& resolve_;
  const NameSize& name_size_;
  size_t i_ = 0;
  int depth_ = 0;
};

}  // namespace

std::string undefined_call(const std::string& function, const GiNaC::ex& arg) {
  if (function == "log" && arg.is_zero()) return "log(0) is undefined";
  if (function == "tan") {
    GiNaC::ex k = (arg / GiNaC::Pi - GiNaC::numeric(1, 2)).expand();
    if (GiNaC::is_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_integer()) return "tan at a pole (an odd multiple of Pi/2)";
  }
  return "";
}

std::string undefined_power(const GiNaC::ex& base, const GiNaC::ex& exponent) {
  if (!base.is_zero() || !GiNaC::is_a<GiNaC::numeric>(exponent)) return "";
  const auto& x = GiNaC::ex_to<GiNaC::numeric>(exponent);
  if (x.is_zero()) return "0^0 is undefined";
  if (!x.is_real() || x.is_negative()) return "division by zero (0 raised to a negative power)";
  return "";
}

bool exact_power_fits(const GiNaC::numeric& base, const GiNaC::numeric& exponent) {
  if (!base.is_rational() || !exponent.is_rational()) return true;  // floats and complex stay small
  if (base.is_zero() || base == 1 || base == -1) return true;
  GiNaC::numeric e = GiNaC::abs(exponent);
  // |exponent| beyond the limit can never fit, and must not reach integer_length below.
  if (e > GiNaC::numeric(static_cast<long>(max_exact_bits))) return false;
  double bits = static_cast<double>(GiNaC::numer(base).int_length() + GiNaC::denom(base).int_length());
  return bits * e.to_double() <= static_cast<double>(max_exact_bits);
}

ExpandedSize number_size(const GiNaC::numeric& n) {
  if (!n.is_rational()) return {};  // a float stays one double, a complex two
  double bits = 0;
  for (const GiNaC::numeric& part : {GiNaC::numer(n), GiNaC::denom(n)}) {
    GiNaC::numeric a = GiNaC::abs(part);
    if (a.is_zero() || a == 1) continue;
    long length = a.int_length();  // 2^(length-1) <= a < 2^length
    // log2 exactly enough: the leading 53 bits as a double, the rest as a shift.
    bits += length > 1000 ? static_cast<double>(length) : std::log2(a.to_double());
  }
  return {1, bits};
}

ExpandedSize sum_size(const ExpandedSize& a, const ExpandedSize& b) {
  // Terms add; coefficients that meet add too: log2(2^a + 2^b).
  double hi = std::max(a.bits, b.bits), lo = std::min(a.bits, b.bits);
  return {a.terms + b.terms, hi + std::log2(1 + std::exp2(lo - hi))};
}

ExpandedSize product_size(const ExpandedSize& a, const ExpandedSize& b) {
  // Every term of one by every term of the other; a coefficient of the result sums at most
  // min(terms) products of coefficients.
  return {a.terms * b.terms, a.bits + b.bits + std::log2(std::min(a.terms, b.terms))};
}

ExpandedSize power_size(const ExpandedSize& base, const GiNaC::ex& exponent) {
  // The integer power n that expansion multiplies out: |x| rounded up for a number x (the
  // fractional part stays a root of the base), the number in a sum (a^(y+3) = a^y a^3), none
  // for a symbolic exponent (a^y stays one factor).
  GiNaC::numeric x = 0;
  if (GiNaC::is_a<GiNaC::numeric>(exponent)) x = GiNaC::ex_to<GiNaC::numeric>(exponent);
  else if (GiNaC::is_a<GiNaC::add>(exponent))
    for (size_t i = 0; i < exponent.nops(); ++i)
      if (GiNaC::is_a<GiNaC::numeric>(exponent.op(i))) x = GiNaC::ex_to<GiNaC::numeric>(exponent.op(i));
  if (!x.is_real()) return {1, base.bits};
  double n = std::ceil(std::fabs(x.to_double()));
  if (n <= 1) return n == 0 ? ExpandedSize{1, 0} : base;
  // (t terms)^n has at most C(t + n - 1, n) terms (the monomials of degree n in t
  // variables), each coefficient a multinomial coefficient (at most t^n) times n coefficients.
  double t = base.terms;
  double terms = std::exp2((std::lgamma(t + n) - std::lgamma(t) - std::lgamma(n + 1)) / std::log(2.0));
  return {std::max(1.0, std::round(terms)), n * (base.bits + std::log2(t))};
}

ExpandedSize expanded_size(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return number_size(GiNaC::ex_to<GiNaC::numeric>(e));
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    bool add = GiNaC::is_a<GiNaC::add>(e);
    ExpandedSize s = expanded_size(e.op(0));
    for (size_t i = 1; i < e.nops(); ++i) s = add ? sum_size(s, expanded_size(e.op(i))) : product_size(s, expanded_size(e.op(i)));
    return s;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) return power_size(expanded_size(e.op(0)), e.op(1));
  return {};  // a symbol, a constant, a function call: one factor
}

std::string expansion_beyond_limits(const ExpandedSize& s) {
  if (!(s.terms <= max_expanded_terms))
    return fmt::format("it would expand to about {:.3g} terms; an expression may expand to at most {:g}", s.terms, max_expanded_terms);
  if (!(s.bits <= max_expanded_bits))
    return fmt::format("it would expand to coefficients of about {:.3g} bits; at most {:g} are allowed", s.bits, max_expanded_bits);
  return "";
}

GiNaC::ex parse_expression(const ExprText& e, const std::string& what, const NameResolver& resolve) {
  return parse_expression(e, what, resolve, {}, nullptr);
}

GiNaC::ex parse_expression(const ExprText& e, const std::string& what, const NameResolver& resolve, const NameSize& name_size,
                           ExpandedSize* size) {
  register_special_functions();
  Parser p(e, what, resolve, name_size);
  GiNaC::ex v = p.run();
  if (size) *size = p.size;
  return v;
}

}  // namespace eomc
