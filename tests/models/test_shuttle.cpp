// The shuttle booster/orbiter model, all tanks empty (report Table V.A): natural frequencies,
// rigid-body modes coupled and uncoupled, both routes identical. Then the liquid case (brief
// T 3, 4.9; tests/data/shuttle_liquid_frequencies.md): filled tanks against Figure 6 and
// Tables V.D/V.E, slosh frequencies, continuity across the h/D = 1.0408 transition and the
// small-level limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>

#include "derive/solve.hpp"
#include "model/symbols.hpp"

#include "check/check_derivation.hpp"
#include "analysis/modes.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

struct TableMode {
  double report_hz;  // Table V.A, theoretical column, all tanks empty, coupled
  double tolerance;  // relative, as achieved with the brief's reference parameters
  const char* why;
};

// The tolerances are what the brief's reference set achieves (tests/data/shuttle_empty_frequencies.md),
// not targets: the three wide ones follow parameters the brief marks assumed or ambiguous.
const TableMode kTableVA[] = {
    {23.2, 0.040, "torsional coupling: the backstrap coupling position d = 5.0 is ambiguous (AS = 4.375 gives 22.8)"},
    {105, 0.090, "lateral coupling: set by K(7) and the assumed strongback EJ (the calibrated set gives 106.5)"},
    {221, 0.005, "Booster bending"},
    {355, 0.015, "longitudinal coupling"},
    {417, 0.005, "Orbiter bending"},
    {463, 0.020, "Booster-Orbiter bending"},
    {649, 0.045, "M1 rotation: J1's exponent is garbled and S1..S4 are not printed (S = 1e7 gives 642)"},
    {659, 0.025, ""},
    {815, 0.015, ""},
    {863, 0.015, ""},
};

TEST(ShuttleEmpty, BothRoutesIdentical) {
  auto d = eomc::derive_model_file(source_path("models/shuttle.toml"));
  EXPECT_EQ(d.solved.coordinates.size(), 24u) << "24 dynamic coordinates";
  EXPECT_EQ(d.solved.condensed.size(), 14u) << "14 constraint coordinates condensed (eqs 25-29)";
  EXPECT_TRUE(eomc::check(d).identical());
}

TEST(ShuttleEmpty, TableVAFrequenciesAndThreeRigidBodyModes) {
  auto d = eomc::derive_model_file(source_path("models/shuttle.toml"));
  auto r = eomc::analyse_modes(d, 1e-10);
  EXPECT_LT(r.modes.residual, 1e-10);
  ASSERT_EQ(r.modes.zero_modes, 3) << "coupled: two translations and the pitch of the whole vehicle";
  for (size_t k = 0; k < std::size(kTableVA); ++k) {
    double f = r.modes.undamped[3 + k].frequency_hz;
    EXPECT_NEAR(f / kTableVA[k].report_hz, 1.0, kTableVA[k].tolerance)
        << "mode " << k + 1 << ": eomc " << f << " Hz, Table V.A " << kTableVA[k].report_hz << " Hz; " << kTableVA[k].why;
  }
}

TEST(ShuttleEmpty, UncoupledHasSixRigidBodyModes) {
  auto d = eomc::derive_model_file(source_path("models/shuttle.toml"), {{"ES", GiNaC::numeric(0)}});
  auto r = eomc::analyse_modes(d, 1e-10);
  EXPECT_EQ(r.modes.zero_modes, 6) << "Booster and Orbiter each free in two translations and pitch";
}

}  // namespace

