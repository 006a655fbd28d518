// Canonical keys, products and printing of expressions (canonical_order.hpp): nothing here
// reads GiNaC's operand order as an order, and nothing builds a GiNaC expression to print.
#include "output/canonical_order.hpp"

#include <algorithm>
#include <sstream>

namespace eomc {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

std::string default_text(const ex& e) {
  std::ostringstream os;
  os << GiNaC::dflt << e;
  return os.str();
}

std::string latex_text(const ex& e) {
  std::ostringstream os;
  os << GiNaC::latex << e;
  return os.str();
}

std::string joined(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? separator : "") + parts[i];
  return out;
}

bool is_integer_exponent(const ex& x) { return GiNaC::is_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_integer(); }

// A power that is read with its sum base negated when the sum leads negative.
bool is_power_of_sum(const ex& e) { return GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::add>(e.op(0)) && is_integer_exponent(e.op(1)); }

}  // namespace

const CanonicalForm::Product& CanonicalForm::product(const ex& e) {
  auto it = products_.find(e);
  if (it != products_.end()) return it->second;
  Product p;
  auto add_factor = [&](const ex& f) {
    Factor F{f, false};
    if (GiNaC::is_a<GiNaC::add>(f) && leads_negative(f)) {
      F.flip = true;
      p.coefficient = -p.coefficient;
    } else if (is_power_of_sum(f) && leads_negative(f.op(0))) {
      F.flip = true;
      if (GiNaC::ex_to<numeric>(f.op(1)).is_odd()) p.coefficient = -p.coefficient;
    }
    p.factors.push_back(F);
  };
  if (GiNaC::is_a<numeric>(e)) {
    p.coefficient = GiNaC::ex_to<numeric>(e);
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    for (size_t i = 0; i < e.nops(); ++i) {
      if (GiNaC::is_a<numeric>(e.op(i))) p.coefficient *= GiNaC::ex_to<numeric>(e.op(i));
      else add_factor(e.op(i));
    }
  } else {
    add_factor(e);
  }
  std::vector<std::pair<std::string, Factor>> keyed;
  for (const Factor& f : p.factors) keyed.emplace_back(factor_key(f), f);
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t i = 0; i < keyed.size(); ++i) p.factors[i] = keyed[i].second;
  return products_.emplace(e, std::move(p)).first->second;
}

const std::string& CanonicalForm::factor_key(const Factor& f) {
  auto& memo = factor_keys_[f.flip ? 1 : 0];
  auto it = memo.find(f.e);
  if (it != memo.end()) return it->second;
  using namespace GiNaC;
  const ex& e = f.e;
  std::string k;
  if (is_a<symbol>(e)) {
    k = ex_to<symbol>(e).get_name();
  } else if (is_a<numeric>(e) || is_a<constant>(e)) {
    k = default_text(e);
  } else if (is_a<add>(e)) {
    k = key(e, f.flip);
  } else if (is_a<power>(e)) {
    k = "^(" + key(e.op(0), f.flip) + "," + key(e.op(1)) + ")";
  } else {
    std::vector<std::string> parts;
    for (size_t i = 0; i < e.nops(); ++i) parts.push_back(key(e.op(i)));
    k = (is_a<function>(e) ? ex_to<function>(e).get_name() : std::string("?")) + "(" + joined(parts, ",") + ")";
  }
  return memo.emplace(e, std::move(k)).first->second;
}

const std::string& CanonicalForm::key(const ex& e, bool negate) {
  auto& memo = keys_[negate ? 1 : 0];
  auto it = memo.find(e);
  if (it != memo.end()) return it->second;
  std::string k;
  if (GiNaC::is_a<numeric>(e)) {
    const numeric& n = GiNaC::ex_to<numeric>(e);
    k = default_text(negate ? -n : n);
  } else if (GiNaC::is_a<GiNaC::add>(e)) {
    std::vector<std::string> parts;
    for (size_t i = 0; i < e.nops(); ++i) parts.push_back(key(e.op(i), negate));
    std::sort(parts.begin(), parts.end());
    k = "+(" + joined(parts, ",") + ")";
  } else {
    const Product& p = product(e);
    const numeric c = negate ? -p.coefficient : p.coefficient;
    std::vector<std::string> parts;
    for (const Factor& f : p.factors) parts.push_back(factor_key(f));
    if (c.is_equal(1) && parts.size() == 1) {
      k = parts[0];
    } else {
      if (!c.is_equal(1)) parts.push_back(default_text(c));
      std::sort(parts.begin(), parts.end());
      k = "*(" + joined(parts, ",") + ")";
    }
  }
  return memo.emplace(e, std::move(k)).first->second;
}

