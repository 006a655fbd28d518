// The tram bogie (issue 6): bonds and W, the paper's E and U entry by entry, the force vector
// 3.11, the rigid-body argument for the misprints, and the bogie's modes.
#include <algorithm>
#include <iostream>
#include <set>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "check/check_derivation.hpp"
#include "analysis/modes.hpp"
#include "derive/bonds.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;
using GiNaC::ex;

const eomc::Derivation& tram() {
  static eomc::Derivation d = eomc::derive_model_file(source_path("models/tram.toml"));
  return d;
}
const eomc::BondReduction& bonds() { return *tram().bonds; }
const eomc::SymbolTable& geo() { return *bonds().symbols; }

// An entry as the paper prints it, in the model's symbols. The brief's frame halves are flat
// (both beams in the CoG plane z = 0), so their products J_yz, J_zx are zero: the paper's names
// for them parse as 0.
ex paper_expr(const std::string& text) {
  GiNaC::symtab table;
  for (const auto& p : geo().parameters()) table[p.get_name()] = p;
  for (const char* zero : {"J_yzP", "J_zxP", "J_yzL", "J_zxL"}) table[zero] = 0;
  GiNaC::parser reader(table, true);
  return reader(text);
}

bool equal(const ex& a, const ex& b) { return geo().without_derived(a - b).normal().is_zero(); }

struct Misprint {
  std::string printed, corrected;
};
std::map<std::pair<int, int>, Misprint> misprints(const std::string& matrix) {
  std::map<std::pair<int, int>, Misprint> out;
  for (auto& r : read_csv(data_path("tram_paper_misprints.csv")))
    if (r["matrix"] == matrix) out[{std::stoi(r["i"]), std::stoi(r["j"])}] = {r["printed"], r["corrected"]};
  return out;
}

// Every printed entry equals eomc's, except the listed misprints, whose corrected form does.
// Returns the printed pairs (both orders).
std::set<std::pair<int, int>> compare_with_paper(const std::string& matrix, const std::string& csv, const GiNaC::matrix& ours) {
  auto wrong = misprints(matrix);
  std::set<std::pair<int, int>> printed;
  for (auto& r : read_csv(data_path(csv))) {
    int i = std::stoi(r["i"]), j = std::stoi(r["j"]);
    printed.insert({i, j});
    printed.insert({j, i});
    ex paper = paper_expr(r["expr"]);
    const ex& mine = ours(i - 1, j - 1);
    auto m = wrong.find({i, j});
    if (m == wrong.end()) {
      EXPECT_TRUE(equal(paper, mine)) << matrix << "(" << i << "," << j << "): paper " << r["expr"] << ", eomc " << mine;
    } else {
      EXPECT_FALSE(equal(paper, mine)) << matrix << "(" << i << "," << j << ") is listed as a misprint but agrees";
      EXPECT_TRUE(equal(paper_expr(m->second.corrected), mine)) << matrix << "(" << i << "," << j << "): corrected "
                                                                << m->second.corrected << ", eomc " << mine;
      EXPECT_EQ(m->second.printed, r["expr"]) << "misprint list and transcription disagree at " << i << "," << j;
    }
    if (i != j) {
      EXPECT_TRUE(equal(ours(i - 1, j - 1), ours(j - 1, i - 1))) << "eomc's " << matrix << " is not symmetric";
    }
  }
  return printed;
}

// Source: the paper's U after eq 3.8 (128 printed entries, tests/data/tram_paper_U.csv).
TEST(Tram, PotentialEnergyMatrixMatchesThePaperExceptTheListedMisprints) {
  const GiNaC::matrix& U = bonds().geometric.K;
  auto printed = compare_with_paper("U", "tram_paper_U.csv", U);
  // Every nonzero entry eomc derives is printed, or listed as missing from the paper.
  auto wrong = misprints("U");
  int missing = 0;
  for (unsigned i = 0; i < U.rows(); ++i)
    for (unsigned j = i; j < U.cols(); ++j) {
      if (U(i, j).is_zero() || printed.count({i + 1, j + 1})) continue;
      auto m = wrong.find({i + 1, j + 1});
      ASSERT_NE(m, wrong.end()) << "eomc's U(" << i + 1 << "," << j + 1 << ") = " << U(i, j) << " is neither printed nor listed";
      EXPECT_EQ(m->second.printed, "missing");
      EXPECT_TRUE(equal(paper_expr(m->second.corrected), U(i, j)));
      ++missing;
    }
  EXPECT_EQ(missing, 3);
}

