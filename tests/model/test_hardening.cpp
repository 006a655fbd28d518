// No input crashes eomc: each case of issue 12 gives its exact one-line diagnostic and exit code
// and writes nothing; the sanity warnings; the damped modes' noise floor; fuzz regressions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "check/sanity_checks.hpp"
#include "derive/pipeline.hpp"
#include "eomc/lti_exponential.hpp"
#include "eomc/modal_analysis.hpp"
#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

std::string quarter_car() { return read_file(data_path("models/quarter_car.toml")); }

std::string replaced(std::string text, const std::string& what, const std::string& with) {
  size_t pos = text.find(what);
  EXPECT_NE(pos, std::string::npos) << what;
  if (pos != std::string::npos) text.replace(pos, what.size(), with);
  return text;
}

// The quarter car with a [derived] table before [coordinates].
std::string with_derived(const std::string& lines) { return replaced(quarter_car(), "[coordinates]", "[derived]\n" + lines + "\n[coordinates]"); }

struct Refusal {
  std::string model, text;
};

// Writes `text` as a model, runs `print -o`, expects exactly `line` (with the model's path in
// front) on stderr, `code`, and no output file.
void expect_refused(const std::string& name, const std::string& text, const std::string& line, int code = eomc::exit_model_error) {
  auto dir = scratch_dir("harden-" + name);
  std::string model = write_file(dir / "m.toml", text);
  std::string output = (dir / "out.txt").string();
  CliResult r = run({"print", model, "-o", output});
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, model + ":" + line + "\n");
  EXPECT_FALSE(std::filesystem::exists(output));
  EXPECT_FALSE(std::filesystem::exists(output + ".eomc-tmp"));
}

// --- evaluation at the parameter values ---------------------------------------------------

TEST(Hardening, DerivedParameterDividingByZeroNamesItsExpressionAndTheZero) {
  std::string text = with_derived("z0 = \"ks/(ms-250)\"");
  expect_refused("div0", text,
                 line_col(text, "ks/(ms-250)") +
                     ": error: derived parameter 'z0' = 'ks/(ms-250)' cannot be evaluated at the parameter values: division by zero "
                     "('-250+ms' is 0)");
}

TEST(Hardening, LogAndSquareRootOfANegativeNumberAndABesselOverflowAreNamed) {
  std::string a = with_derived("z0 = \"log(ms-300)\"");
  expect_refused("log", a,
                 line_col(a, "log(") +
                     ": error: derived parameter 'z0' = 'log(ms-300)' cannot be evaluated at the parameter values: log of a number that "
                     "is not positive ('-300+ms' is -50)");
  std::string b = with_derived("z0 = \"sqrt(ms-300)\"");
  expect_refused("sqrt", b,
                 line_col(b, "sqrt(") +
                     ": error: derived parameter 'z0' = 'sqrt(ms-300)' cannot be evaluated at the parameter values: square root of a "
                     "negative number ('-300+ms' is -50)");
  // I0(2500) ~ e^2500 / sqrt(2 pi 2500) is far beyond the largest double (~1.8e308 = e^709.8).
  std::string c = with_derived("z0 = \"besselI0(ms*10)\"");
  expect_refused("bessel", c,
                 line_col(c, "besselI0(") +
                     ": error: derived parameter 'z0' = 'besselI0(ms*10)' cannot be evaluated at the parameter values: besselI0 "
                     "overflows a double there ('10*ms' is 2500)");
}

TEST(Hardening, ElementStiffnessDividingByZeroNamesTheElement) {
  std::string text = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"kt/(ms-250)\"");
  expect_refused("element-div0", text,
                 line_col(text, "kt/(ms") +
                     ": error: element 'tyre' stiffness = 'kt/(ms-250)' cannot be evaluated at the parameter values: division by zero "
                     "('-250+ms' is 0)");
}

