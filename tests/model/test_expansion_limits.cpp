// The expanded-size limit of one expression (docs/model-format.md, "Limits"): nested powers of
// sums and products multiply, so each power, product and sum is sized before GiNaC builds it
// and refused beyond max_expanded_terms terms or max_expanded_bits bits of a coefficient, at
// the culprit's operator; the expression fuzzer's out-of-memory input is one of them.
#include <algorithm>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "model/evaluate.hpp"
#include "model/expression_parser.hpp"
#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

// The fuzz target's names (tests/fuzz/fuzz_expression.cpp): parameters a, b, c, z and the
// motion symbol x.
struct FuzzNames {
  GiNaC::symbol a{"a"}, b{"b"}, c{"c"}, z{"z"}, x{"x"};
  GiNaC::exmap values{{a, 2}, {b, 0}, {c, -1}, {z, GiNaC::numeric(1, 3)}};
  GiNaC::ex parse(const eomc::ExprText& e) const {
    return eomc::parse_expression(e, "the expression", [&](const std::string& name, size_t) -> GiNaC::ex {
      for (const GiNaC::symbol& s : {a, b, c, z, x})
        if (s.get_name() == name) return s;
      throw eomc::ModelError(e.loc, "unknown symbol '" + name + "'");
    });
  }
};

// The diagnostic of parsing and evaluating `text` as the fuzz target does, or "" when it passes.
std::string diagnostic_of(const std::string& text) {
  FuzzNames n;
  eomc::ExprText e{text, {"fuzz.toml", 1, 1}};
  try {
    GiNaC::ex v = n.parse(e);
    eomc::evaluate_at(v, n.values, e, "the expression");
  } catch (const eomc::ModelError& m) {
    return m.diagnostic();
  }
  return "";
}

TEST(ExpansionLimits, TheFuzzersOutOfMemoryInputIsRefusedAtItsFirstPowerTooLarge) {
  // Before the limit GiNaC raised the numeric factors to 42 x 44 x 42 x ... and ran past 2 GiB.
  const std::string text = read_file(source_path("tests/fuzz/regressions/expression/oom_nested_powers"));
  ASSERT_GT(text.size(), 500u);
  EXPECT_EQ(diagnostic_of(text),
            "fuzz.toml:1:84: error: cannot parse the expression: '(a-b --3*(a^2 - (b - 5*c)^4)/c)^42': it would expand to about "
            "8.59e+07 terms; an expression may expand to at most 100000 (nested powers and products of sums multiply)");
}

TEST(ExpansionLimits, APowerOfASumIsSizedByItsMultinomialTerms) {
  // (a + b + c)^n has C(n + 2, 2) terms: 861 at n = 40, 501501 at n = 1000.
  EXPECT_EQ(diagnostic_of("(a + b + c)^40"), "");
  EXPECT_EQ(diagnostic_of("(a + b + c)^1000"),
            "fuzz.toml:1:12: error: cannot parse the expression '(a + b + c)^1000': '(a + b + c)^1000': it would expand to about "
            "5.02e+05 terms; an expression may expand to at most 100000 (nested powers and products of sums multiply)");
  // One term stays one term, whatever its power: only its coefficient grows.
  EXPECT_EQ(diagnostic_of("(a*b*x)^1000"), "");
  // A power of a power multiplies the sizes: (41 terms)^40.
  EXPECT_EQ(diagnostic_of("3*((a - 3*b/c)^40/12)^40"),
            "fuzz.toml:1:22: error: cannot parse the expression '3*((a - 3*b/c)^40/12)^40': '((a - 3*b/c)^40/12)^40': it would "
            "expand to about 1.08e+23 terms; an expression may expand to at most 100000 (nested powers and products of sums multiply)");
}

TEST(ExpansionLimits, AProductOfSumsIsSizedByTheProductOfTheirTerms) {
  // Factors of 4 terms: eight multiply out to 4^8 = 65536 terms, nine to 262144.
  std::string factor = "(a + b + c + x)";
  std::string nine = factor;
  for (int i = 1; i < 9; ++i) nine += "*" + factor;
  EXPECT_NE(diagnostic_of(nine).find("it would expand to about 2.62e+05 terms"), std::string::npos) << diagnostic_of(nine);
  std::string eight = factor;
  for (int i = 1; i < 8; ++i) eight += "*" + factor;
  EXPECT_EQ(diagnostic_of(eight), "");  // 65536 terms
  // The ninth factor's '*' is the culprit.
  EXPECT_EQ(diagnostic_of(nine).rfind(fmt::format("fuzz.toml:1:{}: error: ", eight.size() + 1), 0), 0u) << diagnostic_of(nine);
}