// Source: the paper's E before eq 3.8 (tests/data/tram_paper_E.csv); E is diagonal but for the
// frame halves' products of inertia.
TEST(Tram, KineticEnergyMatrixMatchesThePaperExceptTheListedMisprints) {
  const GiNaC::matrix& E = bonds().geometric.M;
  auto printed = compare_with_paper("E", "tram_paper_E.csv", E);
  for (unsigned i = 0; i < E.rows(); ++i)
    for (unsigned j = 0; j < E.cols(); ++j)
      if (!E(i, j).is_zero()) {
        EXPECT_TRUE(printed.count({i + 1, j + 1})) << "E(" << i + 1 << "," << j + 1 << ") not printed";
      }
}

// The physical argument behind the U misprints: a rigid motion of the whole bogie loads no
// spring, so U r = 0 for the six rigid motions r. eomc's U satisfies it; the paper's printed U
// fails exactly in the rows that hold a listed misprint.
TEST(Tram, RigidMotionsLoadNoSpringAndLocateThePaperMisprints) {
  auto rigid = eomc::rigid_motions(geo(), *bonds().kinematics);
  ASSERT_EQ(rigid.size(), 6u);
  const GiNaC::matrix& U = bonds().geometric.K;
  const unsigned n = U.rows();
  GiNaC::matrix printed(n, n);
  for (auto& r : read_csv(data_path("tram_paper_U.csv"))) {
    int i = std::stoi(r["i"]) - 1, j = std::stoi(r["j"]) - 1;
    printed(i, j) = printed(j, i) = paper_expr(r["expr"]);
  }
  std::set<int> rows_with_misprints;
  for (const auto& [ij, m] : misprints("U")) {
    rows_with_misprints.insert(ij.first);
    rows_with_misprints.insert(ij.second);
  }
  std::set<int> failing;
  for (const auto& r : rigid) {
    for (unsigned i = 0; i < n; ++i) {
      ex ours = 0, theirs = 0;
      for (unsigned j = 0; j < n; ++j) {
        ours += U(i, j) * r.values[j];
        theirs += printed(i, j) * r.values[j];
      }
      EXPECT_TRUE(equal(ours, 0)) << r.name << " loads row " << i + 1 << " of eomc's U: " << ours;
      if (!equal(theirs, 0)) failing.insert(static_cast<int>(i + 1));
    }
  }
  // Rows whose printed entries are wrong only in rotation about a row's own symmetric partner
  // may still pass; every failing row must hold a misprint.
  for (int row : failing) EXPECT_TRUE(rows_with_misprints.count(row)) << "row " << row << " fails but has no listed misprint";
  EXPECT_GE(failing.size(), 10u);
}

// Bonds: 8 equations (joints A, B: 3 each; the two bolster guides: 1 each) of rank 7, one
// redundant (two ball joints on one hinge line), 30 - 7 = 23 generalized (paper section 2).
TEST(Tram, BondsHaveRankSevenAndLeaveTwentyThreeCoordinates) {
  const auto& b = bonds();
  EXPECT_EQ(b.rows.size(), 8u);
  EXPECT_EQ(b.rank, 7u);
  EXPECT_EQ(b.redundant.size(), 1u);
  EXPECT_EQ(b.generalized.size(), 23u);
  EXPECT_EQ(b.W.rows(), 30u);
  EXPECT_EQ(b.W.cols(), 23u);
  std::vector<std::string> dependent{"x_L", "y_L", "z_L", "phix_L", "phiz_L", "x_B", "phiz_B"};
  EXPECT_EQ(b.dependent, dependent);
  // Rank of W at the parameter values, by Eigen's full-pivot LU.
  Eigen::MatrixXd W(30, 23);
  auto values = geo().parameter_values();
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 23; ++j) W(i, j) = eomc::to_double(b.W(i, j).subs(values));
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(W).rank(), 23);
  // Every bond holds for every column of W: C W = 0.
  for (const auto& r : b.rows)
    for (unsigned q = 0; q < 23; ++q) {
      ex s = 0;
      for (unsigned j = 0; j < 30; ++j) s += r.coefficients[j] * b.W(j, q);
      EXPECT_TRUE(equal(s, 0)) << r.name << " violated by column " << b.generalized[q];
    }
}

