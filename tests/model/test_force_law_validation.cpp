// Force laws, gravity and section stiffnesses at the parameter values: each fault a located
// model error (file:line:col, the item in the model's words, exit 2), never an eomc bug (exit
// 70), a crash or a non-finite number; a negative asymmetric damping is warned about as a
// negative damping is; a negative EI, JG or clearance is refused.
#include <algorithm>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "derive/pipeline.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

std::string replaced(std::string text, const std::string& what, const std::string& with) {
  size_t pos = text.find(what);
  EXPECT_NE(pos, std::string::npos) << what;
  if (pos != std::string::npos) text.replace(pos, what.size(), with);
  return text;
}

// The quarter car under gravity, its suspension carrying `law` (a TOML inline table line).
std::string quarter_car_with(const std::string& law, const std::string& gravity = "\"-g\"") {
  std::string text = read_file(data_path("models/quarter_car.toml"));
  text = replaced(text, "units = \"kg, m, s\"", "units = \"kg, m, s\"\ngravity = [0, 0, " + gravity + "]");
  text = replaced(text, "cs = 1000.0", "cs = 1000.0\ng = 9.81\ngap = 0.02\nk3 = 4.0e7\ncb = 800.0\ncr = 2400.0");
  if (!law.empty()) text = replaced(text, "damping = \"cs\"\n", law + "\n");
  return text;
}

// Runs `args` on `text` written as m.toml; the model's path comes back for the messages.
struct Outcome {
  std::string model;
  CliResult r;
};
Outcome run_on(const std::string& name, const std::string& text, std::vector<std::string> args) {
  auto dir = scratch_dir("law-validation-" + name);
  std::string model = write_file(dir / "m.toml", text);
  args.insert(args.begin() + 1, model);
  return {model, run(args)};
}

// `print` refuses the model with exactly one line, `model:line: error: message...`, exit 2.
void expect_error(const std::string& name, const std::string& text, const std::string& at, const std::string& message) {
  Outcome x = run_on(name, text, {"print"});
  EXPECT_EQ(x.r.code, eomc::exit_model_error) << x.r.err;
  EXPECT_EQ(x.r.out, "");
  EXPECT_EQ(x.r.err, x.model + ":" + at + ": error: " + message + "\n");
}

// --- expression laws at the reference, where the statics start ------------------------------

TEST(ForceLawValidation, AnExpressionLawDividingByZeroAtTheReferenceIsLocated) {
  std::string text = quarter_car_with("law = { kind = \"expression\", force = \"ks*e + 1/e\" }");
  expect_error("one-over-e", text, line_col(text, "ks*e + 1/e"),
               "element 'suspension' law force = 'ks*e + 1/e' cannot be evaluated at the parameter values and the reference e = 0, "
               "e_dot = 0: division by zero ('e' is 0)");
}

TEST(ForceLawValidation, AnExpressionLawWithoutASlopeAtTheReferenceIsLocated) {
  // sqrt(e) is 0 at e = 0, but the statics' Newton step needs its slope there, 1/(2 sqrt(e)).
  std::string text = quarter_car_with("law = { kind = \"expression\", force = \"ks*e + cs*e_dot + k3*sqrt(e)\" }");
  expect_error("sqrt-e", text, line_col(text, "ks*e + cs*e_dot + k3*sqrt(e)"),
               "the slope in e of element 'suspension' law force = 'ks*e + cs*e_dot + k3*sqrt(e)' cannot be evaluated at the parameter "
               "values and the reference e = 0, e_dot = 0: division by zero ('e' is 0)");
}

TEST(ForceLawValidation, AnExpressionLawLeavingItsDomainInTheStaticsIsLocated) {
  // Fine at the reference (slope ks), but the first Newton step compresses the suspension by
  // the body's weight over ks (e about -0.15 m), where (1 + 100 e)^(1/2) has no real value.
  std::string text = quarter_car_with("law = { kind = \"expression\", force = \"ks*e*(1 + 100*e)^(1/2) + cs*e_dot\" }");
  Outcome x = run_on("domain", text, {"statics"});
  EXPECT_EQ(x.r.code, eomc::exit_model_error) << x.r.err;
  const std::string head = x.model + ":" + line_col(text, "ks*e*(1 + 100*e)^(1/2) + cs*e_dot") +
                           ": error: element 'suspension' law force = 'ks*e*(1 + 100*e)^(1/2) + cs*e_dot' cannot be evaluated at "
                           "the parameter values and e = -";
  EXPECT_EQ(x.r.err.rfind(head, 0), 0u) << x.r.err;
  EXPECT_NE(x.r.err.find(", e_dot = 0 (an iterate of the static equilibrium): square root of a negative number"), std::string::npos)
      << x.r.err;
  EXPECT_EQ(std::count(x.r.err.begin(), x.r.err.end(), '\n'), 1) << x.r.err;
}

