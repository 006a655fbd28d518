// Modal analysis: residuals for every model, closed forms for small ones, zero modes, and the
// tractor's modes against its stability limit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "check/check_derivation.hpp"
#include "analysis/modes.hpp"
#include "derive/solve.hpp"
#include "eomc/stability.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

class EveryModel : public ::testing::TestWithParam<const char*> {};

// K V = M V Lambda (Eigen's eigensolver tests use the same residual), and V^T M V = I.
TEST_P(EveryModel, ModesSatisfyTheEigenproblem) {
  std::string path = std::string(GetParam()).find('/') == std::string::npos ? data_path(std::string("models/") + GetParam())
                                                                            : source_path(GetParam());
  auto d = eomc::derive_model_file(path);
  auto r = eomc::analyse_modes(d, 1e-10);
  Eigen::MatrixXd M = eomc::to_eigen(d.solved.M), K = eomc::to_eigen(d.solved.K);
  EXPECT_LT(r.modes.residual, 1e-10);
  for (size_t i = 0; i < r.modes.undamped.size(); ++i) {
    const auto& vi = r.modes.undamped[i].shape;
    for (size_t j = 0; j < r.modes.undamped.size(); ++j)
      EXPECT_NEAR(vi.dot(M * r.modes.undamped[j].shape), i == j ? 1.0 : 0.0, 1e-9);
    double sum = 0;
    for (double e : r.energy[i]) sum += e;
    EXPECT_NEAR(sum, 1.0, 1e-12) << "kinetic energy shares of mode " << i + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel,
                         ::testing::Values("models/tractor.toml", "quarter_car.toml", "cantilever_tip_mass.toml", "bar_on_two_springs.toml",
                                           "two_masses_free.toml", "models/shuttle.toml", "series_springs.toml", "models/tram.toml",
                                           "hinged_bars.toml"),
                         [](const auto& info) { return std::filesystem::path(info.param).stem().string(); });

TEST(QuarterCarModes, ClosedFormFrequencies) {
  auto d = eomc::derive_model_file(data_path("models/quarter_car.toml"));
  auto r = eomc::analyse_modes(d, 1e-10);
  // ms mu w^4 - (ms (ks + kt) + mu ks) w^2 + ks kt = 0 with ms 250, mu 40, ks 16000, kt 160000.
  const double ms = 250, mu = 40, ks = 16000, kt = 160000;
  const double b = ms * (ks + kt) + mu * ks, disc = std::sqrt(b * b - 4 * ms * mu * ks * kt);
  EXPECT_NEAR(r.modes.undamped[0].eigenvalue, (b - disc) / (2 * ms * mu), 1e-8 * b / (ms * mu));
  EXPECT_NEAR(r.modes.undamped[1].eigenvalue, (b + disc) / (2 * ms * mu), 1e-8 * b / (ms * mu));
  // The body mode is the body's, the wheel-hop mode the wheel's.
  EXPECT_GT(r.energy[0][0], 0.9);
  EXPECT_GT(r.energy[1][1], 0.9);
  // Damped: each eigenvalue solves det(l^2 M + l C + K) = 0.
  Eigen::MatrixXd M = eomc::to_eigen(d.solved.M), C = eomc::to_eigen(d.solved.C), K = eomc::to_eigen(d.solved.K);
  for (const auto& m : r.modes.damped) {
    std::complex<double> l = m.eigenvalue;
    Eigen::MatrixXcd P = l * l * M.cast<std::complex<double>>() + l * C.cast<std::complex<double>>() + K.cast<std::complex<double>>();
    EXPECT_LT(std::abs(P.determinant()) / (K.norm() * K.norm()), 1e-10);
    EXPECT_NEAR(m.damping_ratio, -l.real() / std::abs(l), 1e-15);
  }
}

TEST(FreeMasses, OneRigidBodyModeWithTheStatedTolerance) {
  auto d = eomc::derive_model_file(data_path("models/two_masses_free.toml"));
  auto r = eomc::analyse_modes(d, 1e-10);
  EXPECT_EQ(r.modes.zero_modes, 1);
  EXPECT_TRUE(r.modes.undamped[0].zero_mode);
  EXPECT_EQ(r.modes.undamped[0].frequency_hz, 0.0);
  // The elastic mode: w^2 = k (m1 + m2) / (m1 m2) = 600 * 5 / 6 = 500.
  EXPECT_NEAR(r.modes.undamped[1].eigenvalue, 500.0, 1e-9);
  // Rigid-body mode: both masses move together.
  EXPECT_NEAR(r.modes.undamped[0].shape[0], r.modes.undamped[0].shape[1], 1e-9);
}

TEST(TractorModes, FastestModeIsTheStabilityLimitsEigenvalue) {
  // The modal analysis and the explicit methods' stability analysis must see the same spectrum.
  for (int factor : {1, 10}) {
    auto d = eomc::derive_model_file(source_path("models/tractor.toml"),
                                     {{"EI", GiNaC::numeric(1330000 * factor)}, {"JG", GiNaC::numeric(1060000 * factor)}});
    auto r = eomc::analyse_modes(d, 1e-10);
    EXPECT_EQ(r.modes.zero_modes, 0) << "every coordinate is held by tyres or axle sections";
    ASSERT_EQ(r.modes.damped.size(), 29u) << "29 underdamped pairs";
    Eigen::MatrixXd G = eomc::to_eigen(d.solved.G);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(58, 58);
    A.topRightCorner(29, 29).setIdentity();
    A.bottomRows(29) = G.leftCols(58);
    double fastest = eomc::rt::rk4_step_limit(A).max_eigenvalue_magnitude;
    EXPECT_NEAR(2 * M_PI * r.modes.damped.back().natural_hz, fastest, 1e-6 * fastest);
    for (const auto& m : r.modes.damped) {
      EXPECT_GT(m.damping_ratio, 0.0);
      EXPECT_LT(m.damping_ratio, 1.0);
    }
  }
}

TEST(ModesCommand, WritesTablesCsvAndJsonPerCase) {
  auto dir = scratch_dir("modes");
  CliResult r = run({"modes", source_path("models/tractor.toml"), source_path("models/tractor/bump.toml"), "-o", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("models/tractor.toml [soft]: 29 coordinates, 0 zero mode(s)"), std::string::npos) << r.out.substr(0, 300);
  EXPECT_NE(r.out.find("[soft]"), std::string::npos);
  EXPECT_NE(r.out.find("[stiff]"), std::string::npos);
  auto soft = nlohmann::json::parse(read_file((dir / "modes_soft.json").string()));
  auto stiff = nlohmann::json::parse(read_file((dir / "modes_stiff.json").string()));
  ASSERT_EQ(soft["undamped"].size(), 29u);
  EXPECT_EQ(soft["coordinates"][9], "x10");
  // Stiffer axles raise the axle bending modes: the highest by about sqrt(10) (the tyres do not
  // carry those modes).
  double top_soft = soft["undamped"][28]["frequency_hz"], top_stiff = stiff["undamped"][28]["frequency_hz"];
  EXPECT_GT(top_stiff / top_soft, 2.5);
  EXPECT_LT(top_stiff / top_soft, std::sqrt(10.0) + 1e-6);
  std::string csv = read_file((dir / "modes_soft.csv").string());
  EXPECT_EQ(csv.substr(0, 40), "mode,frequency_hz,eigenvalue,zero_mode,v");
}

}  // namespace

namespace {

using namespace eomc::testing;

TEST(MasslessCoordinates, StaticCondensationGivesTheSeriesStiffness) {
  auto d = eomc::derive_model_file(data_path("models/series_springs.toml"));
  ASSERT_EQ(d.solved.coordinates, std::vector<std::string>{"x"});
  ASSERT_EQ(d.solved.condensed, std::vector<std::string>{"u"});
  // k_eq = k1 k2 / (k1 + k2) = 3000 * 6000 / 9000 = 2000; x'' = -(2000 x + 20 x' - F) / 5.
  EXPECT_TRUE(same(d.solved.K(0, 0), 2000));
  EXPECT_TRUE(same(d.solved.G(0, d.solved.col_x(0)), -400));
  EXPECT_TRUE(same(d.solved.G(0, d.solved.col_v(0)), -4));
  EXPECT_TRUE(same(d.solved.G(0, d.solved.col_load(0)), GiNaC::numeric(1, 5)));
  auto r = eomc::analyse_modes(d, 1e-10);
  ASSERT_EQ(r.modes.undamped.size(), 1u);
  EXPECT_NEAR(r.modes.undamped[0].eigenvalue, 400.0, 1e-9);
  // Both routes, uncondensed, are identical.
  EXPECT_TRUE(eomc::check(d).identical());
}

TEST(MasslessCoordinates, DampingOnAMasslessCoordinateIsAnError) {
  std::string text = read_file(data_path("models/series_springs.toml"));
  const std::string lower = "deflection = \"u\"\nstiffness = \"k1\"";
  text.replace(text.find(lower), lower.size(), lower + "\ndamping = \"c\"");
  auto dir = scratch_dir("massless-damped");
  CliResult r = run({"print", write_file(dir / "m.toml", text)});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("massless coordinate 'u' carries damping"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("m.toml:15:1: error"), std::string::npos) << r.err;  // the line of u
}

TEST(MasslessCoordinates, AnUnheldMasslessCoordinateIsAnError) {
  std::string text = read_file(data_path("models/series_springs.toml"));
  // Neither spring reaches u any more.
  const std::string lower = "deflection = \"u\"", upper = "deflection = \"x - u\"";
  text.replace(text.find(lower), lower.size(), "deflection = \"x\"");
  text.replace(text.find(upper), upper.size(), "deflection = \"x\"");
  auto dir = scratch_dir("massless-free");
  CliResult r = run({"print", write_file(dir / "m.toml", text)});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("the stiffness among the massless coordinates u is singular"), std::string::npos) << r.err;
}

}  // namespace