TEST(Hardening, ACaseOverrideThatMakesADivisionByZeroIsNamedToo) {
  std::string text = with_derived("z0 = \"ks/(ms-300)\"");
  auto dir = scratch_dir("harden-set");
  std::string model = write_file(dir / "m.toml", text);
  CliResult r = run({"print", model, "--set", "ms=300"});
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_EQ(r.err, model + ":" + line_col(text, "ks/(ms-300)") +
                       ": error: derived parameter 'z0' = 'ks/(ms-300)' cannot be evaluated at the parameter values: division by zero "
                       "('-300+ms' is 0)\n");
}

// --- limits ---------------------------------------------------------------------------------

TEST(Hardening, TwentyThousandParenthesesAreRefusedByTheLengthLimit) {
  std::string deep = std::string(20000, '(') + "kt" + std::string(20000, ')');
  std::string text = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"" + deep + "\"");
  expect_refused("deep", text,
                 line_col(text, deep.substr(0, 10)) +
                     ": error: element 'tyre' stiffness is 40002 characters long; an expression may have at most 10000");
}

TEST(Hardening, NestingBeyondTheLimitIsRefusedAtTheFirstLevelTooMany) {
  std::string deep = std::string(150, '(') + "kt" + std::string(150, ')');
  std::string text = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"" + deep + "\"");
  expect_refused("nested", text,
                 line_col(text, deep.substr(0, 10), 100) +
                     ": error: element 'tyre' stiffness is nested more than 100 levels deep (parentheses, signs and calls)");
  // 100 levels are fine.
  std::string ok = std::string(100, '(') + "kt" + std::string(100, ')');
  auto dir = scratch_dir("harden-nested-ok");
  CliResult r = run({"print", write_file(dir / "m.toml", replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"" + ok + "\""))});
  EXPECT_EQ(r.code, 0) << r.err;
  // So are signs: 150 unary minus signs.
  std::string signs = std::string(150, '-') + "kt";
  std::string s = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"" + signs + "\"");
  expect_refused("signs", s,
                 line_col(s, signs.substr(0, 10), 100) +
                     ": error: element 'tyre' stiffness is nested more than 100 levels deep (parentheses, signs and calls)");
}

TEST(Hardening, NumbersAndPowersTooLargeToComputeExactlyAreRefused) {
  std::string a = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"kt*1e999999\"");
  expect_refused("exponent", a,
                 line_col(a, "1e999999") +
                     ": error: number '1e999999' in element 'tyre' stiffness is out of range (a decimal exponent may be at most 400)");
  // 10^1000 has 3322 bits, its 100th power 332,193.
  std::string b = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"kt*(10^1000)^100\"");
  expect_refused("power", b,
                 line_col(b, ")^100", 1) + ": error: cannot parse element 'tyre' stiffness 'kt*(10^1000)^100': '(10^1000)^100' is too "
                                        "large to compute exactly (more than 65536 bits)");
  // Fuzz regression: GiNaC expands (-2 c)^-1e25 into (-2)^-1e25 c^-1e25 while parsing (it hung).
  std::string c = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"(-2*kt)^ -1e25\"");
  expect_refused("exponent-limit", c,
                 line_col(c, "-1e25") + ": error: cannot parse element 'tyre' stiffness '(-2*kt)^ -1e25': the exponent '-1e25' is beyond ±1000");
  // A power of parameters is kept symbolic; at the values, 16000^(160000/32) has 70,000 bits.
  std::string d = with_derived("big = \"ks^(kt/32)\"");
  expect_refused("power-value", d,
                 line_col(d, "ks^(kt") +
                     ": error: derived parameter 'big' = 'ks^(kt/32)' cannot be evaluated at the parameter values: "
                     "'ks^(1/32*kt)' is too large to compute exactly (16000 raised to 5000)");
}

TEST(Hardening, MoreCoordinatesThanTheLimitAreRefusedAtTheFirstOneTooMany) {
  std::string coords;
  for (int i = 0; i < 1001; ++i) coords += fmt::format("c{} = \"extra\"\n", i);
  std::string text = replaced(quarter_car(), "zu = \"unsprung", coords + "zu = \"unsprung");
  // In order zs, c0 ... c1000, zu: the 1001st is c999.
  expect_refused("coordinates", text, line_col(text, "c999 =") + ": error: the model has 1003 coordinates; at most 1000 are supported");
}

