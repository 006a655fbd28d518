// Beam section stresses: the tube formulas and the stress combination against hand numbers, a
// cantilever's statics against hand statics, the section syntax's errors, and simulate's columns
// and peaks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/section_stresses.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "eomc/section_stress.hpp"
#include "model/beam_sections.hpp"
#include "model/load_model.hpp"
#include "model/symbols.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;
constexpr double pi = std::numbers::pi;

// D = 0.3, wall 0.03, d = 0.24 by hand: D^4 - d^4 = 0.0081 - 0.00331776 = 0.00478224,
// D^2 - d^2 = 0.09 - 0.0576 = 0.0324.
TEST(SectionStress, TubeAgainstHandNumbers) {
  eomc::rt::SectionProperties s = eomc::rt::tube_section(0.3, 0.03);
  EXPECT_NEAR(s.I, pi * 0.00478224 / 64, 1e-12 * s.I);  // 2.3474766e-4
  EXPECT_NEAR(s.J, pi * 0.00478224 / 32, 1e-12 * s.J);
  EXPECT_DOUBLE_EQ(s.c, 0.15);
  EXPECT_NEAR(s.area, pi * 0.0324 / 4, 1e-12 * s.area);  // 0.0254469
  // A solid bar (wall = radius): I = pi D^4 / 64.
  eomc::rt::SectionProperties bar = eomc::rt::tube_section(0.3, 0.15);
  EXPECT_NEAR(bar.I, pi * 0.0081 / 64, 1e-12 * bar.I);
}

// I = 2, J = 4, c = 0.5, area = 0.1; moments (3, 4) so M_b = 5; torque -8; N = -0.3 (compression):
// sigma_b = 5 * 0.5 / 2 = 1.25, tau = 8 * 0.5 / 4 = 1, sigma_axial = -3,
// von Mises = sqrt((1.25 + 3)^2 + 3 * 1^2) = sqrt(21.0625).
TEST(SectionStress, CombinationAgainstHandNumbers) {
  eomc::rt::SectionStress s = eomc::rt::section_stress({2, 4, 0.5, 0.1}, -0.3, 3, 4, -8);
  EXPECT_DOUBLE_EQ(s.bending_moment, 5);
  EXPECT_DOUBLE_EQ(s.sigma_b, 1.25);
  EXPECT_DOUBLE_EQ(s.tau, 1);
  EXPECT_NEAR(s.sigma_axial, -3, 1e-15);
  EXPECT_NEAR(s.von_mises, std::sqrt(21.0625), 1e-15);
  // Without an area there is no axial stress: sqrt(1.25^2 + 3).
  eomc::rt::SectionStress b = eomc::rt::section_stress({2, 4, 0.5, 0}, -0.3, 3, 4, -8);
  EXPECT_EQ(b.sigma_axial, 0);
  EXPECT_NEAR(b.von_mises, std::sqrt(1.5625 + 3), 1e-15);
}

// A body on a cantilever clamped to ground along +Y, bending in X and Z, twisting about Y, with a
// tip force (Q, 0, P) and a tip torque T about the axis as load inputs, applied at the tip.
const char* cantilever_model = R"([model]
name = "cantilever_stress"
units = "lb, ft, s"

[parameters]
m = 2.0
J0 = 0.3
EI = 5.0e4
JG = 3.0e4
L = 1.5
Isec = 2.5e-5
Jsec = 5.0e-5
csec = 0.125
damp = 40.0

[inputs]
P = { kind = "load" }
Q = { kind = "load" }
T = { kind = "load" }

[coordinates]
u = "tip X"
w = "tip Z"
th = "tip rotation about X"
phi = "tip twist about Y"
psi = "tip rotation about Z"

[[bodies]]
name = "tip"
mass = "m"
inertia = ["J0", "J0", "J0"]
translation = ["u", 0, "w"]
rotation = ["th", "phi", "psi"]
points = { end = [0, 0, 0] }

[[elements]]
name = "arm"
kind = "beam"
root = "ground"
tip = "tip.end"
axis = "+Y"
length = "L"
EI = "EI"
JG = "JG"
section = { I = "Isec", J = "Jsec", c = "csec", assumed = "a test section" }

[[elements]]
name = "damper_z"
kind = "spring"
ends = ["ground", "tip.end"]
direction = "Z"
stiffness = 0
damping = "damp"

[[elements]]
name = "damper_x"
kind = "spring"
ends = ["ground", "tip.end"]
direction = "X"
stiffness = 0
damping = "damp"

