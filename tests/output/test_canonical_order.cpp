// The canonical order of what leaves the generator: printed and emitted expressions do not
// follow GiNaC's hash order (which moves with symbol serials and libginac's load address), the
// committed solvers of the shuttle and the tram are fresh, and every model in models/ prints and
// emits the same bytes however many symbols were made before it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "derive/pipeline.hpp"
#include "output/canonical_order.hpp"
#include "output/emit_cpp.hpp"
#include "output/emit_force_laws.hpp"
#include "output/print_equations.hpp"
#include "output/program_compiler.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;
using GiNaC::ex;
using GiNaC::symbol;

// Symbols made in the opposite order have other serials, hence another hash order in GiNaC.
struct Letters {
  symbol a{"a"}, b{"b"}, c{"c"}, d{"d"}, e{"e"}, f{"f"}, g{"g"}, h{"h"};
};
struct ReversedLetters {
  symbol h{"h"}, g{"g"}, f{"f"}, e{"e"}, d{"d"}, c{"c"}, b{"b"}, a{"a"};
};

template <class L>
ex polynomial(const L& s) {
  return s.h * s.a - 3 * s.g + pow(s.c - s.f, 2) * s.b + s.e / (s.d - s.a) - GiNaC::numeric(1, 2) * s.d * s.h + 7;
}

TEST(CanonicalOrder, SumsAndProductsPrintInKeyOrderWhateverTheSerials) {
  Letters l;
  ReversedLetters r;
  const ex x = polynomial(l), y = polynomial(r);
  EXPECT_EQ(eomc::canonical_text(x), eomc::canonical_text(y));
  EXPECT_EQ(eomc::canonical_latex(x), eomc::canonical_latex(y));
  EXPECT_EQ(eomc::canonical_text(l.h + l.g + l.f + l.e + l.d + l.c + l.b + l.a), "a+b+c+d+e+f+g+h");
  EXPECT_EQ(eomc::canonical_text(r.h * r.g * r.f * r.e * r.d * r.c * r.b * r.a), "a*b*c*d*e*f*g*h");
  // Terms by their key without the coefficient, the constant last; signs between them.
  EXPECT_EQ(eomc::canonical_text(7 - 3 * l.g + l.a * l.h), "a*h-3*g+7");
  EXPECT_EQ(eomc::canonical_text(-12 * l.e * pow(l.b, -3) + l.c), "-12*b^(-3)*e+c");
}

TEST(CanonicalOrder, SignOfASumFactorIsMovedOut) {
  Letters l;
  // (a-b)^3 and -(b-a)^3 are one expression in two forms; normal() picks either by hash order.
  const ex plus = pow(l.a - l.b, 3), minus = -pow(l.b - l.a, 3);
  EXPECT_TRUE((plus - minus).expand().is_zero());
  EXPECT_EQ(eomc::canonical_text(plus), "(a-b)^3");
  EXPECT_EQ(eomc::canonical_text(minus), "(a-b)^3");
  EXPECT_EQ(eomc::canonical_text(pow(l.b - l.a, 3)), "-(a-b)^3");
  EXPECT_EQ(eomc::canonical_text(pow(l.b - l.a, 2)), "(a-b)^2");
  EXPECT_EQ(eomc::canonical_text(pow(l.b - l.a, -1) * l.c), "-(a-b)^(-1)*c");
  // A quotient of sums: both signs out, whichever form GiNaC kept.
  const ex q1 = (l.b - l.a) / (l.d - l.c), q2 = (l.a - l.b) / (l.c - l.d);
  EXPECT_TRUE((q1 - q2).normal().is_zero());
  EXPECT_EQ(eomc::canonical_text(q1), eomc::canonical_text(q2));
  EXPECT_EQ(eomc::canonical_text(q1), "(a-b)*(c-d)^(-1)");
  EXPECT_EQ(eomc::canonical_latex(q1), "\\frac{a - b}{c - d}");
  // A sum on its own keeps its sign: it is the value, not a factor.
  EXPECT_EQ(eomc::canonical_text(l.b - l.a), "-a+b");
  // A sum factor in a product, and the terms of a sum that hold one.
  EXPECT_EQ(eomc::canonical_text((l.b - l.a) * l.c), "-(a-b)*c");
  EXPECT_EQ(eomc::canonical_text((l.b - l.a) * l.c + l.d), "-(a-b)*c+d");
  // One key for either form: the factors' order does not move with the sign GiNaC chose.
  eomc::CanonicalForm form;
  EXPECT_EQ(form.key(pow(l.a - l.b, 3)), form.key(-pow(l.b - l.a, 3)));
  EXPECT_EQ(form.key(pow(l.a - l.b, 3)), "^(+(*(-1,b),a),3)");
  EXPECT_EQ(form.key(l.b - l.a, true), form.key(l.a - l.b));
}

TEST(CanonicalOrder, LatexNotation) {
  Letters l;
  EXPECT_EQ(eomc::canonical_latex(-l.c), "- c");
  EXPECT_EQ(eomc::canonical_latex(12 * l.e * pow(l.b, -3)), "\\frac{12 e}{{b}^{3}}");
  EXPECT_EQ(eomc::canonical_latex(l.a / 2 - l.c), "\\frac{a}{2} - c");
  EXPECT_EQ(eomc::canonical_latex(sqrt(l.a + l.b)), "\\sqrt{a + b}");
  EXPECT_EQ(eomc::canonical_latex(pow(l.d - l.a, 2) * l.e), "{\\left(a - d\\right)}^{2} e");
}