// Eq 3.10: -k3 = k2 - d1 (k1 + k2)/(d1 + d2), -k4 = -k1 + d1 (k1 + k2)/(d1 + d2); with phiy_L as
// the 7th frame coordinate the z_L row of W is z_L = z_P + (d1 - d2) phix_P - k3 phiy_P - k4 phiy_L.
TEST(Tram, ZRowOfTheLeftHalfReproducesK3AndK4OfEq310) {
  const auto& b = bonds();
  auto row = [&](const std::string& geo_name) {
    return std::find(b.geometric.coordinates.begin(), b.geometric.coordinates.end(), geo_name) - b.geometric.coordinates.begin();
  };
  auto col = [&](const std::string& gen) { return std::find(b.generalized.begin(), b.generalized.end(), gen) - b.generalized.begin(); };
  ex k1 = geo().named("k1"), k2 = geo().named("k2"), d1 = geo().named("d1"), d2 = geo().named("d2");
  ex k3 = -(k2 - d1 * (k1 + k2) / (d1 + d2)), k4 = -(-k1 + d1 * (k1 + k2) / (d1 + d2));
  auto zl = row("z_L");
  EXPECT_TRUE(equal(b.W(zl, col("z_P")), 1));
  EXPECT_TRUE(equal(b.W(zl, col("phix_P")), d1 - d2));
  EXPECT_TRUE(equal(b.W(zl, col("phiy_P")), -k3));
  EXPECT_TRUE(equal(b.W(zl, col("phiy_L")), -k4));
  ex others = 0;
  for (const auto& g : b.generalized)
    if (g != "z_P" && g != "phix_P" && g != "phiy_P" && g != "phiy_L") others += GiNaC::abs(b.W(zl, col(g)));
  EXPECT_TRUE(others.is_zero());
}

// Eq 3.11 from the contact forces at the wheel points (0, +-S, r) by virtual work (eq 1.3).
TEST(Tram, ForceVectorIsEq311) {
  const auto& F = bonds().geometric.B_load;
  const auto& inputs = bonds().geometric.load_inputs;
  auto f = [&](const std::string& n) { return geo().named(n); };
  ex S = f("S"), r = f("r");
  std::vector<ex> expected(30, 0);
  expected[12] = f("FxB"), expected[13] = f("FyB"), expected[14] = f("FzB");
  expected[15] = f("MxB"), expected[16] = f("MyB"), expected[17] = f("MzB");
  for (int w = 1; w <= 2; ++w) {
    auto P = [&](const char* c) { return f(fmt::format("F{}1{}P", c, w)); };
    auto L = [&](const char* c) { return f(fmt::format("F{}1{}L", c, w)); };
    size_t o = w == 1 ? 18 : 24;
    expected[o + 0] = P("x") + L("x");
    expected[o + 1] = -P("y") + L("y");
    expected[o + 2] = -P("z") - L("z");
    expected[o + 3] = -P("z") * S + L("z") * S + P("y") * r - L("y") * r;
    expected[o + 4] = P("x") * r + L("x") * r;
    expected[o + 5] = -P("x") * S + L("x") * S;
  }
  for (unsigned i = 0; i < 30; ++i) {
    ex row = 0;
    for (size_t k = 0; k < inputs.size(); ++k) row += F(i, k) * geo().named(inputs[k]);
    EXPECT_TRUE(equal(row, expected[i])) << "F(" << i + 1 << "): eomc " << row << ", eq 3.11 " << expected[i];
  }
}

// Eq 3.1 (with its sign misprint corrected): W^T E W, W^T D W, W^T U W and W^T F are the
// generalized Lagrange matrices that eomc derives in the generalized coordinates directly.
TEST(Tram, GeneralizedMatricesAreTheCongruentGeometricOnes) {
  std::string report;
  EXPECT_TRUE(eomc::check_bonds(tram(), report)) << report;
  EXPECT_NE(report.find("eq 3.1: W^T E W, W^T D W, W^T U W and W^T F equal the generalized M, C, K and B_F"), std::string::npos) << report;
}

TEST(Tram, CheckReportsBothRoutesIdentical) {
  CliResult r = run({"check", source_path("models/tram.toml")});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("identical"), std::string::npos);
  EXPECT_NE(r.out.find("bonds: 8 equations of rank 7 (redundant: joint_B.y)"), std::string::npos) << r.out;
}

}  // namespace