namespace {

using namespace eomc::testing;

// Report line 733: "full" tanks are h/l = 0.983.
const char* kFull = "0.983";

std::map<std::string, GiNaC::numeric> levels(const std::string& booster, const std::string& orbiter) {
  return {{"level1", eomc::exact_rational(booster)}, {"level3", eomc::exact_rational(booster)},
          {"level5", eomc::exact_rational(orbiter)}, {"level7", eomc::exact_rational(orbiter)}};
}

eomc::Derivation derive_shuttle(std::map<std::string, GiNaC::numeric> overrides) {
  return eomc::derive_model_file(source_path("models/shuttle.toml"), overrides);
}

bool is_liquid_body(const std::string& body) { return body.starts_with("slosh_") || body.starts_with("liquid"); }

// Share of a mode's kinetic energy in the liquid bodies (vertical, lateral slosh and rigid liquid masses).
double liquid_share(const eomc::ModesReport& r, size_t mode) {
  double share = 0;
  for (size_t b = 0; b < r.bodies.size(); ++b)
    if (is_liquid_body(r.bodies[b])) share += r.energy[mode][b];
  return share;
}

std::vector<double> elastic_hz(const eomc::ModesReport& r) {
  std::vector<double> f;
  for (const auto& m : r.modes.undamped)
    if (!m.zero_mode) f.push_back(m.frequency_hz);
  return f;
}

double value_of(const eomc::Derivation& d, const std::string& name) {
  return eomc::to_double(GiNaC::ex(d.symbols->named(name)).subs(d.symbols->parameter_values()));
}

// Both routes on the full model of Table III (liquid case): 40 dynamic + 22 constraint coordinates.
TEST(ShuttleLiquid, FullTanksTableIIICoordinatesAndBothRoutesIdentical) {
  auto d = derive_shuttle(levels(kFull, kFull));
  EXPECT_EQ(d.solved.coordinates.size(), 40u) << "Table III: X1..X40";
  EXPECT_EQ(d.solved.condensed.size(), 22u) << "Table III / line 423: 22 constraint conditions";
  EXPECT_EQ(d.solved.coordinates[24], "zeta5") << "X25 (MASS(25,25) = MM(5))";
  EXPECT_EQ(d.solved.coordinates[39], "eta3") << "X40 (MASS(40,40) = MTDA(3))";
  EXPECT_TRUE(eomc::check(d).identical());
}

// Half-full tanks (h/D = 0.71-0.73 < 1.0408): every tank in the inverted node order, routes identical.
TEST(ShuttleLiquid, HalfFullTanksInvertedOrderBothRoutesIdentical) {
  auto d = derive_shuttle(levels("0.5", "0.5"));
  for (int tank : {1, 3, 5, 7}) {
    auto has = [&](const std::string& name) {
      return std::any_of(d.model->elements.begin(), d.model->elements.end(), [&](const auto& e) { return e.name == name; });
    };
    EXPECT_TRUE(has(fmt::format("shell{}_b_inv", tank))) << "tank " << tank;
    EXPECT_FALSE(has(fmt::format("shell{}_b", tank))) << "tank " << tank;
    EXPECT_FALSE(has(fmt::format("shell{}", tank))) << "tank " << tank;
  }
  EXPECT_EQ(d.solved.coordinates.size(), 40u);
  EXPECT_TRUE(eomc::check(d).identical());
}

// Line 674: three zero frequencies coupled, six uncoupled -- with liquid as well.
TEST(ShuttleLiquid, ZeroModesThreeCoupledSixUncoupled) {
  auto coupled = eomc::analyse_modes(derive_shuttle(levels(kFull, kFull)), 1e-10);
  EXPECT_LT(coupled.modes.residual, 1e-10);
  EXPECT_EQ(coupled.modes.zero_modes, 3);
  // The liquid coordinates interleave dynamic and massless ones: the body energy shares must
  // still be those of the dynamic coordinates (each mode's shares sum to one).
  for (size_t j = 0; j < coupled.energy.size(); ++j) {
    double sum = 0;
    for (double e : coupled.energy[j]) sum += e;
    EXPECT_NEAR(sum, 1.0, 1e-12) << "mode " << j + 1;
  }
  auto o = levels(kFull, kFull);
  o["ES"] = 0;
  auto uncoupled = eomc::analyse_modes(derive_shuttle(o), 1e-10);
  EXPECT_EQ(uncoupled.modes.zero_modes, 6);
}

// Line 674: "the four calculated sloshing frequencies were in the range of 1 to 3 Hz". They are the
// four lowest elastic modes, carried by the lateral slosh masses. Each lies at or above the
// slosh mass's frequency on a fixed support, sqrt(k~/m~)/2pi (eqs 7, 9: the free vehicle's
// recoil can only raise it) and within 5 % of it: the recoil of the whole vehicle in translation
// alone is sqrt(1 + m~/M_total) - 1 = 1.9 % for the Booster tanks, pitch adds about as much.
TEST(ShuttleLiquid, FourSloshModesBetweenOneAndThreeHz) {
  auto d = derive_shuttle(levels(kFull, kFull));
  auto r = eomc::analyse_modes(d, 1e-10);
  std::vector<double> fixed;
  for (int i : {1, 3, 5, 7})
    fixed.push_back(std::sqrt(value_of(d, fmt::format("kl{}", i)) / value_of(d, fmt::format("ml{}", i))) / (2 * M_PI));
  std::sort(fixed.begin(), fixed.end());
  std::vector<double> f = elastic_hz(r);
  const size_t first = static_cast<size_t>(r.modes.zero_modes);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_GE(f[k], 1.0) << "slosh mode " << k + 1;
    EXPECT_LE(f[k], 3.0) << "slosh mode " << k + 1;
    EXPECT_GE(f[k], fixed[k] * (1 - 1e-3)) << "slosh mode " << k + 1 << " vs fixed-support " << fixed[k];
    EXPECT_LE(f[k], fixed[k] * 1.05) << "slosh mode " << k + 1 << " vs fixed-support " << fixed[k];
    double lateral_slosh = 0;
    for (size_t b = 0; b < r.bodies.size(); ++b)
      if (r.bodies[b].starts_with("slosh_l")) lateral_slosh += r.energy[first + k][b];
    EXPECT_GT(lateral_slosh, 0.9) << "slosh mode " << k + 1 << " is carried by the lateral slosh masses";
  }
  EXPECT_GT(f[4], 5.0) << "the system modes start well above the slosh modes";
}

