// The canonical order of expressions in everything that leaves the generator. GiNaC keeps the
// terms of a sum and the factors of a product sorted by hash values, and its hashes mix in the
// symbols' serial numbers and the address of each class's type-name string (libginac's load
// address, which ASLR moves in every process). Its evaluation also turns every sum that is a
// factor or an integer power's base "unit normal" by the first term in that hash order, so one
// process holds (a-b)^3 where another holds -(b-a)^3. What is printed or emitted never follows
// that order, and never builds GiNaC expressions to fix it (GiNaC would normalize them again):
// it reads every expression through its canonical form here, where operands are sorted by keys
// of their own (text over symbol names and numbers, never serials or hashes) and every sum that
// is a factor or an integer power's base is read with the sign that makes its leading term
// positive, the sign moved into the product's coefficient.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <ginac/ginac.h>

namespace eomc {

class CanonicalForm {
 public:
  // A factor of a canonical product: a sum, or an integer power of a sum, read negated (the
  // sum's terms with the opposite signs) when `flip` is set; anything else as it is.
  struct Factor {
    GiNaC::ex e;
    bool flip = false;
  };
  // Coefficient times factors (sorted by key), the canonical reading of any expression but a
  // number or a sum: x*(b-a)^3 is -1 * x * (a-b)^3, (b-a)^-1 is -1 * (a-b)^-1, x is 1 * x.
  struct Product {
    GiNaC::numeric coefficient = 1;
    std::vector<Factor> factors;
  };

  // The key of `e` (of -e when `negate`): a text that depends only on the structure, the
  // symbols' names and the numbers. A symbol is its name, a number its text, a sum
  // "+(keys of its terms, sorted)", a product "*(keys of its coefficient and factors, sorted)",
  // a power "^(base,exponent)", a function "name(arguments)"; equal for the forms GiNaC may
  // choose in different processes ((a-b)^3 and -(b-a)^3 have one key). Memoized (the maps are
  // lookups, never iterated).
  const std::string& key(const GiNaC::ex& e, bool negate = false);
  const std::string& factor_key(const Factor& f);

  // The canonical reading of a product, a power, a function or a symbol.
  const Product& product(const GiNaC::ex& e);

  // A sum's terms in order: by the key of each term without its coefficient, the constant last.
  const std::vector<GiNaC::ex>& terms(const GiNaC::ex& sum);
  // A term's key without its coefficient ("b" for -3*b, "1" for a number), and its coefficient.
  const std::string& key_without_coefficient(const GiNaC::ex& term);
  GiNaC::numeric coefficient(const GiNaC::ex& term);
  // The first of terms(sum) has a negative coefficient: the sum is read negated as a factor.
  bool leads_negative(const GiNaC::ex& sum);

 private:
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> keys_[2], rest_keys_;
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> factor_keys_[2];
  std::map<GiNaC::ex, Product, GiNaC::ex_is_less> products_;
  std::map<GiNaC::ex, std::vector<GiNaC::ex>, GiNaC::ex_is_less> terms_;
  std::map<GiNaC::ex, bool, GiNaC::ex_is_less> leads_negative_;
};

// `e` printed in its canonical form: plain text in GiNaC's default notation
// ("-12*EI*L53^(-3)+K33", "(a-b)^3"), and LaTeX.
std::string canonical_text(const GiNaC::ex& e);
std::string canonical_latex(const GiNaC::ex& e);

}  // namespace eomc