namespace {

using namespace eomc::testing;

std::string hinged() { return read_file(data_path("models/hinged_bars.toml")); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

CliResult check_text(const std::string& name, const std::string& text) {
  auto dir = scratch_dir("bonds-" + name);
  return run({"check", write_file(dir / "model.toml", text)});
}

// The hinge's y rows are 0 = 0 (nothing moves along Y): redundant; x and z fix x_b and z_b.
TEST(Bonds, HingeLeavesFourCoordinatesAndBothRoutesAgree) {
  eomc::Derivation d = eomc::derive_model_file(data_path("models/hinged_bars.toml"));
  EXPECT_EQ(d.bonds->dependent, (std::vector<std::string>{"x_b", "z_b"}));
  EXPECT_EQ(d.bonds->redundant, (std::vector<std::string>{"hinge.y"}));
  EXPECT_EQ(d.symbols->coordinate_names(), (std::vector<std::string>{"x_a", "z_a", "th_a", "th_b"}));
  // z_b = z_a - (L/2) th_a - (L/2) th_b (dz = -phi_y x' about each bar's G).
  const auto& s = *d.bonds->symbols;
  GiNaC::ex L = s.named("L");
  EXPECT_TRUE(same(d.bonds->W(4, 1), 1));
  EXPECT_TRUE(same(d.bonds->W(4, 2), -L / 2));
  EXPECT_TRUE(same(d.bonds->W(4, 3), -L / 2));
  CliResult r = run({"check", data_path("models/hinged_bars.toml")});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
}

TEST(Bonds, WithoutGeneralizedCoordinatesEomcChoosesTheFirstOnesAndSaysSo) {
  CliResult r = check_text("auto", replaced(hinged(), "generalized = [\"x_a\", \"z_a\", \"th_a\", \"th_b\"]", ""));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("6 geometric -> 4 generalized coordinates (chosen by eomc)"), std::string::npos) << r.out;
  eomc::Model m = eomc::load_model(data_path("models/hinged_bars.toml"));
  m.bonds->generalized.clear();
  m.bonds->generalized_locs.clear();
  eomc::Derivation d = eomc::derive_model(std::move(m));
  EXPECT_EQ(d.bonds->generalized, (std::vector<std::string>{"x_a", "z_a", "th_a", "th_b"}));
}

TEST(Bonds, ConnectionWhosePointsDoNotCoincideIsAContradiction) {
  CliResult r = check_text("apart", replaced(hinged(), "hinge = [\"-L/2\", 0, 0], end = [\"L/2\", 0, 0]",
                                            "hinge = [\"-L/4\", 0, 0], end = [\"L/2\", 0, 0]"));
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_NE(r.err.find("model.toml:61:8: error: connection 'hinge' contradicts the geometry: a.hinge and b.hinge are apart along X by 1/4*L (= 0.25 at the parameter values)"),
            std::string::npos)
      << r.err;
}

TEST(Bonds, GeneralizedCoordinatesThatTheBondsRelateAreRefused) {
  CliResult r = check_text("restricts", replaced(hinged(), "\"th_a\", \"th_b\"]", "\"th_a\", \"th_b\", \"x_b\"]"));
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_NE(r.err.find("bond hinge.x restricts the generalized coordinates (x_a, x_b)"), std::string::npos) << r.err;
}

TEST(Bonds, ACoordinateNeitherGeneralizedNorFixedIsNamed) {
  CliResult r = check_text("free", replaced(hinged(), ", \"th_b\"]", "]"));
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_NE(r.err.find("coordinate 'th_b' is neither generalized nor fixed by the bonds"), std::string::npos) << r.err;
}

TEST(Bonds, BondEquationsMustBeHomogeneousLinearAndKnown) {
  std::string base = replaced(hinged(), ", \"th_b\"]", "]");
  CliResult constant = check_text("constant", base + "equations = [{ name = \"lock\", equation = \"th_b = th_a + 0.1\" }]\n");
  EXPECT_EQ(constant.code, eomc::exit_model_error);
  EXPECT_NE(constant.err.find("bond equation 'lock' is not satisfied at equilibrium"), std::string::npos) << constant.err;
  CliResult nonlinear = check_text("nonlinear", base + "equations = [{ name = \"lock\", equation = \"th_b = th_a^2\" }]\n");
  EXPECT_EQ(nonlinear.code, eomc::exit_model_error);
  EXPECT_NE(nonlinear.err.find("lock"), std::string::npos) << nonlinear.err;
  CliResult unknown = check_text("unknown", base + "equations = [{ name = \"lock\", equation = \"th_b = th_c\" }]\n");
  EXPECT_EQ(unknown.code, eomc::exit_model_error);
  EXPECT_NE(unknown.err.find("th_c"), std::string::npos) << unknown.err;
  // A valid equation bond closes the model: th_b = th_a leaves 3 coordinates.
  CliResult ok = check_text("lock", base + "equations = [{ name = \"lock\", equation = \"th_b = th_a\" }]\n");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("bonds: 4 equations of rank 3 (redundant: hinge.y); 6 geometric -> 3 generalized"), std::string::npos) << ok.out;
}

}  // namespace