[[loads]]
name = "tip_load"
point = "tip.end"
force = ["Q", 0, "P"]
moment = [0, "T", 0]
)";

std::string cantilever_file(const std::string& test, const std::string& text = cantilever_model) {
  return write_file(scratch_dir(test) / "cantilever.toml", text);
}

// Statics are exact: at A x + B u = 0 (x' = 0), the root carries M_b = L sqrt(P^2 + Q^2), the
// tip none, both ends the torque T; sigma_b = M_b c / I, tau = T c / J, von Mises =
// sqrt(sigma_b^2 + 3 tau^2) (no area: no axial stress).
TEST(SectionStress, CantileverStaticsAgainstHandStatics) {
  eomc::Derivation d = eomc::derive_model_file(cantilever_file("stress-statics"));
  const Eigen::Index n = static_cast<Eigen::Index>(d.solved.n());
  Eigen::MatrixXd Ge = eomc::to_eigen(d.solved.G);
  const Eigen::Index m = Ge.cols() - 2 * n;
  const auto& loads = d.symbols->load_names();
  ASSERT_EQ(m, 3);
  const double P = 120, Q = -50, T = 35, L = 1.5, I = 2.5e-5, J = 5.0e-5, c = 0.125;
  Eigen::VectorXd u(m);
  for (Eigen::Index k = 0; k < m; ++k) u[k] = loads[static_cast<size_t>(k)] == "P" ? P : loads[static_cast<size_t>(k)] == "Q" ? Q : T;
  // q'' = G_q q + G_v v + G_u u = 0 with v = 0.
  Eigen::VectorXd q = Ge.leftCols(n).fullPivLu().solve(-Ge.rightCols(m) * u);
  Eigen::VectorXd w(2 * n + m);
  w << q, Eigen::VectorXd::Zero(n), u;

  eomc::SolvedInteractions f = eomc::solve_interactions(*d.symbols, d.newton.interactions, d.symbols->parameter_values());
  eomc::StressOutputs s = eomc::stress_outputs(d, f, {"test", 0, 0});
  ASSERT_EQ(s.ends.size(), 2u);
  EXPECT_EQ(s.unit.name, "lb/ft^2");
  EXPECT_EQ(s.unit.also, "psi");
  const eomc::SectionEndRows& root = s.ends[0];
  const eomc::SectionEndRows& tip = s.ends[1];
  EXPECT_EQ(root.end, "root");
  EXPECT_EQ(tip.end, "tip");
  ASSERT_TRUE(root.assumed.has_value());
  const double Mb = L * std::hypot(P, Q), tol = 1e-9;
  eomc::rt::SectionStress r = root.at(w), t = tip.at(w);
  EXPECT_NEAR(r.bending_moment, Mb, tol * Mb);
  EXPECT_NEAR(t.bending_moment, 0, tol * Mb);
  EXPECT_NEAR(std::fabs(r.torque), T, tol * T);
  EXPECT_NEAR(std::fabs(t.torque), T, tol * T);
  EXPECT_NEAR(r.axial_force, 0, tol * P);  // ground-held along the axis: no axial force
  const double sigma_b = Mb * c / I, tau = T * c / J;
  EXPECT_NEAR(r.sigma_b, sigma_b, tol * sigma_b);
  EXPECT_NEAR(r.tau, tau, tol * tau);
  EXPECT_NEAR(t.tau, tau, tol * tau);
  EXPECT_NEAR(r.von_mises, std::sqrt(sigma_b * sigma_b + 3 * tau * tau), tol * sigma_b);
  EXPECT_NEAR(t.von_mises, std::sqrt(3) * tau, tol * sigma_b);
}