TEST(ExpansionLimits, CoefficientsBeyondTheBitLimitAreRefused) {
  // 3^(40 x 40 x 40) has 101,438 bits.
  EXPECT_EQ(diagnostic_of("(((3*x)^40)^40)^40"),
            "fuzz.toml:1:16: error: cannot parse the expression '(((3*x)^40)^40)^40': '(((3*x)^40)^40)^40': it would expand to "
            "coefficients of about 1.01e+05 bits; at most 65536 are allowed (nested powers and products of sums multiply)");
  EXPECT_EQ(diagnostic_of("((3*x)^40)^40"), "");  // 2536 bits
  // A parameter's value may have more bits than the parser could know: (2^3000 x + 1)^30.
  EXPECT_EQ(diagnostic_of("(a*x + 1)^30"), "");  // a = 2 in the fuzz target's values
  FuzzNames n;
  eomc::ExprText e{"(a*x + 1)^30", {"m.toml", 7, 9}};
  GiNaC::ex v = n.parse(e);
  GiNaC::exmap big{{n.a, GiNaC::pow(GiNaC::numeric(2), 3000)}};
  try {
    eomc::evaluate_at(v, big, e, "the expression");
    ADD_FAILURE() << "evaluated";
  } catch (const eomc::ModelError& m) {
    EXPECT_EQ(m.diagnostic().rfind("m.toml:7:9: error: the expression = '(a*x + 1)^30' cannot be evaluated at the parameter values: '", 0), 0u)
        << m.diagnostic();
    EXPECT_NE(m.diagnostic().find("is too large there: it would expand to coefficients of about 9.01e+04 bits; at most 65536 are allowed"),
              std::string::npos)
        << m.diagnostic();
  }
}

TEST(ExpansionLimits, InAModelTheLimitIsLocatedInsideTheItemsString) {
  std::string text = read_file(data_path("models/quarter_car.toml"));
  const std::string stiffness = "kt*((ks - 3*ms/mu)^40/12)^40";
  size_t at = text.find("stiffness = \"kt\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("stiffness = \"kt\"").size(), "stiffness = \"" + stiffness + "\"");
  auto dir = scratch_dir("expansion-limit-model");
  std::string model = write_file(dir / "m.toml", text);
  CliResult r = run({"print", model});
  EXPECT_EQ(r.code, eomc::exit_model_error) << r.err;
  EXPECT_EQ(r.out, "");
  size_t pos = text.find(stiffness);
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  int column = static_cast<int>(pos - text.rfind('\n', pos)) + static_cast<int>(stiffness.rfind('^'));
  EXPECT_EQ(r.err, fmt::format("{}:{}:{}: error: cannot parse element 'tyre' stiffness '{}': '((ks - 3*ms/mu)^40/12)^40': it would "
                               "expand to about 1.08e+23 terms; an expression may expand to at most 100000 (nested powers and "
                               "products of sums multiply)\n",
                               model, line, column, stiffness));
}

}  // namespace

namespace {

TEST(ExpansionLimits, ADerivedParameterCountsAsItsDefinition) {
  // d1 is a sum of 41 terms once expanded; d2 uses it as that, not as one symbol: the routes'
  // check writes derived parameters out and expands (check/route_check.cpp).
  std::string text = read_file(data_path("models/quarter_car.toml"));
  size_t at = text.find("[coordinates]");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "[derived]\nd1 = \"(ks + kt)^40\"\nd2 = \"(d1 + ms)^40\"\n\n");
  auto dir = scratch_dir("expansion-limit-derived");
  std::string model = write_file(dir / "m.toml", text);
  CliResult r = run({"print", model});
  EXPECT_EQ(r.code, eomc::exit_model_error) << r.err;
  size_t pos = text.find("(d1 + ms)^40");
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  int column = static_cast<int>(pos - text.rfind('\n', pos)) + 9;  // the '^'
  EXPECT_EQ(r.err.rfind(fmt::format("{}:{}:{}: error: cannot parse derived parameter 'd2' '(d1 + ms)^40': '(d1 + ms)^40': it would expand "
                                    "to about ",
                                    model, line, column),
                        0),
            0u)
      << r.err;
  // Alone, each is within the limit.
  std::string one = read_file(data_path("models/quarter_car.toml"));
  one.insert(one.find("[coordinates]"), "[derived]\nd1 = \"(ks + kt)^40\"\nd2 = \"(ms + mu)^40\"\n\n");
  CliResult ok = run({"print", write_file(dir / "ok.toml", one)});
  EXPECT_EQ(ok.code, 0) << ok.err;
}

}  // namespace