// Figure 6 (line 704), theory, Orbiter full, c = 7.87: "the two lowest modes, approximately constant
// at 15 Hz and 70 Hz". "15" and "70" are read to their last digit: the tolerance is half of it,
// [14.5, 15.5] and [65, 75] Hz. The first holds at every Booster level; the second at full
// Booster tanks only (it rises to 81 Hz with the Booster empty: see shuttle_liquid_frequencies.md).
TEST(ShuttleLiquid, FigureSixTwoLowestSystemModes) {
  for (const char* booster : {"0", "0.25", "0.5", "0.75", kFull}) {
    auto r = eomc::analyse_modes(derive_shuttle(levels(booster, kFull)), 1e-10);
    std::vector<double> f = elastic_hz(r);
    size_t sloshes = booster == std::string("0") ? 2 : 4;  // empty Booster tanks have no slosh mass
    EXPECT_NEAR(f[sloshes], 15.0, 0.5) << "torsional coupling, Booster level " << booster;
    if (booster == kFull) {
      EXPECT_NEAR(f[sloshes + 1], 70.0, 5.0) << "lateral coupling, all full";
    }
  }
}

// Tables V.D (c = 4.06) and V.E (c = 11.69), all tanks full: EXPERIMENT, not theory. The report
// rates theory against experiment by its agreement index (line 676): good within 10 %, fair within
// 20 %; its own theory for mode 2 (lateral coupling) is ~70 Hz (Figure 6) against 121/124 Hz
// measured, so mode 2 is compared with Figure 6 above, not here. Modes are matched in order.
struct Measured {
  const char* c;
  std::vector<double> hz;
};

