// The Newton-Euler route and the two-route check: identical equations for consistent models,
// a report that names the culprit for inconsistent ones.
#include <gtest/gtest.h>

#include <fstream>

#include "check/check_derivation.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;
using GiNaC::ex;


const eomc::Derivation& tractor() {
  static const eomc::Derivation d = eomc::derive_model_file(source_path("models/tractor.toml"));
  return d;
}

TEST(TractorRoutes, IdenticalSymbolicallyAndAtRandomPoints) {
  eomc::CheckReport r = eomc::check(tractor(), 3);
  EXPECT_TRUE(r.identical()) << eomc::format_check_report(*tractor().model, r);
  // 29x29 M, C, K; 29x18 B_y, B_ydot; 29x3 B_F.
  EXPECT_EQ(r.entries_compared, 3u * 29 * 29 + 2u * 29 * 18 + 29u * 3);
  EXPECT_EQ(r.points, 3u);
  EXPECT_EQ(r.g_entries_compared, 3u * 29 * 97);
}

TEST(TractorRoutes, InteractionSystemHasTheThesisSize) {
  // Section V.A: 51 unknown forces and 30 unknown moments, 110 unknowns with the 29 accelerations.
  const auto& is = tractor().newton.interactions;
  EXPECT_EQ(is.n_interactions, 81u);
  EXPECT_EQ(is.unknowns.size(), 110u);
  EXPECT_EQ(is.E.rows(), 110u);
  EXPECT_EQ(is.H.cols(), 97u);
}

TEST(TractorRoutes, NewtonEliminationGivesTheLagrangeAccelerationsAtTableV) {
  const auto& d = tractor();
  auto z = eomc::solve_interactions(*d.symbols, d.newton.interactions, d.symbols->parameter_values());
  for (unsigned i = 0; i < 29; ++i)
    for (unsigned j = 0; j < 97; ++j) ASSERT_TRUE((z.G(i, j) - d.solved.G(i, j)).is_zero()) << i << "," << j;
  // The tyre force F11 (eq 79): -K11 x1 - ... + K11 y11, and C11 on y11'.
  size_t k11 = 0;
  while (z.unknowns[k11] != "K11") ++k11;
  EXPECT_TRUE(same(z.Z(k11, d.solved.col_x(0)), -16000));
  EXPECT_TRUE(same(z.Z(k11, d.solved.col_y(0)), 16000));
  EXPECT_TRUE(same(z.Z(k11, d.solved.col_ydot(0)), 88));
  EXPECT_TRUE(same(z.Z(k11, d.solved.col_x(7)), -16000 * ex(112) / 100));  // D14 x8
}

class StiffAxles : public ::testing::TestWithParam<int> {};

// Section IX: TRA lost accuracy with very stiff axles. Exact arithmetic does not.
TEST_P(StiffAxles, RoutesStayIdentical) {
  int factor = GetParam();
  auto d = eomc::derive_model_file(source_path("models/tractor.toml"),
                                   {{"EI", GiNaC::numeric(1330000 * factor)}, {"JG", GiNaC::numeric(1060000 * factor)}});
  eomc::CheckReport r = eomc::check(d, 2);
  EXPECT_TRUE(r.identical()) << eomc::format_check_report(*d.model, r);
  // x10'' row, x3 column is KA1/M3 = 12 EI/L53^3/M3, exactly.
  EXPECT_TRUE(same(d.solved.G(9, 2), GiNaC::numeric(12 * 1330000 * factor) / 8 / (GiNaC::numeric(1133, 100))));
}

INSTANTIATE_TEST_SUITE_P(TenAndHundredTimes, StiffAxles, ::testing::Values(10, 100),
                         [](const auto& info) { return "x" + std::to_string(info.param); });

