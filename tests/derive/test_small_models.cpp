// Small models with hand-derived matrices: the Lagrange route must match them exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "check/check_derivation.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "model/load_model.hpp"
#include "test_helpers.hpp"

namespace {

using eomc::testing::data_path;
using eomc::testing::same;
using GiNaC::ex;


void expect_matrix(const GiNaC::matrix& got, const std::vector<std::vector<ex>>& want, const char* name) {
  ASSERT_EQ(got.rows(), want.size()) << name;
  for (unsigned i = 0; i < got.rows(); ++i) {
    ASSERT_EQ(got.cols(), want[i].size()) << name;
    for (unsigned j = 0; j < got.cols(); ++j) EXPECT_TRUE(same(got(i, j), want[i][j])) << name << "(" << i << "," << j << ")";
  }
}

TEST(QuarterCar, MatchesHandDerivation) {
  auto d = eomc::derive_model_file(data_path("models/quarter_car.toml"));
  const auto& s = *d.symbols;
  ex ms = s.named("ms"), mu = s.named("mu"), ks = s.named("ks"), kt = s.named("kt"), cs = s.named("cs");
  expect_matrix(d.lagrange.M, {{ms, 0}, {0, mu}}, "M");
  expect_matrix(d.lagrange.C, {{cs, -cs}, {-cs, cs}}, "C");
  expect_matrix(d.lagrange.K, {{ks, -ks}, {-ks, ks + kt}}, "K");
  expect_matrix(d.lagrange.B_road, {{0}, {kt}}, "B_y");
  expect_matrix(d.lagrange.B_road_rate, {{0}, {0}}, "B_ydot");
  // Energies themselves (T, V, F) in closed form.
  ex zs = s.named("zs"), zu = s.named("zu"), zr = s.named("zr");
  ex zs_dot = s.v(0), zu_dot = s.v(1);
  EXPECT_TRUE(same(d.energies.T, ex(1) / 2 * ms * pow(zs_dot, 2) + ex(1) / 2 * mu * pow(zu_dot, 2)));
  EXPECT_TRUE(same(d.energies.V, ex(1) / 2 * ks * pow(zs - zu, 2) + ex(1) / 2 * kt * pow(zu - zr, 2)));
  EXPECT_TRUE(same(d.energies.F, ex(1) / 2 * cs * pow(zs_dot - zu_dot, 2)));
}

TEST(QuarterCar, SolvedAccelerationsAtValues) {
  auto d = eomc::derive_model_file(data_path("models/quarter_car.toml"));
  auto g = d.solved;
  // zs'' = (-ks zs + ks zu - cs zs' + cs zu') / ms with ks = 16000, cs = 1000, ms = 250.
  EXPECT_TRUE(same(g.G(0, g.col_x(0)), -64));
  EXPECT_TRUE(same(g.G(0, g.col_v(1)), 4));
  // zu'' row: kt zr / mu = 160000 / 40.
  EXPECT_TRUE(same(g.G(1, g.col_y(0)), 4000));
  EXPECT_TRUE(same(g.G(1, g.col_x(1)), -(16000 + 160000) / ex(40)));
}

// Cantilever section of length L clamped to ground along +Y, tip mass m with inertia J about X:
// thesis Appendix B (B3, B4) gives K = [[12EI/L^3, -6EI/L^2], [-6EI/L^2, 4EI/L]] on (w, theta).
TEST(CantileverTipMass, MatchesAppendixB) {
  auto d = eomc::derive_model_file(data_path("models/cantilever_tip_mass.toml"));
  const auto& s = *d.symbols;
  ex m = s.named("m"), J = s.named("J"), EI = s.named("EI"), L = s.named("L"), JG = s.named("JG");
  expect_matrix(d.lagrange.M, {{m, 0, 0}, {0, J, 0}, {0, 0, J}}, "M");
  expect_matrix(d.lagrange.K,
                {{12 * EI / pow(L, 3), -6 * EI / pow(L, 2), 0}, {-6 * EI / pow(L, 2), 4 * EI / L, 0}, {0, 0, JG / L}}, "K");
}

// Rigid bar (bounce z, pitch th about Y, Z down) on springs at x = a and x = -b, load F at x = c.
TEST(BarOnTwoSprings, MatchesHandDerivation) {
  auto d = eomc::derive_model_file(data_path("models/bar_on_two_springs.toml"));
  const auto& s = *d.symbols;
  ex m = s.named("m"), J = s.named("J"), k1 = s.named("k1"), k2 = s.named("k2");
  ex a = s.named("a"), b = s.named("b"), c = s.named("c");
  expect_matrix(d.lagrange.M, {{m, 0}, {0, J}}, "M");
  expect_matrix(d.lagrange.K, {{k1 + k2, -k1 * a + k2 * b}, {-k1 * a + k2 * b, k1 * a * a + k2 * b * b}}, "K");
  // Virtual work of F at x = c: the point moves by z - c*th.
  expect_matrix(d.lagrange.B_load, {{1}, {-c}}, "B_F");
}

}  // namespace

namespace {

TEST(ShearBeam, TipComplianceHasTheShearTerm) {
  auto d = eomc::derive_model_file(data_path("models/shear_beam_tip_mass.toml"));
  const auto& s = *d.symbols;
  ex EI = s.named("EI"), L = s.named("L"), beta = s.named("beta");
  // Inverse of the tip block of the Appendix A stiffness: the deflection per unit tip force is
  // L^3/(3 EI) (1 + beta) = L^3/(3EI) + L/(kappa G A), the Timoshenko cantilever.
  GiNaC::matrix Kjj{{d.lagrange.K(0, 0), d.lagrange.K(0, 1)}, {d.lagrange.K(1, 0), d.lagrange.K(1, 1)}};
  EXPECT_TRUE(same(Kjj.inverse()(0, 0), pow(L, 3) / (3 * EI) * (1 + beta)));
  // With the report's dx/ds = -phi the coupling is +6EI/(L^2 N).
  EXPECT_TRUE(same(d.lagrange.K(0, 1), 6 * EI / (pow(L, 2) * (1 + 4 * beta))));
  EXPECT_TRUE(eomc::check(d).identical());
}

TEST(SpecialFunctions, BesselFunctionsInDerivedParameters) {
  auto d = eomc::derive_model_file(data_path("models/shear_beam_tip_mass.toml"));
  auto values = d.symbols->parameter_values();
  // r = I1(x)/(x I0(x)), x = pi R/(2h) = pi/3 (the vertical slosh model, eqs 1-6).
  const double x = M_PI / 3;
  double r = eomc::to_double(values.at(d.symbols->named("r")));
  EXPECT_NEAR(r, std::cyl_bessel_i(1.0, x) / (x * std::cyl_bessel_i(0.0, x)), 1e-14);
  // Independently, the power series I_n(x) = sum (x/2)^(2k+n) / (k! (k+n)!):
  auto series = [](int n, double x) {
    double sum = 0, term = std::pow(x / 2, n) / std::tgamma(n + 1.0);
    for (int k = 0; k < 30; ++k) {
      sum += term;
      term *= (x / 2) * (x / 2) / ((k + 1.0) * (k + 1.0 + n));
    }
    return sum;
  };
  EXPECT_NEAR(r, series(1, x) / (x * series(0, x)), 1e-14);
  EXPECT_NEAR(r, 0.44200283, 1e-8);
}

}  // namespace