const std::string& CanonicalForm::key_without_coefficient(const ex& term) {
  auto it = rest_keys_.find(term);
  if (it != rest_keys_.end()) return it->second;
  std::string k = "1";
  if (GiNaC::is_a<GiNaC::add>(term)) {
    k = key(term);  // not a term of a flattened sum; for completeness
  } else if (!GiNaC::is_a<numeric>(term)) {
    std::vector<std::string> parts;
    for (const Factor& f : product(term).factors) parts.push_back(factor_key(f));
    k = parts.size() == 1 ? parts[0] : "*(" + joined(parts, ",") + ")";  // the factors are sorted
  }
  return rest_keys_.emplace(term, std::move(k)).first->second;
}

numeric CanonicalForm::coefficient(const ex& term) {
  if (GiNaC::is_a<GiNaC::add>(term)) return 1;
  return product(term).coefficient;
}

const std::vector<ex>& CanonicalForm::terms(const ex& sum) {
  auto it = terms_.find(sum);
  if (it != terms_.end()) return it->second;
  std::vector<std::pair<std::string, ex>> keyed;
  std::vector<ex> constants;
  for (size_t i = 0; i < sum.nops(); ++i) {
    if (GiNaC::is_a<numeric>(sum.op(i))) constants.push_back(sum.op(i));
    else keyed.emplace_back(key_without_coefficient(sum.op(i)), sum.op(i));
  }
  // The keys without coefficients are distinct in a sum (GiNaC collects like terms); the full
  // key would break a tie all the same.
  std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return key(a.second) < key(b.second);
  });
  std::vector<ex> out;
  for (const auto& [k, t] : keyed) out.push_back(t);
  out.insert(out.end(), constants.begin(), constants.end());
  return terms_.emplace(sum, std::move(out)).first->second;
}

bool CanonicalForm::leads_negative(const ex& sum) {
  auto it = leads_negative_.find(sum);
  if (it != leads_negative_.end()) return it->second;
  const std::vector<ex>& t = terms(sum);
  const bool negative = !t.empty() && coefficient(t.front()).csgn() < 0;
  return leads_negative_.emplace(sum, negative).first->second;
}

namespace {

// The printers: GiNaC's precedences (sum 40, product 50, power 60); an operand is put in
// parentheses when its own precedence is at most that of where it stands.
constexpr unsigned kSum = 40, kProduct = 50, kPower = 60;

class Printer {
 public:
  explicit Printer(bool latex) : latex_(latex) {}

  // `e` (-e when `negate`) where an operand of precedence `level` stands.
  std::string print(const ex& e, unsigned level = 0, bool negate = false) {
    if (GiNaC::is_a<numeric>(e)) {
      const numeric& n = GiNaC::ex_to<numeric>(e);
      return number(negate ? -n : n, level);
    }
    if (GiNaC::is_a<GiNaC::add>(e)) return parenthesized(sum(e, negate), level >= kSum);
    const CanonicalForm::Product& p = form_.product(e);
    const numeric c = negate ? -p.coefficient : p.coefficient;
    if (c.is_equal(1) && p.factors.size() == 1 && !(latex_ && in_denominator(p.factors[0])))
      return factor(p.factors[0], level);
    auto [negative, body] = product(c, p.factors);
    return parenthesized((negative ? minus() : "") + body, level >= kProduct || (negative && level >= kSum));
  }

 private:
  std::string parenthesized(const std::string& s, bool yes) const {
    if (!yes) return s;
    return latex_ ? "\\left(" + s + "\\right)" : "(" + s + ")";
  }
  std::string minus() const { return latex_ ? "- " : "-"; }
  std::string leaf(const ex& e) const { return latex_ ? latex_text(e) : default_text(e); }

  std::string number(const numeric& n, unsigned level) const {
    const bool compound = n.csgn() < 0 || (n.is_rational() && !n.is_integer()) || !n.is_real();
    return parenthesized(leaf(n), compound && level >= kProduct);
  }

  static bool negative_exponent(const ex& x) { return GiNaC::is_a<numeric>(x) && GiNaC::ex_to<numeric>(x).csgn() < 0; }
  static bool in_denominator(const CanonicalForm::Factor& f) { return GiNaC::is_a<GiNaC::power>(f.e) && negative_exponent(f.e.op(1)); }

  // A sum (negated when `negate`): its terms in canonical order, each with its sign.
  std::string sum(const ex& e, bool negate) {
    std::string out;
    bool first = true;
    for (const ex& t : form_.terms(e)) {
      bool negative = false;
      std::string body;
      if (GiNaC::is_a<numeric>(t)) {
        numeric n = GiNaC::ex_to<numeric>(t);
        if (negate) n = -n;
        negative = n.csgn() < 0;
        body = number(negative ? -n : n, kSum);
      } else {
        const CanonicalForm::Product& p = form_.product(t);
        const numeric c = negate ? -p.coefficient : p.coefficient;
        std::tie(negative, body) = product(c, p.factors);
      }
      if (latex_) out += first ? (negative ? "- " : "") : (negative ? " - " : " + ");
      else out += first ? (negative ? "-" : "") : (negative ? "-" : "+");
      out += body;
      first = false;
    }
    return out;
  }