TEST(Hardening, DeeplyDottedKeysAreRefusedBeforeTomlRecursesOnThem) {
  // 1.5 million parts crashed toml++ (stack overflow); 65 are refused at the first dot.
  std::string key;
  for (int i = 0; i < 65; ++i) key += i ? ".a" : "a";
  std::string text = quarter_car() + "\n" + key + " = 1\n";
  expect_refused("dotted", text, line_col(text, key, 1) + ": error: a dotted key of more than 64 parts");
  // Dots inside strings, comments and numbers do not count.
  std::string fine = quarter_car() + "# " + std::string(100, '.') + "\n";
  auto dir = scratch_dir("harden-dotted-ok");
  EXPECT_EQ(run({"print", write_file(dir / "m.toml", fine)}).code, 0);
}

// --- locations ------------------------------------------------------------------------------

TEST(Hardening, AnEmptyModelFileIsReportedAtItsFirstLine) {
  expect_refused("empty", "", "1:1: error: missing [model] table");
}

TEST(Hardening, ParseErrorsPointAtTheCulpritInsideTheString) {
  auto with_stiffness = [&](const std::string& e) { return replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"" + e + "\""); };
  std::string a = with_stiffness("kt*");
  expect_refused("trailing", a, line_col(a, "kt*", 3) + ": error: cannot parse element 'tyre' stiffness 'kt*': expected a number, a name or '(' at the end");
  std::string b = with_stiffness("kt kt");
  expect_refused("missing-op", b, line_col(b, "kt kt", 3) + ": error: cannot parse element 'tyre' stiffness 'kt kt': expected an operator or the end at 'kt'");
  std::string c = with_stiffness("2*(kt+1");
  expect_refused("open", c, line_col(c, "2*(kt", 2) + ": error: cannot parse element 'tyre' stiffness '2*(kt+1': '(' without a matching ')'");
  std::string d = with_stiffness("kt)");
  expect_refused("close", d, line_col(d, "kt)", 2) + ": error: cannot parse element 'tyre' stiffness 'kt)': ')' without a matching '('");
  std::string e = with_stiffness("kt^2^3");
  expect_refused("chained", e, line_col(e, "kt^2^3", 4) + ": error: cannot parse element 'tyre' stiffness 'kt^2^3': chained powers: write a^(b^c) or (a^b)^c");
  std::string f = with_stiffness("kt*sin");
  expect_refused("function", f, line_col(f, "kt*sin", 3) + ": error: cannot parse element 'tyre' stiffness 'kt*sin': 'sin' is a function: write sin(...)");
  std::string g = with_stiffness("pow(kt)");
  expect_refused("arity", g, line_col(g, "pow(kt)") + ": error: cannot parse element 'tyre' stiffness 'pow(kt)': 'pow' takes 2 argument(s), not 1");
  std::string h = with_stiffness("kt/0");
  expect_refused("literal-div0", h, line_col(h, "kt/0", 3) + ": error: cannot parse element 'tyre' stiffness 'kt/0': division by zero ('0' is 0)");
  std::string i = with_stiffness("kt*log(0)");
  expect_refused("log0", i, line_col(i, "log(0)") + ": error: cannot parse element 'tyre' stiffness 'kt*log(0)': log(0) is undefined");
}