// Axial force and its sign: mass B rides on a section from mass A along +Y and follows A along
// the axis; A is held by springs. A pull F on B along +Y is tension N = F at both ends, a load P
// along Z bends the root by P L. With an area: sigma_axial = F / area, von Mises = sigma_b + F/area
// at the root (no torque), F/area at the tip.
TEST(SectionStress, AxialForceTensionPositive) {
  const std::string text = R"([model]
name = "axial_section"
units = "N, m, s"

[parameters]
mA = 20.0
JA = 1.5
mB = 4.0
JB = 0.2
EI = 5.0e4
JG = 4.0e4
L = 0.8
ky = 3.0e5
kA = 2.0e5
kT = 3.0e4

[inputs]
F = { kind = "load" }
P = { kind = "load" }

[coordinates]
yA = "A and B along Y"
zA = "mass A along Z"
thA = "mass A about X"
zB = "mass B along Z"
thB = "mass B about X"

[[bodies]]
name = "A"
mass = "mA"
inertia = ["JA", 0, 0]
translation = [0, "yA", "zA"]
rotation = ["thA", 0, 0]
points = { root = [0, 0, 0], ground = [0, 0, 0] }

[[bodies]]
name = "B"
mass = "mB"
inertia = ["JB", 0, 0]
translation = [0, "yA", "zB"]
rotation = ["thB", 0, 0]
points = { tip = [0, 0, 0] }

[[elements]]
name = "support_y"
kind = "spring"
ends = ["ground", "A.ground"]
direction = "Y"
stiffness = "ky"

[[elements]]
name = "support"
kind = "spring"
ends = ["ground", "A.ground"]
direction = "Z"
stiffness = "kA"

[[elements]]
name = "support_torsion"
kind = "torsion"
bodies = ["ground", "A"]
axis = "X"
stiffness = "kT"

[[elements]]
name = "section"
kind = "beam"
root = "A.root"
tip = "B.tip"
axis = "+Y"
length = "L"
EI = "EI"
JG = "JG"
section = { shape = "tube", outer_diameter = 0.05, wall = 0.005 }

[[loads]]
name = "pull"
point = "B.tip"
force = [0, "F", "P"]
)";
  eomc::Derivation d = eomc::derive_model_file(write_file(scratch_dir("stress-axial") / "axial.toml", text));
  const Eigen::Index n = static_cast<Eigen::Index>(d.solved.n());
  Eigen::MatrixXd Ge = eomc::to_eigen(d.solved.G);
  const Eigen::Index m = Ge.cols() - 2 * n;
  ASSERT_EQ(m, 2);
  const double F = 900, P = -250, L = 0.8;
  Eigen::VectorXd u(m);
  u << (d.symbols->load_names()[0] == "F" ? F : P), (d.symbols->load_names()[0] == "F" ? P : F);
  Eigen::VectorXd q = Ge.leftCols(n).fullPivLu().solve(-Ge.rightCols(m) * u);
  Eigen::VectorXd w(2 * n + m);
  w << q, Eigen::VectorXd::Zero(n), u;
  eomc::SolvedInteractions f = eomc::solve_interactions(*d.symbols, d.newton.interactions, d.symbols->parameter_values());
  eomc::StressOutputs s = eomc::stress_outputs(d, f, {"test", 0, 0});
  ASSERT_EQ(s.ends.size(), 2u);
  EXPECT_EQ(s.unit.name, "N/m^2");
  EXPECT_EQ(s.unit.also, "MPa");
  const eomc::rt::SectionProperties tube = eomc::rt::tube_section(0.05, 0.005);
  eomc::rt::SectionStress r = s.ends[0].at(w), t = s.ends[1].at(w);
  const double tol = 1e-9, sigma_b = std::fabs(P) * L * tube.c / tube.I, sigma_a = F / tube.area;
  EXPECT_NEAR(r.axial_force, F, tol * F);
  EXPECT_NEAR(t.axial_force, F, tol * F);
  EXPECT_NEAR(r.bending_moment, std::fabs(P) * L, tol * std::fabs(P) * L);
  EXPECT_NEAR(t.bending_moment, 0, tol * std::fabs(P) * L);
  EXPECT_NEAR(r.sigma_axial, sigma_a, tol * sigma_a);
  EXPECT_NEAR(r.von_mises, sigma_b + sigma_a, tol * sigma_b);
  EXPECT_NEAR(t.von_mises, sigma_a, tol * sigma_b);
  std::vector<std::string> cols = s.columns();
  EXPECT_NE(std::find(cols.begin(), cols.end(), "section.root.sigma_axial"), cols.end());
}