TEST(ShuttleLiquid, TablesVDAndVEExperimentWithinTheReportsAgreementIndex) {
  const Measured tables[] = {{"4.06", {15.5, 121, 171, 191, 216, 300, 310, 416, 458, 476}},
                             {"11.69", {15.2, 124, 173, 190, 221, 299, 312}}};
  for (const auto& t : tables) {
    auto o = levels(kFull, kFull);
    o["c"] = eomc::exact_rational(t.c);
    auto r = eomc::analyse_modes(derive_shuttle(o), 1e-10);
    std::vector<double> f = elastic_hz(r);
    for (size_t k = 0; k < t.hz.size(); ++k) {
      if (k == 1) continue;  // lateral coupling: the report's theory is 70 Hz (Figure 6), not 121
      double tol = k < 7 ? 0.10 : 0.20;  // good for the first seven, fair above ("discrepancies become quite large")
      EXPECT_NEAR(f[4 + k] / t.hz[k], 1.0, tol) << "c = " << t.c << ", mode " << k + 1 << ": eomc " << f[4 + k] << " Hz, measured " << t.hz[k];
    }
  }
}

// Line 637: "continuity in the computed frequencies ... must be maintained across this transition
// point" (h~ = h* at h/D = 1.0408, where the shell-beam node order swaps). All four tanks at
// h/D = t (1 - delta) (inverted order) and t (1 + delta) (regular order), delta = 1e-3: the jump
// across t must be no larger than the change over the same interval 2 delta on one side, from
// t (1 + delta) to t (1 + 3 delta), times 1.25 (a smooth f gives a ratio 1 + O(delta f''/f')),
// plus 1e-9 relative for modes that do not depend on the level.
TEST(ShuttleLiquid, FrequenciesContinuousAcrossTheTransition) {
  double u = 2;  // tanh(u) = u/2 with u = 0.92 h/R (h~ = h/2, eq. 10): Newton's method
  for (int i = 0; i < 50; ++i) u -= (std::tanh(u) - u / 2) / (1 / (std::cosh(u) * std::cosh(u)) - 0.5);
  const double t = u / 1.84;  // h/D
  EXPECT_NEAR(t, 1.0408, 5e-5) << "brief T 4.9";
  auto at = [&](double factor, bool expect_regular) {
    std::map<std::string, GiNaC::numeric> o;
    for (auto [tank, D, l] : {std::tuple{1, 10.0, 14.5}, {3, 10.0, 14.5}, {5, 6.0, 8.5}, {7, 6.0, 8.5}})
      o[fmt::format("level{}", tank)] = eomc::exact_rational(fmt::format("{:.15f}", t * factor * D / l));
    auto d = derive_shuttle(o);
    bool regular = false, inverted = false;
    for (const auto& e : d.model->elements) {
      regular = regular || e.name == "shell1_b";
      inverted = inverted || e.name == "shell1_b_inv";
    }
    EXPECT_EQ(regular, expect_regular);
    EXPECT_EQ(inverted, !expect_regular);
    return elastic_hz(eomc::analyse_modes(d, 1e-10));
  };
  const double delta = 1e-3;
  auto below = at(1 - delta, false), above = at(1 + delta, true), further = at(1 + 3 * delta, true);
  ASSERT_EQ(below.size(), above.size());
  for (size_t k = 0; k < below.size(); ++k) {
    double jump = std::fabs(below[k] - above[k]), slope = std::fabs(further[k] - above[k]);
    EXPECT_LE(jump, 1.25 * slope + 1e-9 * above[k]) << "mode " << k + 1 << ": " << below[k] << " | " << above[k] << " -> " << further[k];
  }
}