namespace {

using namespace eomc::testing;

std::vector<double> elastic_frequencies(const eomc::ModesReport& r) {
  std::vector<double> f;
  for (const auto& m : r.modes.undamped)
    if (!m.zero_mode) f.push_back(m.frequency_hz);
  return f;
}

// The brief: W^T U W has the 6 rigid-body motions plus the stiffness-free bolster pitch and the
// two wheelset spins in its null space; eomc counts and names them.
TEST(TramModes, NineZeroModesAreTheRigidMotionsTheBolsterPitchAndTheWheelsetSpins) {
  auto r = eomc::analyse_modes(tram(), 1e-10);
  EXPECT_EQ(r.modes.zero_modes, 9);
  ASSERT_TRUE(r.zero_names.known);
  EXPECT_EQ(r.zero_names.rigid.size(), 6u);
  EXPECT_EQ(r.zero_names.stiffness_free, (std::vector<std::string>{"phiy_B", "phiy_1", "phiy_2"}));
  EXPECT_EQ(r.zero_names.unexplained, 0);
  CliResult cli = run({"modes", source_path("models/tram.toml")});
  EXPECT_NE(cli.out.find("zero modes: 6 rigid-body (translation X, translation Y, translation Z, rotation X, rotation Y, rotation Z), "
                         "3 stiffness-free (phiy_B, phiy_1, phiy_2)"),
            std::string::npos)
      << cli.out.substr(0, 400);
}

// The frequencies are physics, not parametrization: eq 2.7 literally (phix_L as the 7th frame
// coordinate) and eomc's own choice give the same 14 elastic frequencies as phiy_L (to 1e-9,
// the eigensolver's relative accuracy on these well-separated modes).
TEST(TramModes, FrequenciesDoNotDependOnTheChoiceOfGeneralizedCoordinates) {
  auto reference = elastic_frequencies(eomc::analyse_modes(tram(), 1e-10));
  ASSERT_EQ(reference.size(), 14u);
  eomc::Model literal = eomc::load_model(source_path("models/tram.toml"));
  std::replace(literal.bonds->generalized.begin(), literal.bonds->generalized.end(), std::string("phiy_L"), std::string("phix_L"));
  eomc::Model chosen = eomc::load_model(source_path("models/tram.toml"));
  chosen.bonds->generalized.clear();
  for (eomc::Model* m : {&literal, &chosen}) {
    eomc::Derivation d = eomc::derive_model(*m);
    auto f = elastic_frequencies(eomc::analyse_modes(d, 1e-10));
    ASSERT_EQ(f.size(), reference.size());
    for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f[i], reference[i], 1e-9 * reference[i]) << "mode " << i + 1;
  }
  // With phix_L the z_L row no longer has the k3, k4 form of eq 3.10 (it has no phiy_L column).
  eomc::Derivation d = eomc::derive_model(literal);
  const auto& g = d.bonds->generalized;
  EXPECT_EQ(std::find(g.begin(), g.end(), "phiy_L"), g.end());
}