// The tractor's assumed axle tube has the model's bending stiffness: E_axle I = EI, for the Table V
// axles and the stiff ones (EI x 10, whose tube is 10^(1/4) times wider, as I ~ D^4 at a fixed
// wall ratio).
TEST(SectionStress, TractorAxleTubeMatchesEI) {
  std::vector<double> diameters;
  for (const char* EI : {"1330000", "13300000"}) {
    eomc::Derivation d = eomc::derive_model(eomc::load_model(source_path("models/tractor.toml")), {{"EI", GiNaC::numeric(EI)}});
    const GiNaC::exmap values = d.symbols->parameter_values();
    const double E = eomc::to_double(values.at(d.symbols->named("E_axle")));
    const double ei = std::stod(EI);
    int sections = 0;
    for (const auto& e : d.model->elements) {
      const auto* b = std::get_if<eomc::Beam>(&e.kind);
      if (!b) continue;
      ASSERT_TRUE(b->section.has_value()) << e.name;
      EXPECT_TRUE(b->section->assumed.has_value()) << e.name << ": the thesis gives no section; it must say so";
      eomc::rt::SectionProperties p = eomc::evaluate_beam_section(*d.symbols, values, e, *b->section);
      EXPECT_NEAR(E * p.I, ei, 1e-12 * ei) << e.name;
      EXPECT_NEAR(p.J, 2 * p.I, 1e-15 * p.J);
      if (sections++ == 0) diameters.push_back(2 * p.c);
    }
    EXPECT_EQ(sections, 4);
  }
  ASSERT_EQ(diameters.size(), 2u);
  EXPECT_NEAR(diameters[1] / diameters[0], std::pow(10.0, 0.25), 1e-12);
}

// The section enters no matrix: the model with and without it derives the same M, C, K, G.
TEST(SectionStress, SectionLeavesTheEquationsAlone) {
  std::string without = cantilever_model;
  size_t at = without.find("section = {");
  without.erase(at, without.find('\n', at) + 1 - at);
  eomc::Derivation a = eomc::derive_model_file(cantilever_file("stress-same-with", cantilever_model));
  eomc::Derivation b = eomc::derive_model_file(cantilever_file("stress-same-without", without));
  EXPECT_TRUE(a.solved.M.is_equal(b.solved.M));
  EXPECT_TRUE(a.solved.C.is_equal(b.solved.C));
  EXPECT_TRUE(a.solved.K.is_equal(b.solved.K));
  EXPECT_TRUE(a.solved.G.is_equal(b.solved.G));
  EXPECT_TRUE(a.solved.B_load.is_equal(b.solved.B_load));
}