TEST(CanonicalOrder, ProgramsAreTheSameForEitherSignAndSerials) {
  auto program_of = [](const ex& e, const std::vector<symbol>& vars) {
    eomc::ProgramSymbols ps;
    ps.allowed = "letters";
    for (const auto& v : vars) ps.variables[v] = static_cast<int>(ps.variables.size());
    std::string out;
    for (const auto& ins : eomc::compile_expression(e, ps, {"test", 0, 0}, "test").code) out += eomc::emitted_instruction(ins) + "\n";
    return out;
  };
  Letters l;
  ReversedLetters r;
  const std::vector<symbol> lv{l.a, l.b, l.c, l.d, l.e, l.f, l.g, l.h}, rv{r.a, r.b, r.c, r.d, r.e, r.f, r.g, r.h};
  EXPECT_EQ(program_of(polynomial(l), lv), program_of(polynomial(r), rv));
  EXPECT_EQ(program_of(pow(l.a - l.b, 3) * l.c, lv), program_of(-pow(l.b - l.a, 3) * l.c, lv));
  EXPECT_EQ(program_of((l.b - l.a) / (l.d - l.c), lv), program_of((l.a - l.b) / (l.c - l.d), lv));
}

TEST(CanonicalOrder, ProgramsKeepTheValue) {
  Letters l;
  const std::vector<symbol> vars{l.a, l.b, l.c, l.d, l.e, l.f, l.g, l.h};
  eomc::ProgramSymbols ps;
  ps.allowed = "letters";
  for (const auto& v : vars) ps.variables[v] = static_cast<int>(ps.variables.size());
  const double at[] = {0.3, -1.7, 2.9, 0.45, -3.1, 1.3, 0.77, -0.2};
  GiNaC::exmap values;
  for (size_t i = 0; i < vars.size(); ++i) values[vars[i]] = at[i];
  const std::vector<ex> cases = {polynomial(l), pow(l.b - l.a, 3) * l.c, (l.b - l.a) / (l.d - l.c), -pow(l.h - l.g, -3) * (l.f - 2 * l.e),
                                 sin(l.b - l.a) * pow(l.d - l.c, 2) - 4 * (l.e - l.h) * (l.a - l.g) + sqrt(l.c * l.c + 1)};
  for (const ex& e : cases) {
    const auto prog = eomc::compile_expression(e, ps, {"test", 0, 0}, "test");
    const double expected = GiNaC::ex_to<GiNaC::numeric>(e.subs(values).evalf()).to_double();
    EXPECT_NEAR(prog.evaluate(0.0, at), expected, 1e-12 * std::max(1.0, std::abs(expected))) << e;
  }
}

// The emitted solver of a model file as the build emits it (eomc emit MODEL, from the source
// directory, so the banner names models/<file>).
std::vector<eomc::EmittedFile> emit(const std::string& rel) {
  eomc::Derivation d = eomc::derive_model_file(source_path(rel));
  const std::string bytes = read_file(source_path(rel));
  return d.nonlinear ? eomc::emit_nonlinear_model(d, rel, bytes) : eomc::emit_model(d, rel, bytes);
}

void expect_fresh(const std::string& model) {
  const auto files = emit("models/" + model + ".toml");
  ASSERT_EQ(files.size(), 2u);
  for (const auto& f : files) {
    const std::string path = "generated/" + model + "/" + f.name;
    ASSERT_TRUE(std::filesystem::exists(source_path(path))) << path << " is not committed";
    EXPECT_TRUE(read_file(source_path(path)) == f.text)
        << path << " is stale: run build/generator/eomc emit models/" << model << ".toml -o generated/" << model;
  }
}

TEST(GeneratedCode, CommittedShuttleSolverIsFresh) { expect_fresh("shuttle"); }

TEST(GeneratedCode, CommittedTramSolverIsFresh) { expect_fresh("tram"); }

// Everything the generator writes for one model: the emitted files and the four printed forms.
std::vector<std::string> outputs_of(const std::string& rel) {
  std::vector<std::string> out;
  for (const auto& f : emit(rel)) out.push_back(f.name + "\n" + f.text);
  for (const char* format : {"appendix-c", "latex", "markdown", "json"}) {
    CliResult r = run({"print", source_path(rel), "--format", format});
    EXPECT_EQ(r.code, 0) << rel << " " << format << ": " << r.err;
    out.push_back(std::string(format) + "\n" + r.out);
  }
  return out;
}

TEST(CanonicalOrder, EveryModelGivesTheSameBytesAfterOtherSymbols) {
  // GiNaC's order of a model's terms follows the serial numbers of its symbols: symbols made
  // in between move them (and the hash order) for the second derivation.
  std::vector<std::string> models;
  for (const auto& entry : std::filesystem::directory_iterator(source_path("models")))
    if (entry.path().extension() == ".toml") models.push_back("models/" + entry.path().filename().string());
  std::sort(models.begin(), models.end());
  ASSERT_GE(models.size(), 4u);
  for (const auto& rel : models) {
    const auto first = outputs_of(rel);
    std::vector<symbol> filler;
    for (int i = 0; i < 1237; ++i) filler.emplace_back("filler");
    const auto second = outputs_of(rel);
    ASSERT_EQ(first.size(), second.size());
    for (size_t i = 0; i < first.size(); ++i)
      EXPECT_TRUE(first[i] == second[i]) << rel << ": " << first[i].substr(0, first[i].find('\n')) << " differs between two derivations";
  }
}

}  // namespace