// Bounce, pitch and roll of the frame: the elastic modes whose kinetic energy is most in the
// frame's z, pitch and roll (v_j (M v)_j over the frame-half coordinates z_P, phiy_P, phix_P).
TEST(TramModes, BouncePitchAndRollAreDistinctElasticModes) {
  const auto& d = tram();
  auto r = eomc::analyse_modes(d, 1e-10);
  Eigen::MatrixXd M = eomc::to_eigen(d.solved.M);
  auto index = [&](const std::string& c) {
    return static_cast<Eigen::Index>(std::find(r.coordinates.begin(), r.coordinates.end(), c) - r.coordinates.begin());
  };
  auto dominant = [&](const std::string& c) {
    size_t best = 0;
    double share = -1;
    for (size_t k = 0; k < r.modes.undamped.size(); ++k) {
      const auto& m = r.modes.undamped[k];
      if (m.zero_mode) continue;
      double s = m.shape[index(c)] * (M * m.shape)[index(c)];
      if (s > share) share = s, best = k;
    }
    return std::make_pair(best, share);
  };
  auto [bounce, sb] = dominant("z_P");
  auto [pitch, sp] = dominant("phiy_P");
  auto [roll, sr] = dominant("phix_P");
  EXPECT_NE(bounce, pitch);
  EXPECT_NE(pitch, roll);
  EXPECT_NE(bounce, roll);
  for (double s : {sb, sp, sr}) EXPECT_GT(s, 0.05);
  std::cout << "tram bogie: bounce " << r.modes.undamped[bounce].frequency_hz << " Hz, pitch " << r.modes.undamped[pitch].frequency_hz
            << " Hz, roll " << r.modes.undamped[roll].frequency_hz << " Hz\n";
}

}  // namespace

namespace {

using namespace eomc::testing;

// print shows the bonds, W and the geometric matrices symbolically and at the parameters, then
// the generalized matrices. u(1,24) = kx1 d/2 = 6e6 * 1.9/2 = 5.7e6 N (the paper's misprinted sign corrected).
TEST(TramPrint, MarkdownAndJsonShowWAndTheGeometricMatrices) {
  CliResult md = run({"print", source_path("models/tram.toml"), "--format", "markdown", "--skip-check"});
  ASSERT_EQ(md.code, 0) << md.err;
  EXPECT_NE(md.out.find("30 geometric coordinates, 8 bond equations of rank 7, 23 generalized coordinates: x = W x_q."), std::string::npos);
  EXPECT_NE(md.out.find("Redundant bonds (they follow from the others): joint_B.y."), std::string::npos);
  size_t u = md.out.find("## U: potential energy matrix");
  ASSERT_NE(u, std::string::npos);
  std::string line = line_starting(md.out, "| 1 x_P | 24 phiz_1 | `", u);
  ASSERT_FALSE(line.empty());
  EXPECT_NE(line.find("| 5.7e+06 |"), std::string::npos) << line;
  EXPECT_NE(md.out.find("| z_L | phiy_L | `"), std::string::npos);
  EXPECT_NE(md.out.find("## K: stiffness matrix"), std::string::npos);
  CliResult js = run({"print", source_path("models/tram.toml"), "--format", "json", "--skip-check"});
  ASSERT_EQ(js.code, 0) << js.err;
  auto j = nlohmann::json::parse(js.out);
  EXPECT_EQ(j["bonds"]["rank"].get<int>(), 7);
  EXPECT_DOUBLE_EQ(j["bonds"]["U"]["values"][0][23].get<double>(), 5.7e6);
  EXPECT_EQ(j["bonds"]["W"]["columns"].size(), 23u);
  EXPECT_EQ(j["coordinates"].size(), 23u);
  // Generalized K(z_P, z_P): the four primary z springs through W plus both secondary z springs
  // (z_L = z_P + ...): 4 kz1 + 2 kz2 = 5e6 N/m.
  EXPECT_DOUBLE_EQ(j["K"]["values"][2][2].get<double>(), 4 * 1.0e6 + 2 * 5.0e5);
}

}  // namespace

namespace {

using namespace eomc::testing;

// Eq 2.3 prints y of joint B in the left half's axes as +d1; with it the halves' two points B
// are 2 d1 apart across the bogie (and a rigid motion could not satisfy the bond): eomc refuses
// the connection, naming it. With -d1 (models/tram.toml) they coincide.
TEST(TramPaperMisprints, Eq23PlusD1PutsJointBTwoD1Apart) {
  std::string text = read_file(source_path("models/tram.toml"));
  const std::string good = "B = [\"-k1\", \"-d1\", \"-h\"]";
  size_t at = text.find(good);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, good.size(), "B = [\"-k1\", \"d1\", \"-h\"]");
  auto dir = scratch_dir("tram-eq23");
  CliResult r = run({"check", write_file(dir / "tram.toml", text)});
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_NE(r.err.find("connection 'joint_B' contradicts the geometry: P.B and L.B are apart along Y by "), std::string::npos) << r.err;
}

}  // namespace
