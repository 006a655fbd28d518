// Model expressions to GiNaC: a recursive-descent parser with exact numbers, located errors and stated limits.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include <ginac/ginac.h>

#include "model/model_ir.hpp"

namespace eomc {

// Limits on one expression (docs/model-format.md, "Limits"), checked before any recursion.
inline constexpr size_t max_expression_length = 10000;  // characters
inline constexpr int max_expression_depth = 100;        // nested parentheses, signs and calls
inline constexpr long max_decimal_exponent = 400;       // |e| in "1.5e-3"
inline constexpr size_t max_exact_bits = 65536;         // size of an exact power of numbers
inline constexpr long max_exponent = 1000;              // |n| in x^n for a number n (GiNaC expands (2 x)^n into 2^n x^n)
inline constexpr double max_expanded_terms = 100000;     // terms of the expression fully expanded
inline constexpr double max_expanded_bits = 65536;       // bits of its largest coefficient then

// The symbol (or other expression) a name stands for; `offset` is its position in the text.
// Throws ModelError for a name that is not allowed there.
using NameResolver = std::function<GiNaC::ex(const std::string& name, size_t offset)>;

// Parses `e.text` (numbers become exact rationals: "1.83" is 183/100). Syntax errors, unknown
// functions and exceeded limits throw ModelError at the culprit's column, naming `what`.
// Grammar: sums and differences of products and quotients of signed powers; a power is
// primary^primary (chained powers need parentheses); primaries are numbers, names, Pi,
// (expression) and calls of sin cos tan exp log sqrt pow abs sinh cosh tanh asin acos atan
// besselI0 besselI1.
GiNaC::ex parse_expression(const ExprText& e, const std::string& what, const NameResolver& resolve);

struct ExpandedSize;
// The expanded size of what a resolved name stands for (a derived parameter is one symbol in
// the expression, but its definition where the derivation writes it out); empty: expanded_size.
using NameSize = std::function<ExpandedSize(const GiNaC::ex& resolved)>;
// Same, sizing names by `name_size`, and giving the expression's own size in `size` (when not null).
GiNaC::ex parse_expression(const ExprText& e, const std::string& what, const NameResolver& resolve, const NameSize& name_size,
                           ExpandedSize* size);

// Why GiNaC would refuse to build `function(arg)` or base^exponent (it throws, and a throw from
// its constructors leaks the half-built object: eomc checks first): "log(0)", "tan at a pole",
// "0^0", "0 raised to a negative power"; empty when defined.
std::string undefined_call(const std::string& function, const GiNaC::ex& arg);
std::string undefined_power(const GiNaC::ex& base, const GiNaC::ex& exponent);

// Whether base^exponent of two numbers is small enough to compute exactly (max_exact_bits).
bool exact_power_fits(const GiNaC::numeric& base, const GiNaC::numeric& exponent);

// An upper estimate of an expression's size once fully expanded: its number of terms and the
// bits of its largest coefficient (numerator and denominator). Each power below the exponent
// limit is harmless alone, but nested powers multiply: GiNaC itself raises the numeric factor
// of a product to a power as it builds it (((b - 3 x/c)^42 / 12)^44 holds 3^(42 x 44)), and
// the derivation expands every item, where a power of a sum is a sum of multinomial terms.
// The parser and the evaluation check these estimates before GiNaC builds the power, product
// or sum (expansion_beyond_limits): the size of x^n from that of x and n, of a sum and of a
// product from their operands', of a numeric leaf from its exact value.
struct ExpandedSize {
  double terms = 1;  // how many terms: a sum's add, a product's multiply, a power of a sum is multinomial
  double bits = 0;   // log2 of the largest |numerator| x denominator among the coefficients
};
ExpandedSize expanded_size(const GiNaC::ex& e);  // by a walk over e (GiNaC's own tree)
ExpandedSize number_size(const GiNaC::numeric& n);
ExpandedSize sum_size(const ExpandedSize& a, const ExpandedSize& b);
ExpandedSize product_size(const ExpandedSize& a, const ExpandedSize& b);
ExpandedSize power_size(const ExpandedSize& base, const GiNaC::ex& exponent);
// Why an expression of size `s` is refused ("it would expand to about 3.2e+07 terms; an
// expression may expand to at most 100000"), or empty when it is within both limits.
std::string expansion_beyond_limits(const ExpandedSize& s);

}  // namespace eomc
