// `when` conditions (generator/model/conditions.hpp): the topology chosen by the parameter values, the
// behaviour exactly at a transition, and a one-line diagnostic at file:line:col for every mistake.
#include <gtest/gtest.h>

#include <algorithm>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "analysis/modes.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

// A cantilever of length L carrying two mass elements A and B at heights hA and hB, the shell-beam
// split like a shuttle tank's: the segments follow the nodes sorted by height, so the node order
// (A below B, or B below A) is chosen by the parameters, as the shuttle's h~ and h* are.
const char* kSplitBeam = R"([model]
name = "split_beam"

[parameters]
L = 10
hA = 3
hB = 6
EI = 2.0e6
beta = 0.2
mA = 0.02
mB = 0.05
JA = 0.001
JB = 0.003

[derived]
bL2 = { expr = "beta*L^2", unit = "in^2" }
gap = { expr = "hB - hA", when = "hB > hA" }
flip = { expr = "hA - hB", when = "hA > hB" }

[coordinates]
xA = { description = "lateral displacement of A" }
pA = { description = "rotation of A" }
xB = { description = "lateral displacement of B" }
pB = { description = "rotation of B" }
xT = { description = "tip", massless = true }
pT = { description = "tip rotation", massless = true }

[[bodies]]
name = "A"
mass = "mA"
inertia = [0, "JA", 0]
translation = ["xA", 0, 0]
rotation = [0, "pA", 0]

[[bodies]]
name = "B"
mass = "mB"
inertia = [0, "JB", 0]
translation = ["xB", 0, 0]
rotation = [0, "pB", 0]

[[elements]]
name = "seg1"
kind = "beam2"
when = "hB >= hA"
dofs = [0, 0, "xA", "pA"]
length = "hA"
EI = "EI"
shear = "bL2/hA^2"

[[elements]]
name = "seg2"
kind = "beam2"
when = "hB >= hA"
dofs = ["xA", "pA", "xB", "pB"]
length = "hB - hA"
EI = "EI"
shear = "bL2/(hB - hA)^2"

[[elements]]
name = "seg3"
kind = "beam2"
when = "hB >= hA"
dofs = ["xB", "pB", "xT", "pT"]
length = "L - hB"
EI = "EI"
shear = "bL2/(L - hB)^2"

[[elements]]
name = "seg1_inv"
kind = "beam2"
when = "hB < hA"
dofs = [0, 0, "xB", "pB"]
length = "hB"
EI = "EI"
shear = "bL2/hB^2"

[[elements]]
name = "seg2_inv"
kind = "beam2"
when = "hB < hA"
dofs = ["xB", "pB", "xA", "pA"]
length = "hA - hB"
EI = "EI"
shear = "bL2/(hA - hB)^2"

[[elements]]
name = "seg3_inv"
kind = "beam2"
when = "hB < hA"
dofs = ["xA", "pA", "xT", "pT"]
length = "L - hA"
EI = "EI"
shear = "bL2/(L - hA)^2"
)";

std::string model_file(const std::string& name, const std::string& text) {
  return write_file(scratch_dir("conditions-" + name) / "split_beam.toml", text);
}

std::vector<double> frequencies(const std::string& path, std::map<std::string, GiNaC::numeric> overrides) {
  auto r = eomc::analyse_modes(eomc::derive_model_file(path, overrides), 1e-10);
  std::vector<double> f;
  for (const auto& m : r.modes.undamped) f.push_back(m.frequency_hz);
  return f;
}

std::vector<std::string> element_names(const eomc::Derivation& d) {
  std::vector<std::string> n;
  for (const auto& e : d.model->elements) n.push_back(e.name);
  return n;
}

TEST(Conditions, ParametersChooseTheBranchAndBothBranchesDescribeTheSamePhysics) {
  std::string path = model_file("branches", kSplitBeam);
  auto regular = eomc::derive_model_file(path);
  EXPECT_EQ(element_names(regular), (std::vector<std::string>{"seg1", "seg2", "seg3"}));
  EXPECT_TRUE(eomc::check(regular).identical());
  // Swapping the two labels (heights and masses) describes the same cantilever through the other
  // branch: the frequencies must agree to rounding.
  std::map<std::string, GiNaC::numeric> swapped = {{"hA", 6}, {"hB", 3}, {"mA", GiNaC::numeric(5, 100)},
                                                   {"mB", GiNaC::numeric(2, 100)}, {"JA", GiNaC::numeric(3, 1000)},
                                                   {"JB", GiNaC::numeric(1, 1000)}};
  auto inverted = eomc::derive_model_file(path, swapped);
  EXPECT_EQ(element_names(inverted), (std::vector<std::string>{"seg1_inv", "seg2_inv", "seg3_inv"}));
  auto fr = frequencies(path, {}), fi = frequencies(path, swapped);
  ASSERT_EQ(fr.size(), 4u);
  ASSERT_EQ(fi.size(), fr.size());
  for (size_t k = 0; k < fr.size(); ++k) EXPECT_NEAR(fi[k] / fr[k], 1.0, 1e-12) << "mode " << k + 1;
  // The dropped derived parameter is recorded with its condition.
  ASSERT_EQ(inverted.model->dropped.size(), 4u);
  EXPECT_EQ(inverted.model->dropped[0].name, "gap");
}