// --- gravity and law parameters ---------------------------------------------------------------

TEST(ForceLawValidation, GravityDividingByZeroIsLocatedAtItsComponent) {
  std::string text = quarter_car_with("", "\"-g/(ms - 250)\"");
  expect_error("gravity", text, line_col(text, "-g/(ms - 250)"),
               "[model] gravity along Z = '-g/(ms - 250)' cannot be evaluated at the parameter values: division by zero ('-250+ms' is 0)");
  // Defined at another mass.
  Outcome ok = run_on("gravity-ok", text, {"statics", "--set", "ms=300"});
  EXPECT_EQ(ok.r.code, 0) << ok.r.err;
}

TEST(ForceLawValidation, ALawParameterThatCannotBeEvaluatedIsLocated) {
  std::string clearance = quarter_car_with("law = { kind = \"gap\", clearance = \"gap*ms/(ms - 250)\" }\ndamping = \"cs\"");
  expect_error("clearance-div0", clearance, line_col(clearance, "gap*ms/(ms - 250)"),
               "element 'suspension' law clearance = 'gap*ms/(ms - 250)' cannot be evaluated at the parameter values: division by zero "
               "('-250+ms' is 0)");
  std::string coefficient = quarter_car_with("law = { kind = \"progressive\", coefficients = [\"k3\", \"k3*1e300*1e300\"] }\ndamping = \"cs\"");
  expect_error("coefficient-overflow", coefficient, line_col(coefficient, "k3*1e300*1e300"),
               "element 'suspension' law coefficient of e^3 = 'k3*1e300*1e300' cannot be evaluated at the parameter values: its value "
               "is out of the range of a double");
  std::string bound = quarter_car_with("law = { kind = \"asymmetric_damping\", bound = \"log(cb - 800)\", rebound = \"cr\" }");
  expect_error("bound-log", bound, line_col(bound, "log(cb - 800)"),
               "element 'suspension' law bound = 'log(cb - 800)' cannot be evaluated at the parameter values: log of a number that is "
               "not positive ('-800+cb' is 0)");
}

TEST(ForceLawValidation, ANegativeClearanceIsRefusedAtItsKey) {
  std::string text = quarter_car_with("law = { kind = \"gap\", clearance = \"-gap\" }\ndamping = \"cs\"");
  expect_error("clearance-negative", text, line_col(text, "-gap"),
               "element 'suspension' law clearance '-gap' is -0.02 at the parameter values: a gap's clearance cannot be negative (0 is "
               "a stop touching at the reference)");
  // Zero is a stop that touches at the reference.
  Outcome zero = run_on("clearance-zero", replaced(text, "\"-gap\"", "0"), {"statics"});
  EXPECT_EQ(zero.r.code, 0) << zero.r.err;
}

TEST(ForceLawValidation, ANegativeAsymmetricDampingIsWarnedAboutAsANegativeDampingIs) {
  std::string text = quarter_car_with("law = { kind = \"asymmetric_damping\", bound = \"-cb\", rebound = \"cr\" }");
  Outcome x = run_on("bound-negative", text, {"check"});
  EXPECT_EQ(x.r.code, 0) << x.r.err;
  EXPECT_NE(x.r.err.find(x.model + ":" + line_col(text, "-cb") +
                         ": warning: element 'suspension' law bound '-cb' is -800 at the parameter values: a negative damping; if "
                         "intended, state why with negative = \"...\" in the element\n"),
            std::string::npos)
      << x.r.err;
  EXPECT_EQ(x.r.err.find("law rebound"), std::string::npos) << x.r.err;
  // The same warning a negative damping gets.
  std::string damping = replaced(quarter_car_with(""), "damping = \"cs\"", "damping = \"-cs\"");
  Outcome d = run_on("damping-negative", damping, {"check"});
  EXPECT_NE(d.r.err.find("warning: element 'suspension' damping '-cs' is -1000 at the parameter values: a negative damping; if intended"),
            std::string::npos)
      << d.r.err;
  // And the element's reason silences it.
  std::string stated = replaced(text, "name = \"suspension\"\n", "name = \"suspension\"\nnegative = \"a test of the warning\"\n");
  Outcome s = run_on("bound-stated", stated, {"check"});
  EXPECT_EQ(s.r.code, 0) << s.r.err;
  EXPECT_EQ(s.r.err.find("law bound"), std::string::npos) << s.r.err;
}