TEST(Hardening, AScenarioStepOfZeroIsReportedAtItsStepKey) {
  auto dir = scratch_dir("harden-step");
  std::string scenario_text = "[scenario]\nduration = 1.0\nstep = 0\n";
  std::string scenario = write_file(dir / "s.toml", scenario_text);
  CliResult r = run({"simulate", data_path("models/quarter_car.toml"), scenario, "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_EQ(r.err, scenario + ":3:1: error: step must be positive and not longer than the duration\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // A case's own step too.
  std::string case_text = "[scenario]\nduration = 1.0\n\n[[cases]]\nname = \"a\"\nstep = -0.5\n";
  std::string scenario2 = write_file(dir / "s2.toml", case_text);
  CliResult r2 = run({"simulate", data_path("models/quarter_car.toml"), scenario2, "-o", (dir / "out").string()});
  EXPECT_EQ(r2.code, eomc::exit_model_error);
  EXPECT_EQ(r2.err, scenario2 + ":6:1: error: case 'a': step must be positive and not longer than the duration\n");
  // An empty scenario file: the whole-file convention of the model loader.
  std::string empty = write_file(dir / "empty.toml", "");
  CliResult r3 = run({"simulate", data_path("models/quarter_car.toml"), empty, "-o", (dir / "out").string()});
  EXPECT_EQ(r3.err, empty + ":1:1: error: missing [scenario] table\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Hardening, ScenarioInputExpressionsUseTheModelParserWithColumns) {
  auto dir = scratch_dir("harden-input");
  std::string text = "[scenario]\nduration = 0.1\nstep = 0.01\n\n[inputs]\nzr = \"0.01*sin(3*t\"\n";
  std::string scenario = write_file(dir / "s.toml", text);
  CliResult r = run({"simulate", data_path("models/quarter_car.toml"), scenario, "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_EQ(r.err, scenario + ":6:15: error: cannot parse input 'zr' '0.01*sin(3*t': '(' without a matching ')'\n");
  std::string text2 = "[scenario]\nduration = 0.1\nstep = 0.01\n\n[inputs]\nzr = \"0.01*sin(w*t)\"\n";
  std::string scenario2 = write_file(dir / "s2.toml", text2);
  CliResult r2 = run({"simulate", data_path("models/quarter_car.toml"), scenario2, "-o", (dir / "out").string()});
  EXPECT_EQ(r2.err, scenario2 + ":6:16: error: unknown symbol 'w' in input 'zr': an input may use t and the model's parameters\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// --- print --forces --format json -------------------------------------------------------------

TEST(Hardening, ForcesAsJsonNameEveryRowAndColumn) {
  CliResult r = run({"print", data_path("models/quarter_car.toml"), "--forces", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model"], "quarter_car");
  const auto& f = j["forces"];
  std::vector<std::string> cols = f["columns"];
  EXPECT_EQ(cols, (std::vector<std::string>{"zs", "zu", "zs_dot", "zu_dot", "zr", "zr_dot"}));
  std::vector<std::string> rows = f["rows"];
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[0], "suspension");
  EXPECT_EQ(rows[1], "tyre");
  // Spring forces by Hooke's law on the elongation (second end minus first, model file):
  // suspension -ks (zs - zu) - cs (zs' - zu'), tyre -kt (zu - zr); ks 16000, cs 1000, kt 160000.
  std::vector<double> suspension = f["values"][0], tyre = f["values"][1];
  EXPECT_EQ(suspension, (std::vector<double>{-16000, 16000, -1000, 1000, 0, 0}));
  EXPECT_EQ(tyre, (std::vector<double>{0, -160000, 0, 0, 160000, 0}));
  // The guides carry nothing in this model.
  for (size_t i = 2; i < rows.size(); ++i)
    for (double v : f["values"][i]) EXPECT_EQ(v, 0.0) << rows[i];
  CliResult bad = run({"print", data_path("models/quarter_car.toml"), "--forces", "--format", "latex"});
  EXPECT_EQ(bad.code, eomc::exit_usage);
  EXPECT_EQ(bad.out, "");
  EXPECT_EQ(bad.err, "--format: error: --forces prints the listing (appendix-c) or json, not latex\n");
}

// --- sanity checks --------------------------------------------------------------------------

TEST(Hardening, ANegativeSpringRateIsAWarningUnlessTheElementStatesWhy) {
  std::string text = replaced(quarter_car(), "kt = 160000.0", "kt = -160000.0");
  auto dir = scratch_dir("harden-negative");
  std::string model = write_file(dir / "m.toml", text);
  CliResult r = run({"check", model});
  EXPECT_EQ(r.code, 0) << r.err;
  // K v = w^2 M v with M = diag(ms, mu), K = [[ks, -ks], [-ks, ks + kt]]: det(K - w^2 M) = 0 is
  // ms mu w^4 - (ks mu + (ks + kt) ms) w^2 + ks kt = 0; with kt < 0 one root is negative.
  const double ms = 250, mu = 40, ks = 16000, kt = -160000;
  const double b = ks * mu + (ks + kt) * ms, disc = std::sqrt(b * b - 4 * ms * mu * ks * kt);
  const double w2 = (b - disc) / (2 * ms * mu);
  // Its shape from the first row: (ks - ms w^2) zs = ks zu.
  double zs = ks, zu = ks - ms * w2, norm = std::hypot(zs, zu);
  std::string expected =
      model + ":" + line_col(text, "\"kt\"", 1) +
      ": warning: element 'tyre' stiffness 'kt' is -160000 at the parameter values: a negative spring rate; if intended, state why with "
      "negative = \"...\" in the element\n" +
      model + fmt::format(": warning: K is indefinite at the parameter values: a mode with w^2 = {:.6g} 1/s^2 grows without bound "
                          "(statically unstable), largest coordinates zu {:+.3f}, zs {:+.3f}\n",
                          w2, zu / norm, zs / norm);
  EXPECT_EQ(r.err, expected);
  // With a reason, only the instability remains.
  std::string stated = replaced(text, "name = \"tyre\"\n", "name = \"tyre\"\nnegative = \"a test of the warning\"\n");
  CliResult s = run({"check", write_file(dir / "stated.toml", stated)});
  EXPECT_EQ(s.code, 0);
  EXPECT_EQ(s.err.find("negative spring rate"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("K is indefinite"), std::string::npos) << s.err;
  // An empty reason is not a reason.
  std::string empty = replaced(text, "name = \"tyre\"\n", "name = \"tyre\"\nnegative = \" \"\n");
  expect_refused("negative-empty", empty, line_col(empty, "\" \"") + ": error: element 'tyre': 'negative' must state the reason");
}

TEST(Hardening, AMechanismIsNamedByItsCoordinates) {
  // Two bars hinged together, bar a held at its free end in X and Z, bar b in Z only: folding at
  // the hinge with the ends fixed is free. Bar a turns about its end by th_a (its centre, L/2 from
  // the end, moves z_a = -L/2 th_a), the hinge by -L th_a, and bar b turns about its end by
  // th_b = -th_a: (z_a, th_a, th_b) ~ (-1/2, 1, -1), unit length (-1/3, 2/3, -2/3).
  CliResult r = run({"check", data_path("models/hinged_bars.toml")});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, data_path("models/hinged_bars.toml") +
                       ": warning: mechanism: 1 zero mode(s) that no element holds, beyond the 0 rigid-body motion(s) the supports leave "
                       "free and the 0 stiffness-free coordinate(s): [th_a +0.667, th_b -0.667, z_a -0.333]\n");
}

TEST(Hardening, SeedAndSmallModelsRaiseNoFalseAlarms) {
  for (const char* m : {"models/tractor.toml", "models/shuttle.toml", "models/tram.toml"}) {
    eomc::Derivation d = eomc::derive_model_file(std::string(EOMC_SOURCE_DIR) + "/" + m);
    EXPECT_TRUE(eomc::sanity_checks(d).empty()) << m << ": " << eomc::sanity_checks(d).front().diagnostic();
  }
  for (const char* m : {"quarter_car.toml", "two_masses_free.toml", "bar_on_two_springs.toml", "cantilever_tip_mass.toml",
                        "series_springs.toml", "shear_beam_tip_mass.toml", "two_masses_on_a_section.toml"}) {
    eomc::Derivation d = eomc::derive_model_file(data_path(std::string("models/") + m));
    EXPECT_TRUE(eomc::sanity_checks(d).empty()) << m << ": " << eomc::sanity_checks(d).front().diagnostic();
  }
}

// --- modes: the noise floor -------------------------------------------------------------------

TEST(Hardening, RigidBodyModesOfAnUndampedModelShowNoDampingRatio) {
  // Two free masses (2 and 3 kg) on a 600 N/m spring, undamped: lambda = 0 (rigid) and
  // +-i sqrt(k (m1 + m2) / (m1 m2)) = +-i sqrt(500) = 22.3607i, zeta 0.
  CliResult r = run({"modes", data_path("models/two_masses_free.toml"), "--set", "c=0"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\n   1        0 (zero)               0             0             0         -\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n   2               0         22.3607        3.5588        3.5588    0.0000\n"), std::string::npos) << r.out;
  Eigen::MatrixXd M = Eigen::Vector2d(2, 3).asDiagonal(), K(2, 2), C = Eigen::MatrixXd::Zero(2, 2);
  K << 600, -600, -600, 600;
  eomc::rt::ModalResult m = eomc::rt::modal_analysis(M, C, K);
  int zero = 0;
  for (const auto& d : m.damped) {
    zero += d.zero_mode;
    EXPECT_EQ(d.damping_ratio, 0.0);
    EXPECT_EQ(d.eigenvalue.real(), 0.0);
    if (!d.zero_mode) {
      EXPECT_NEAR(d.eigenvalue.imag(), std::sqrt(500.0), 1e-12 * std::sqrt(500.0));
    }
  }
  EXPECT_GE(zero, 1);
}

// --- numerical faults ------------------------------------------------------------------------

TEST(Hardening, TheExponentialMethodKeepsItsAccuracyWhenTheNormOfAhIsLarge) {
  // x'' = -w^2 x, w = 1e4 rad/s, x(0) = 1: x = cos(w t), x' = -w sin(w t). With h = 0.01 s the
  // norm of A h is w^2 h = 1e6; after 100 steps Eigen's Pade exponential alone was 4.0e-6 off,
  // with balancing 3.6e-13 (measured with this test's setup; the bound leaves a factor 30).
  const double w = 1e4, h = 0.01;
  Eigen::MatrixXd A(2, 2), B = Eigen::MatrixXd::Zero(2, 1);
  A << 0, 1, -w * w, 0;
  eomc::rt::LtiExponential lti(A, B, 3);
  Eigen::VectorXd x(2);
  x << 1, 0;
  double t = 0;
  for (int k = 0; k < 100; ++k) lti.step([](double, Eigen::VectorXd& u) { u.setZero(); }, t, x, h);
  const double T = 100 * h;
  EXPECT_LT(std::hypot(x[0] - std::cos(w * T), x[1] / w + std::sin(w * T)), 1e-11);
}

// --- fuzz regressions (tests/fuzz/corpus/regressions) -----------------------------------------

TEST(Hardening, FuzzRegressionANumberWithoutMantissaDigits) {
  // ".e5" once reached exact_rational, which aborted ("no digits").
  std::string text = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"kt*.e5\"");
  expect_refused("dot-e5", text, line_col(text, ".e5") + ": error: malformed number '.e5' in element 'tyre' stiffness");
}

TEST(Hardening, FuzzRegressionZeroToTheZeroIsRefusedBeforeGiNaCThrows) {
  // "-0^0" (tests/fuzz/corpus/expression/regression-zero-to-zero.txt): GiNaC's pow(0, 0) throws
  // from its constructor and leaks the half-built power; eomc refuses it first.
  std::string text = replaced(quarter_car(), "stiffness = \"kt\"", "stiffness = \"kt*-0^0\"");
  expect_refused("zero-zero", text, line_col(text, "0^0") + ": error: cannot parse element 'tyre' stiffness 'kt*-0^0': 0^0 is undefined");
}

TEST(Hardening, FuzzRegressionAnOverrideThatIsNotADecimal) {
  CliResult r = run({"print", data_path("models/quarter_car.toml"), "--set", "ms=."});
  EXPECT_EQ(r.code, eomc::exit_usage);
  EXPECT_EQ(r.err, "--set: error: expected NAME=NUMBER, got 'ms=.'\n");
}

}  // namespace