// Exactly at the transition the ">=" branch is chosen; its middle segment has length zero, which is
// a model error naming the element and its length (not a division by zero), exit code 2.
TEST(Conditions, ZeroLengthSegmentAtTheTransitionIsAModelError) {
  std::string path = model_file("transition", kSplitBeam);
  CliResult r = run({"modes", path, "--set", "hA=5", "--set", "hB=5"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  std::string text = kSplitBeam;
  size_t pos = text.find("length = \"hB - hA\"") + 10;  // the expression, inside the quotes
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  int col = static_cast<int>(pos - text.rfind('\n', pos));
  EXPECT_NE(r.err.find(fmt::format("split_beam.toml:{}:{}: error: element 'seg2' length 'hB - hA' is 0 at these parameter values", line, col)),
            std::string::npos)
      << r.err;
  // Just off the transition on either side, both branches run and agree to first order.
  auto below = frequencies(path, {{"hA", 5}, {"hB", GiNaC::numeric(49999, 10000)}});
  auto above = frequencies(path, {{"hA", 5}, {"hB", GiNaC::numeric(50001, 10000)}});
  for (size_t k = 0; k < below.size(); ++k) EXPECT_NEAR(below[k] / above[k], 1.0, 1e-3) << "mode " << k + 1;
}

struct BadCondition {
  const char* name;
  const char* replace;  // text of kSplitBeam to replace (first occurrence)
  const char* with;
  const char* culprit;  // the diagnostic's column is that of this text (first occurrence after replacement) ...
  int offset;           // ... plus this many characters
  const char* message;
};

void PrintTo(const BadCondition& b, std::ostream* os) { *os << b.name; }

class BadConditionTest : public ::testing::TestWithParam<BadCondition> {};

TEST_P(BadConditionTest, OneLineDiagnosticAtTheCulprit) {
  const BadCondition& c = GetParam();
  std::string text = kSplitBeam;
  size_t at = text.find(c.replace);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string(c.replace).size(), c.with);
  size_t pos = text.find(c.culprit);
  ASSERT_NE(pos, std::string::npos);
  pos += static_cast<size_t>(c.offset);
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  int col = static_cast<int>(pos - text.rfind('\n', pos - 1));
  std::string path = model_file(c.name, text);
  CliResult r = run({"print", path});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(fmt::format("split_beam.toml:{}:{}: error: ", line, col)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Conditions, BadConditionTest,
    ::testing::Values(
        BadCondition{"missing_side", "when = \"hB >= hA\"\ndofs = [0", "when = \"hB >=\"\ndofs = [0", "hB >=\"", 3,
                     "comparison '>=' in the condition of element 'seg1' needs an expression on both sides"},
        BadCondition{"not_a_comparison", "when = \"hB >= hA\"\ndofs = [0", "when = \"hB - hA\"\ndofs = [0", "hB - hA\"\ndofs", 0,
                     "condition 'hB - hA' of element 'seg1' is not a comparison"},
        BadCondition{"single_equals", "when = \"hB >= hA\"\ndofs = [0", "when = \"hB = hA\"\ndofs = [0", "= hA\"", 0,
                     "'=' in the condition of element 'seg1': compare with"},
        BadCondition{"chained", "when = \"hB >= hA\"\ndofs = [0", "when = \"0 < hA < hB\"\ndofs = [0", "< hB\"", 0,
                     "chains comparisons; join them with 'and'"},
        BadCondition{"unknown_symbol", "when = \"hB >= hA\"\ndofs = [0", "when = \"hB >= hC\"\ndofs = [0", "hC\"", 0,
                     "unknown symbol 'hC' in the condition of element 'seg1'"},
        BadCondition{"coordinate", "when = \"hB >= hA\"\ndofs = [0", "when = \"xA >= hA\"\ndofs = [0", "xA >= hA\"", 0,
                     "'xA' is a coordinate; the condition of element 'seg1' may only use parameters"},
        BadCondition{"unbalanced", "when = \"hB >= hA\"\ndofs = [0", "when = \"(hB >= hA\"\ndofs = [0", "(hB >= hA\"", 0,
                     "unbalanced '(' in the condition of element 'seg1'"},
        BadCondition{"derived_forward", "gap = { expr = \"hB - hA\", when = \"hB > hA\" }",
                     "gap = { expr = \"hB - hA\", when = \"late > 0\" }\nlate = \"1\"", "late > 0", 0,
                     "'late' is used in the condition of derived parameter 'gap' before its definition"},
        BadCondition{"dropped_in_condition", "when = \"hB >= hA\"\ndofs = [0", "when = \"flip < 0\"\ndofs = [0", "flip < 0", 0,
                     "uses 'flip', which is dropped by its condition 'hA > hB'"},
        BadCondition{"dropped_coordinate", "xT = { description = \"tip\", massless = true }",
                     "xT = { description = \"tip\", massless = true, when = \"L > 100\" }", "\"xT\", \"pT\"", 1,
                     "coordinate 'xT' used in element 'seg3' dofs[2] is dropped by its condition 'L > 100'"},
        BadCondition{"not_an_expression", "when = \"hB >= hA\"\ndofs = [0", "when = true\ndofs = [0", "true\ndofs", 0,
                     "'when' of element 'seg1' must be an expression string or a number"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
