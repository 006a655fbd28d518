// Large-motion runs against closed forms and invariants: the pendulum's large-amplitude period
// (complete elliptic integral) and energy, its rod force at release, the spherical pendulum's
// steady conical motion, and the emitted solver equal to the interpreted model.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "analysis/simulation.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc;
using namespace eomc::testing;

std::vector<CaseRun> simulate(const std::string& model, const std::string& scenario_text, bool compile = false) {
  auto dir = scratch_dir("multibody-" + model + (compile ? "-compiled" : ""));
  SimulateRequest req;
  req.model_path = data_path("models/large/" + model + ".toml");
  req.scenario_path = write_file(dir / "s.toml", scenario_text);
  req.compile = compile;
  std::ostringstream err;
  return run_scenario(req, err);
}

size_t column(const CaseRun& r, const std::string& name) {
  auto it = std::find(r.columns.begin(), r.columns.end(), name);
  EXPECT_NE(it, r.columns.end()) << name;
  return 1 + static_cast<size_t>(it - r.columns.begin());
}

TEST(MultibodySimulation, PendulumPeriodAtTwoRadiansIsTheEllipticIntegralsAndEnergyIsKept) {
  const std::string scenario = read_file(data_path("models/large/pendulum_swing.toml"));
  std::vector<CaseRun> runs = simulate("pendulum", scenario);
  ASSERT_EQ(runs.size(), 1u);
  const CaseRun& r = runs[0];
  const size_t th = column(r, "th"), w = column(r, "th_dot"), E = column(r, "energy.total");
  // Downward zero crossings of th, located by cubic Hermite interpolation on (th, th') samples.
  std::vector<double> crossings;
  for (size_t i = 1; i < r.rows.size(); ++i) {
    const auto &a = r.rows[i - 1], &b = r.rows[i];
    if (!(a[th] > 0 && b[th] <= 0)) continue;
    double h = b[0] - a[0], lo = 0, hi = 1;
    auto p = [&](double s) {  // Hermite basis on [a, b]
      double s2 = s * s, s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * a[th] + (s3 - 2 * s2 + s) * h * a[w] + (-2 * s3 + 3 * s2) * b[th] + (s3 - s2) * h * b[w];
    };
    for (int k = 0; k < 60; ++k) {
      double mid = (lo + hi) / 2;
      (p(mid) > 0 ? lo : hi) = mid;
    }
    crossings.push_back(a[0] + h * (lo + hi) / 2);
  }
  ASSERT_GE(crossings.size(), 5u);
  // T = 4 sqrt(l/g) K(k), k = sin(theta0/2) = sin(1); l = 0.5 m, g = 9.81 m/s^2.
  const double T = 4 * std::sqrt(0.5 / 9.81) * std::comp_ellint_1(std::sin(1.0));
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(measured / T, 1.0, 1e-8) << measured << " vs " << T;
  // Energy: released at rest from 2 rad, with the potential measured from the reference
  // configuration (hanging): E = m g l (1 - cos 2).
  const double E0 = 1.0 * 9.81 * 0.5 * (1 - std::cos(2.0));
  for (const auto& row : r.rows) ASSERT_NEAR(row[E] / E0, 1.0, 1e-9) << "t = " << row[0];
  // The rod's pull on the bob at release (at rest, no centripetal term): T = m g cos 2 along the
  // rod, whose vertical part is m g cos^2 2 (the joint's reaction on its child).
  EXPECT_NEAR(r.rows[0][column(r, "hinge.FY")], 9.81 * std::cos(2.0) * std::cos(2.0), 1e-9);
  // And the bob where the angle puts it.
  EXPECT_NEAR(r.rows[0][column(r, "bob.x")], 0.5 * std::sin(2.0), 1e-12);
  EXPECT_NEAR(r.rows[0][column(r, "bob.y")], -0.5 * std::cos(2.0), 1e-12);
}