// --- section stiffnesses ----------------------------------------------------------------------

TEST(ForceLawValidation, ANegativeBeamStiffnessIsAnErrorEvenWithAReason) {
  const std::string cantilever = read_file(data_path("models/cantilever_tip_mass.toml"));
  std::string ei = replaced(cantilever, "EI = \"EI\"", "EI = \"-EI\"");
  expect_error("beam-ei", ei, line_col(ei, "-EI\""),
               "element 'section' EI '-EI' is -20000 at the parameter values: a bending stiffness cannot be negative (zero is a hinge; "
               "`negative` exempts spring rates and dampings only)");
  std::string stated = replaced(ei, "kind = \"beam\"", "kind = \"beam\"\nnegative = \"not for a section\"");
  expect_error("beam-ei-stated", stated, line_col(stated, "-EI\""),
               "element 'section' EI '-EI' is -20000 at the parameter values: a bending stiffness cannot be negative (zero is a hinge; "
               "`negative` exempts spring rates and dampings only)");
  std::string jg = replaced(cantilever, "JG = \"JG\"", "JG = \"JG - 2*JG\"");
  expect_error("beam-jg", jg, line_col(jg, "JG - 2*JG"),
               "element 'section' JG 'JG - 2*JG' is -15000 at the parameter values: a torsional stiffness cannot be negative (zero is a "
               "hinge; `negative` exempts spring rates and dampings only)");
  // A zero EI is a hinge: refused only as a mechanism would be, never as impossible.
  Outcome zero = run_on("beam-ei-zero", replaced(cantilever, "EI = \"EI\"", "EI = 0"), {"print"});
  EXPECT_EQ(zero.r.err.find("cannot be negative"), std::string::npos) << zero.r.err;
}

TEST(ForceLawValidation, ANegativeBeam2OrTorsionStiffnessIsAnError) {
  std::string beam2 = replaced(read_file(data_path("models/shear_beam_tip_mass.toml")), "EI = \"EI\"", "EI = \"-EI\"");
  expect_error("beam2-ei", beam2, line_col(beam2, "-EI\""),
               "element 'tube' EI '-EI' is -2e+06 at the parameter values: a bending stiffness cannot be negative (zero is a hinge; "
               "`negative` exempts spring rates and dampings only)");
  const std::string cantilever = read_file(data_path("models/cantilever_tip_mass.toml"));
  std::string section = cantilever.substr(cantilever.find("[[elements]]"));
  std::string torsion = replaced(cantilever, section,
                                 "[[elements]]\nname = \"bend\"\nkind = \"spring\"\ndeflection = \"w\"\nstiffness = \"EI\"\n\n"
                                 "[[elements]]\nname = \"rock\"\nkind = \"spring\"\ndeflection = \"th\"\nstiffness = \"EI\"\n\n"
                                 "[[elements]]\nname = \"twist\"\nkind = \"torsion\"\ntwist = \"phi\"\nJG = \"-JG\"\nlength = \"L\"\n");
  expect_error("torsion-jg", torsion, line_col(torsion, "-JG\""),
               "element 'twist' JG '-JG' is -15000 at the parameter values: a torsional stiffness cannot be negative (zero is a hinge; "
               "`negative` exempts spring rates and dampings only)");
  std::string length = replaced(torsion, "JG = \"-JG\"\nlength = \"L\"", "JG = \"JG\"\nlength = \"L - L\"");
  expect_error("torsion-length", length, line_col(length, "L - L"),
               "element 'twist' length 'L - L' is 0 at the parameter values: a torsion section (k = JG/length) needs a positive length");
  Outcome ok = run_on("torsion-ok", replaced(torsion, "JG = \"-JG\"", "JG = \"JG\""), {"print"});
  EXPECT_EQ(ok.r.code, 0) << ok.r.err;
}

}  // namespace