// simulate --stresses: a step load settles (damped); the CSV has the columns, stdout the peak
// line per section, stresses.json the same peak, and the peak is the largest value of the column.
TEST(SectionStress, SimulateWritesColumnsAndPeak) {
  auto dir = scratch_dir("stress-simulate");
  std::string model = write_file(dir / "cantilever.toml", cantilever_model);
  std::string scenario = write_file(dir / "step.toml", R"([scenario]
duration = 0.5
step = 0.0005
method = "rk4"
output_every = 4
outputs = ["w"]

[inputs]
P = "120"
T = "35*t"
)");
  CliResult r = run({"simulate", model, scenario, "--stresses", "-o", (dir / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  auto rows = read_csv((dir / "out" / "nominal.csv").string());
  ASSERT_FALSE(rows.empty());
  for (const char* col : {"arm.root.sigma_b", "arm.root.tau", "arm.root.von_mises", "arm.tip.sigma_b", "arm.tip.tau", "arm.tip.von_mises"})
    EXPECT_TRUE(rows[0].count(col)) << col;
  EXPECT_FALSE(rows[0].count("arm.root.sigma_axial")) << "no area given: no axial stress column";
  double peak = 0, peak_t = 0;
  std::string peak_end;
  for (const auto& row : rows)
    for (const char* end : {"root", "tip"}) {
      double v = std::stod(row.at(fmt::format("arm.{}.von_mises", end)));
      if (v > peak) peak = v, peak_t = std::stod(row.at("t")), peak_end = end;
    }
  std::string line = line_starting(r.out, "  peak von Mises of arm: ");
  ASSERT_FALSE(line.empty()) << r.out;
  double printed = std::stod(line.substr(std::string("  peak von Mises of arm: ").size()));
  EXPECT_NEAR(printed, peak, 1e-5 * peak) << line;  // printed with 6 significant digits
  EXPECT_NE(line.find("lb/ft^2"), std::string::npos) << line;
  EXPECT_NE(line.find(fmt::format("at the {},", peak_end)), std::string::npos) << line;
  EXPECT_NE(r.out.find("section of 'arm' assumed: a test section"), std::string::npos) << r.out;

  auto json = nlohmann::json::parse(read_file((dir / "out" / "stresses.json").string()));
  EXPECT_EQ(json["unit"], "lb/ft^2");
  const auto& sec = json["cases"][0]["sections"][0];
  EXPECT_EQ(sec["element"], "arm");
  EXPECT_NEAR(sec["von_mises"].get<double>(), peak, 1e-9 * peak);  // the CSV has 10 digits
  EXPECT_NEAR(sec["t"].get<double>(), peak_t, 1e-9);
  EXPECT_NEAR(sec["von_mises_also"].get<double>(), peak / 144, 1e-9 * peak);  // psi = lb/ft^2 / 144
}

// The scenario key asks for the same; a model without sections is a located error.
TEST(SectionStress, ScenarioKeyAndModelWithoutSection) {
  auto dir = scratch_dir("stress-no-section");
  std::string without = cantilever_model;
  size_t at = without.find("section = {");
  without.erase(at, without.find('\n', at) + 1 - at);
  std::string model = write_file(dir / "plain.toml", without);
  std::string scenario = write_file(dir / "s.toml", "[scenario]\nduration = 0.01\nstep = 0.001\nstresses = true\noutputs = [\"w\"]\n");
  CliResult r = run({"simulate", model, scenario, "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  std::string prefix = fmt::format("{}:{}:", model, 1 + std::count(without.begin(), without.begin() + static_cast<long>(without.find("name = \"arm\"")), '\n'));
  EXPECT_EQ(r.err.substr(0, prefix.size()), prefix) << r.err;
  EXPECT_NE(r.err.find("has no 'section'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));

  std::string with = write_file(dir / "with.toml", cantilever_model);
  CliResult ok = run({"simulate", with, scenario, "-o", (dir / "out2").string()});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("peak von Mises of arm"), std::string::npos) << ok.out;
}

struct BadSection {
  const char* name;
  const char* section;  // replaces the section line
  const char* culprit;  // where the diagnostic points (first occurrence in the section line)
  int culprit_offset;
  const char* message;
};

void PrintTo(const BadSection& b, std::ostream* os) { *os << b.name; }

class BadSectionTest : public ::testing::TestWithParam<BadSection> {};

TEST_P(BadSectionTest, LocatedErrorExitTwo) {
  const BadSection& c = GetParam();
  std::string text = cantilever_model;
  size_t at = text.find("section = {");
  text.replace(at, text.find('\n', at) - at, c.section);
  auto dir = scratch_dir(std::string("bad-section-") + c.name);
  std::string model = write_file(dir / "model.toml", text);
  CliResult r = run({"check", model});
  EXPECT_EQ(r.code, 2) << r.err;
  size_t pos = text.find(c.culprit, at);
  ASSERT_NE(pos, std::string::npos);
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  int col = static_cast<int>(pos - (text.rfind('\n', pos) + 1)) + 1 + c.culprit_offset;
  std::string prefix = fmt::format("{}:{}:{}: error: ", model, line, col);
  EXPECT_EQ(r.err.substr(0, prefix.size()), prefix) << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Sections, BadSectionTest,
    ::testing::Values(
        BadSection{"unknown_shape", R"(section = { shape = "box", outer_diameter = 1, wall = 0.1 })", "\"box\"", 0, "unknown shape 'box'"},
        BadSection{"tube_without_wall", R"(section = { shape = "tube", outer_diameter = 1 })", "{", 0, "has no 'wall'"},
        BadSection{"tube_with_I", R"(section = { shape = "tube", outer_diameter = 1, wall = 0.1, I = 2 })", "I =", 0,
                   "unknown key 'I'"},
        BadSection{"wall_beyond_radius", R"(section = { shape = "tube", outer_diameter = "0.5", wall = "0.3" })", "0.3", 0,
                   "beyond the outer radius 0.25"},
        BadSection{"negative_diameter", R"(section = { shape = "tube", outer_diameter = "-L", wall = "0.01" })", "-L", 0,
                   "must be positive"},
        BadSection{"zero_J", R"(section = { I = "Isec", J = "0*Jsec", c = "csec" })", "0*Jsec", 0, "section J '0*Jsec' is 0"},
        BadSection{"negative_area", R"(section = { I = "Isec", J = "Jsec", c = "csec", area = "L - 2" })", "L - 2", 0,
                   "must be positive"},
        BadSection{"general_without_c", R"(section = { I = "Isec", J = "Jsec" })", "{", 0, "has no 'c'"},
        BadSection{"coordinate_in_section", R"(section = { I = "Isec", J = "Jsec", c = "w" })", "w\"", 0, "'w'"},
        BadSection{"empty_assumed", R"(section = { I = "Isec", J = "Jsec", c = "csec", assumed = " " })", "\" \"", 0,
                   "'assumed' must state the reason"},
        BadSection{"not_a_table", R"(section = "tube")", "\"tube\"", 0, "section must be a table"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