// Line 637: "the general system of equations ... must predict frequencies compatible with the
// empty-tank results for small, but nonzero liquid levels". Modes are matched by kinetic energy:
// a mode with more than half of it in the liquid bodies is a liquid mode (lateral slosh near 0.5 Hz,
// vertical slosh and the rigid liquid masses on their short stiff segments above 2 kHz); the others
// must be exactly the 21 elastic modes of the empty case, in order. Tolerance: the liquid adds the
// mass m_T of each tank, at most a fraction mu = max m_T,i / min(M_i, M_i+1) of a neighbouring mass
// element; by the Rayleigh quotient a frequency then drops by at most 1 - 1/sqrt(1 + mu). And the
// error is first order in the level: halving it must at least nearly halve the largest deviation.
TEST(ShuttleLiquid, SmallLevelsApproachTheEmptyCase) {
  auto empty = elastic_hz(eomc::analyse_modes(derive_shuttle({}), 1e-10));
  ASSERT_EQ(empty.size(), 21u);
  std::map<std::string, double> worst;
  for (const char* level : {"0.02", "0.01"}) {
    auto d = derive_shuttle(levels(level, level));
    double mu = 0;
    for (auto [tank, lower, upper] : {std::tuple{1, "M1", "M2"}, {3, "M3", "M4"}, {5, "M5", "M6"}, {7, "M7", "M8"}})
      mu = std::max(mu, value_of(d, fmt::format("mT{}", tank)) / std::min(value_of(d, lower), value_of(d, upper)));
    const double bound = 1 - 1 / std::sqrt(1 + mu);
    auto r = eomc::analyse_modes(d, 1e-10);
    std::vector<double> structural;
    for (size_t j = 0; j < r.modes.undamped.size(); ++j)
      if (!r.modes.undamped[j].zero_mode && liquid_share(r, j) < 0.5) structural.push_back(r.modes.undamped[j].frequency_hz);
    ASSERT_EQ(structural.size(), empty.size()) << "level " << level;
    for (size_t k = 0; k < empty.size(); ++k) {
      double dev = structural[k] / empty[k] - 1;
      EXPECT_LE(std::fabs(dev), bound) << "level " << level << ", mode " << k + 1 << ": " << structural[k] << " vs empty " << empty[k];
      worst[level] = std::max(worst[level], std::fabs(dev));
    }
  }
  EXPECT_LT(worst["0.01"], 0.6 * worst["0.02"]) << "first order in the level";
}

// The empty case stays the default (levels 0): the liquid items are all dropped.
TEST(ShuttleLiquid, LevelZeroIsTheEmptyTopology) {
  auto d = derive_shuttle({});
  EXPECT_EQ(d.model->coordinates.size(), 38u);
  EXPECT_EQ(d.model->bodies.size(), 8u);
  EXPECT_EQ(d.model->elements.size(), 34u) << "topology.md section 7";
}

// A negative level is refused (it would otherwise drop both the empty and the filled shell of the tank).
TEST(ShuttleLiquid, NegativeLevelIsAModelError) {
  CliResult r = run({"modes", source_path("models/shuttle.toml"), "--set", "level3=-0.1", "--skip-check"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error: derived parameter 'Iq3' = 'besselI1(xq3)/(xq3*besselI0(xq3))' cannot be evaluated at the parameter "
                      "values: besselI0 is not defined there ('xq3' is -5.41654; "),
            std::string::npos)
      << r.err;
}

// The tank cases of models/shuttle/tanks.toml in one run: every filled tank adds 4 dynamic
// coordinates (zeta, eta, xi, alpha; Table III), so 24 empty, 24 + 2 x 4 with the Orbiter full,
// 24 + 4 x 4 = 40 all full; 3 rigid-body modes each (coupled).
TEST(ShuttleLiquid, TankCasesScenarioRunsEveryCase) {
  CliResult r = run({"modes", source_path("models/shuttle.toml"), source_path("models/shuttle/tanks.toml"), "--skip-check"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* head : {"[empty]: 24 coordinates, 3 zero mode(s)", "[full]: 40 coordinates, 3 zero mode(s)",
                           "[orbiter_full]: 32 coordinates, 3 zero mode(s)"})
    EXPECT_NE(r.out.find(head), std::string::npos) << head;
}

}  // namespace