  // A factor as read canonically: a sum or the base of a power of a sum negated when flipped.
  std::string factor(const CanonicalForm::Factor& f, unsigned level) {
    if (GiNaC::is_a<GiNaC::add>(f.e)) return parenthesized(sum(f.e, f.flip), level >= kSum);
    if (GiNaC::is_a<GiNaC::power>(f.e)) return parenthesized(power(f.e.op(0), f.flip, f.e.op(1), 0), level >= kPower);
    if (GiNaC::is_a<GiNaC::function>(f.e)) return function(f.e);
    return leaf(f.e);  // a symbol, a constant (or nothing the derivation makes)
  }

  // base^exponent, the base negated when `flip`; `level` only for an exponent of 1 (a
  // denominator's (a+b)^-1 printed as a + b).
  std::string power(const ex& base, bool flip, const ex& exponent, unsigned level) {
    if (exponent.is_equal(1)) return print(base, level, flip);
    if (exponent.is_equal(numeric(1, 2))) return latex_ ? "\\sqrt{" + print(base, 0, flip) + "}" : "sqrt(" + print(base, 0, flip) + ")";
    if (latex_) return "{" + print(base, kPower, flip) + "}^{" + print(exponent) + "}";
    const bool bracket = GiNaC::is_a<numeric>(exponent) && !GiNaC::ex_to<numeric>(exponent).is_nonneg_integer();
    return print(base, kPower, flip) + "^" + (bracket ? "(" + print(exponent) + ")" : print(exponent, kPower));
  }

  // A product without its sign: the coefficient's magnitude, then the factors in canonical
  // order; in LaTeX the negative powers as the denominator of a fraction.
  std::pair<bool, std::string> product(const numeric& c, const std::vector<CanonicalForm::Factor>& factors) {
    const bool negative = c.csgn() < 0;
    const numeric magnitude = negative ? -c : c;
    if (!latex_) {
      std::vector<std::string> parts;
      if (!magnitude.is_equal(1) || factors.empty()) parts.push_back(default_text(magnitude));
      for (const auto& f : factors) parts.push_back(factor(f, kProduct));
      return {negative, joined(parts, "*")};
    }
    std::vector<const CanonicalForm::Factor*> numerator, denominator;
    for (const auto& f : factors) (in_denominator(f) ? denominator : numerator).push_back(&f);
    const bool fraction = !denominator.empty() || (magnitude.is_rational() && !magnitude.is_integer());
    auto line = [&](const numeric& n, const std::vector<const CanonicalForm::Factor*>& fs, bool below) {
      std::vector<std::string> parts;
      if (!n.is_equal(1)) parts.push_back(latex_text(n));
      const unsigned level = fraction && parts.empty() && fs.size() == 1 ? 0 : kProduct;  // alone in a numerator or denominator
      for (const auto* f : fs) {
        if (below) parts.push_back(power(f->e.op(0), f->flip, -f->e.op(1), level));
        else parts.push_back(factor(*f, level));
      }
      return parts.empty() ? std::string("1") : joined(parts, " ");
    };
    if (!fraction) return {negative, line(magnitude, numerator, false)};
    if (!magnitude.is_rational()) {  // a float coefficient: not split into a fraction
      std::string top = latex_text(magnitude) + (numerator.empty() ? "" : " " + line(1, numerator, false));
      return {negative, "\\frac{" + top + "}{" + line(1, denominator, true) + "}"};
    }
    return {negative, "\\frac{" + line(magnitude.numer(), numerator, false) + "}{" + line(magnitude.denom(), denominator, true) + "}"};
  }

  std::string function(const ex& e) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    std::vector<std::string> args;
    for (size_t i = 0; i < e.nops(); ++i) args.push_back(print(e.op(i)));
    if (!latex_) return name + "(" + joined(args, ",") + ")";
    if (name == "abs" && args.size() == 1) return "\\left|" + args[0] + "\\right|";
    static const std::map<std::string, std::string> tex = {{"sin", "\\sin"},   {"cos", "\\cos"}, {"tan", "\\tan"},   {"exp", "\\exp"},
                                                           {"log", "\\ln"},    {"sinh", "\\sinh"}, {"cosh", "\\cosh"}, {"tanh", "\\tanh"}};
    auto it = tex.find(name);
    const std::string head = it != tex.end() ? it->second : "\\operatorname{" + name + "}";
    return head + "\\left(" + joined(args, ",") + "\\right)";
  }

  CanonicalForm form_;
  bool latex_;
};

}  // namespace

std::string canonical_text(const ex& e) { return Printer(false).print(e); }

std::string canonical_latex(const ex& e) { return Printer(true).print(e); }

}  // namespace eomc