// Thesis eqs (9)-(14): the Newton-Euler balances of the left front wheel M1, with F11..F13 the
// tyre forces (elements K11..K13), F17..F19 and T17, T19 the bearing reactions on M1.
TEST(TractorNewtonEquations, LeftFrontWheelReproducesEquations9To14) {
  const auto& d = tractor();
  const auto& s = *d.symbols;
  ex F11 = s.interaction("K11"), F12 = s.interaction("K12"), F13 = s.interaction("K13");
  ex F17 = s.interaction("left_front_bearing.FX"), F18 = s.interaction("left_front_bearing.FY"),
     F19 = s.interaction("left_front_bearing.FZ");
  ex T17 = s.interaction("left_front_bearing.MX"), T19 = s.interaction("left_front_bearing.MZ");
  auto P = [&](const char* n) { return ex(s.named(n)); };
  auto a = [&](int i) { return ex(s.a(static_cast<size_t>(i - 1))); };
  const auto& bal = d.newton.body_balances.at(0);  // M1 is the first body
  ex M1 = P("M1");
  // (9)  F11 + F17 = M1 (x1'' + (D53+D62) x5'' + (D99+D13+YBAR) x6'')
  EXPECT_TRUE(same(bal[0], F11 + F17 - M1 * (a(1) + (P("D53") + P("D62")) * a(5) + (P("D99") + P("D13") + P("YBAR")) * a(6))));
  // (10) F12 + F18 = M1 (x2'' - D53 x4'' + D51 x6'' - D62 x7'')
  EXPECT_TRUE(same(bal[1], F12 + F18 - M1 * (a(2) - P("D53") * a(4) + P("D51") * a(6) - P("D62") * a(7))));
  // (11) F13 + F19 = M1 (x3'' - YBAR x4'' - D51 x5'' - (D99+D13) x7'')
  EXPECT_TRUE(same(bal[2], F13 + F19 - M1 * (a(3) - P("YBAR") * a(4) - P("D51") * a(5) - (P("D99") + P("D13")) * a(7))));
  // (12) -F12 D14 + F19 D13 + T17 = J1X x7''
  EXPECT_TRUE(same(bal[3], -F12 * P("D14") + F19 * P("D13") + T17 - P("J1X") * a(7)));
  // (13) F11 D14 = J1Y x8''
  EXPECT_TRUE(same(bal[4], F11 * P("D14") - P("J1Y") * a(8)));
  // (14) -F17 D13 + T19 = J1Z x6''
  EXPECT_TRUE(same(bal[5], -F17 * P("D13") + T19 - P("J1Z") * a(6)));
}

// --- Injected inconsistencies ------------------------------------------------------------------

std::string tractor_variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read_file(source_path("models/tractor.toml"));
  size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  auto dir = scratch_dir(name);
  return write_file(dir / "tractor.toml", text);
}