TEST(MultibodySimulation, SphericalPendulumPrecessesSteadilyAtTheConicalRate) {
  // A symmetric bar on a ball joint, tilted by alpha from the downward vertical and turning
  // rigidly about the vertical at Omega: steady when m g d = Omega^2 cos(alpha) (I1 - I3), with d = l/2,
  // I1 = m l^2/12 + m r^2/4 + m d^2 about the pivot, I3 = m r^2/2 (the heavy symmetric top's
  // steady precession, hanging, without spin relative to the precessing frame).
  const double m = 2.0, l = 1.2, r = 0.05, g = 9.81, d = l / 2, alpha = 0.6;
  const double I1 = m * l * l / 12 + m * r * r / 4 + m * d * d, I3 = m * r * r / 2;
  const double Omega = std::sqrt(m * g * d / ((I1 - I3) * std::cos(alpha)));
  std::string scenario = fmt::format(R"S([scenario]
duration = 3.0
step = 0.001
method = "dopri5"
rtol = 1e-11
atol = 1e-13
outputs = ["psi", "phi", "theta", "psi_dot", "energy.total"]

[initial]
phi = {}
psi_dot = {}
)S", alpha, Omega);
  std::vector<CaseRun> runs = simulate("spherical_pendulum", scenario);
  const CaseRun& run = runs.at(0);
  const size_t phi = column(run, "phi"), theta = column(run, "theta"), psi = column(run, "psi"), rate = column(run, "psi_dot");
  for (const auto& row : run.rows) {
    ASSERT_NEAR(row[phi], alpha, 1e-8) << "t = " << row[0];
    ASSERT_NEAR(row[theta], 0, 1e-8) << "t = " << row[0];
    ASSERT_NEAR(row[rate], Omega, 1e-7) << "t = " << row[0];
    ASSERT_NEAR(row[psi], Omega * row[0], 1e-7) << "t = " << row[0];
  }
  // A slightly faster turn is not steady: the tilt grows (the test can tell).
  scenario.replace(scenario.find(fmt::format("psi_dot = {}", Omega)), fmt::format("psi_dot = {}", Omega).size(),
                   fmt::format("psi_dot = {}", 1.05 * Omega));
  const CaseRun fast = simulate("spherical_pendulum", scenario).at(0);
  double max_tilt = 0;
  for (const auto& row : fast.rows) max_tilt = std::max(max_tilt, row[phi]);
  EXPECT_GT(max_tilt, alpha + 0.01);
}

TEST(MultibodySimulation, FreeBodyKeepsItsEnergyAndStopsAtItsEulerSingularity) {
  // Torque-free tumbling (J1 < J2 < J3, rates about all three axes): the energy is conserved.
  const std::string tumble = R"S([scenario]
duration = 2.0
step = 0.001
method = "dopri5"
rtol = 1e-12
atol = 1e-14
outputs = ["pitch", "energy.total"]

[initial]
x_dot = 0.3
roll_dot = 0.4
pitch_dot = 0.2
yaw_dot = 2.0
)S";
  const CaseRun r = simulate("free_body", tumble).at(0);
  const size_t E = column(r, "energy.total");
  for (const auto& row : r.rows) ASSERT_NEAR(row[E] / r.rows[0][E], 1.0, 1e-10) << "t = " << row[0];
  // Pitching steadily at 1 rad/s, the ZYX sequence reaches pitch = 90° at t = pi/2: the run stops
  // there, naming the joint, the sequence and the angle, at the located time.
  auto dir = scratch_dir("multibody-singular");
  const std::string scenario = write_file(dir / "s.toml", R"S([scenario]
duration = 3.0
method = "dopri5"
outputs = ["pitch"]

[initial]
pitch_dot = 1.0
)S");
  CliResult c = run({"simulate", data_path("models/large/free_body.toml"), scenario, "-o", (dir / "out").string()});
  EXPECT_EQ(c.code, 6) << c.out << c.err;
  EXPECT_NE(c.err.find("joint 'six_dof': its Euler sequence ZYX reached its singularity (pitch = ±90°) at t = 1.5707963"), std::string::npos)
      << c.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "nominal.csv"));
}

TEST(MultibodySimulation, EmittedSolverEqualsTheInterpretedModel) {
  const std::string scenario = R"S([scenario]
duration = 1.0
step = 0.001
method = "dopri5"
rtol = 1e-10
atol = 1e-12
outputs = ["th1", "th2", "tie.tension", "energy.total", "shoulder.FX"]

[initial]
th1 = 1.0
th2_dot = -2.0

[inputs]
F = { expr = "3*sin(5*t)", from = 0.0, to = 0.5 }
)S";
  const CaseRun a = simulate("double_pendulum_spring", scenario).at(0);
  const CaseRun b = simulate("double_pendulum_spring", scenario, true).at(0);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  double worst = 0;
  for (size_t i = 0; i < a.rows.size(); ++i)
    for (size_t j = 1; j < a.rows[i].size(); ++j) worst = std::max(worst, std::fabs(a.rows[i][j] - b.rows[i][j]) / (1 + std::fabs(a.rows[i][j])));
  EXPECT_LT(worst, 1e-9);
  EXPECT_NE(b.method.find("emitted solver"), std::string::npos) << b.method;
}

}  // namespace