TEST(InjectedInconsistency, WrongLeverArmIsCaughtAndPinpointed) {
  // The left front tyre contact 1.12 ft below the wheel's G becomes D13 = 0.25 ft.
  std::string model = tractor_variant("lever", "contact = [0, 0, \"D14\"]", "contact = [0, 0, \"D13\"]");
  CliResult r = run({"check", model});
  EXPECT_EQ(r.code, eomc::exit_check_failed);
  EXPECT_NE(r.out.find("the routes DIFFER"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("element 'K11'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("every item above uses point 'M1.contact': check its position"), std::string::npos) << r.out;
  // The x8 term of the x1 equation: C11*D14 by Lagrange (eq 113), C11*D13 by the wrong lever arm.
  EXPECT_NE(r.out.find("C(x1, x8): equation of x1, term in x8"), std::string::npos) << r.out;
  // print refuses the model.
  CliResult p = run({"print", model});
  EXPECT_EQ(p.code, eomc::exit_check_failed);
  EXPECT_EQ(p.out, "");
  EXPECT_NE(p.err.find("the two routes disagree"), std::string::npos) << p.err;
  // ... unless told to skip the check, which it says loudly.
  CliResult skipped = run({"print", model, "--skip-check"});
  EXPECT_EQ(skipped.code, 0);
  EXPECT_NE(skipped.err.find("warning: --skip-check"), std::string::npos);
}

TEST(InjectedInconsistency, WrongTermInABodyMotionIsCaught) {
  // M1's X translation loses its D13*x6 term.
  std::string model = tractor_variant("motion", "\"x1 + (D53+D62)*x5 + (YBAR+D99+D13)*x6\", \"x2 - D53*x4",
                                      "\"x1 + (D53+D62)*x5 + (YBAR+D99)*x6\", \"x2 - D53*x4");
  CliResult r = run({"check", model});
  EXPECT_EQ(r.code, eomc::exit_check_failed);
  EXPECT_NE(r.out.find("'left_front_bearing' (line"), std::string::npos) << r.out;
  size_t v = r.out.find("violate it in FX by ");
  ASSERT_NE(v, std::string::npos) << r.out;
  std::string motion = r.out.substr(v + 20, r.out.find('\n', v) - v - 20);
  EXPECT_TRUE(motion == "-x6*D13" || motion == "-D13*x6") << motion;  // factor order follows GiNaC hashing
  EXPECT_NE(r.out.find("every item above involves body 'M1': check its translation and rotation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("C(x1, x6): equation of x1, term in x6"), std::string::npos) << r.out;
}

TEST(InjectedInconsistency, WrongSectionDeflectionIsCaught) {
  // Eq 57 with x̄ read as D57 (an OCR slip) in the left inner section's vertical deflection.
  std::string model = tractor_variant("section", "- XBAR*x5 + x10 + D33*x26", "- D57*x5 + x10 + D33*x26");
  CliResult r = run({"check", model});
  EXPECT_EQ(r.code, eomc::exit_check_failed);
  EXPECT_NE(r.out.find("element 'axle_left_inner'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tip displacement along Z"), std::string::npos) << r.out;
}

// --- Small models: both routes against the hand result -----------------------------------------

TEST(SmallModelsNewton, QuarterCarNewtonMatchesHand) {
  auto d = eomc::derive_model_file(data_path("models/quarter_car.toml"));
  const auto& s = *d.symbols;
  ex ks = s.named("ks"), kt = s.named("kt"), cs = s.named("cs"), ms = s.named("ms"), mu = s.named("mu");
  const auto& N = d.newton.system;
  EXPECT_TRUE(same(N.M(0, 0), ms));
  EXPECT_TRUE(same(N.M(1, 1), mu));
  EXPECT_TRUE(same(N.K(1, 1), ks + kt));
  EXPECT_TRUE(same(N.K(0, 1), -ks));
  EXPECT_TRUE(same(N.C(0, 0), cs));
  EXPECT_TRUE(same(N.B_road(1, 0), kt));
  EXPECT_TRUE(eomc::check(d).identical());
}

TEST(SmallModelsNewton, CantileverNewtonUsesTheComplianceForm) {
  auto d = eomc::derive_model_file(data_path("models/cantilever_tip_mass.toml"));
  const auto& s = *d.symbols;
  ex EI = s.named("EI"), L = s.named("L"), JG = s.named("JG");
  const auto& K = d.newton.system.K;
  // Inverting the compliance (B1, B2) gives B3, B4.
  EXPECT_TRUE(same(K(0, 0), 12 * EI / pow(L, 3)));
  EXPECT_TRUE(same(K(0, 1), -6 * EI / pow(L, 2)));
  EXPECT_TRUE(same(K(1, 1), 4 * EI / L));
  EXPECT_TRUE(same(K(2, 2), JG / L));
  EXPECT_TRUE(eomc::check(d).identical());
}

TEST(SmallModelsNewton, BarLoadAtAnOffsetPointByLeverArm) {
  auto d = eomc::derive_model_file(data_path("models/bar_on_two_springs.toml"));
  const auto& s = *d.symbols;
  ex c = s.named("c"), a = s.named("a"), b = s.named("b"), k1 = s.named("k1"), k2 = s.named("k2");
  EXPECT_TRUE(same(d.newton.system.B_load(1, 0), -c));
  EXPECT_TRUE(same(d.newton.system.K(0, 1), -k1 * a + k2 * b));
  EXPECT_TRUE(eomc::check(d).identical());
}

TEST(CheckCommand, TractorReportsIdenticalAndExitsZero) {
  CliResult r = run({"check", source_path("models/tractor.toml")});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("29 coordinates, 81 interaction forces and moments"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3654 entries"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("result:   identical"), std::string::npos) << r.out;
}

TEST(CheckCommand, OverridesMustNameAParameter) {
  CliResult r = run({"check", source_path("models/tractor.toml"), "--set", "KA1=3"});
  EXPECT_EQ(r.code, eomc::exit_usage);
  EXPECT_NE(r.err.find("cannot set 'KA1'"), std::string::npos) << r.err;
  CliResult bad = run({"check", source_path("models/tractor.toml"), "--set", "EI=lots"});
  EXPECT_EQ(bad.code, eomc::exit_usage);
}

}  // namespace

namespace {

// Two masses joined by a massless section: the hand result is T^T Kc T with the section's tip
// deflection w = zB - zA - L thA and slope th = thB - thA (the root's rigid extension by L along
// +Y moves by zA + L thA), Kc = [[12EI/L^3, -6EI/L^2], [-6EI/L^2, 4EI/L]] (Appendix B).
TEST(SmallModelsNewton, TwoMassesOnASectionMatchHandByBothRoutes) {
  using namespace eomc::testing;
  auto d = eomc::derive_model_file(data_path("models/two_masses_on_a_section.toml"));
  const auto& s = *d.symbols;
  GiNaC::ex EI = s.named("EI"), L = s.named("L"), kA = s.named("kA"), kT = s.named("kT");
  GiNaC::matrix T{{-1, -L, 1, 0}, {0, -1, 0, 1}};
  GiNaC::matrix Kc{{12 * EI / pow(L, 3), -6 * EI / pow(L, 2)}, {-6 * EI / pow(L, 2), 4 * EI / L}};
  GiNaC::matrix hand = T.transpose().mul(Kc).mul(T);
  hand(0, 0) += kA;
  hand(1, 1) += kT;
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) {
      EXPECT_TRUE(same(d.lagrange.K(i, j), hand(i, j))) << "Lagrange K(" << i << "," << j << ")";
      EXPECT_TRUE(same(d.newton.system.K(i, j), hand(i, j))) << "Newton-Euler K(" << i << "," << j << ")";
    }
  EXPECT_TRUE(eomc::check(d).identical());
  // The section's Newton-Euler system is formed (points, guides): its tip shear is the beam force.
  EXPECT_TRUE(d.newton.full_system);
}

}  // namespace
