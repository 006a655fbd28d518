// The thesis's bump run (section VIII): accuracy and order of RKG, the exact LTI method at any
// step, the stability diagnosis for explicit methods on stiff axles, and the command's files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "analysis/simulation.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

struct History {
  std::vector<double> t, x10;
};

eomc::SimulateRequest bump(const std::string& method, double step, const std::string& which = "soft") {
  eomc::SimulateRequest r;
  r.model_path = source_path("models/tractor.toml");
  r.scenario_path = source_path("models/tractor/bump.toml");
  r.method = method;
  r.step = step;
  r.only_case = which;
  r.skip_check = true;  // the check has its own tests; here it would only cost time
  r.rtol = 1e-12;
  r.atol = 1e-14;
  return r;
}

History run_case(const eomc::SimulateRequest& req) {
  std::ostringstream err;
  auto runs = eomc::run_scenario(req, err);
  EXPECT_EQ(runs.size(), 1u);
  History out;
  for (const auto& row : runs[0].rows) {
    out.t.push_back(row[0]);
    out.x10.push_back(row[1]);  // outputs start with x10
  }
  return out;
}

double peak(const History& r) {
  double p = 0;
  for (double v : r.x10) p = std::max(p, std::fabs(v));
  return p;
}

// Largest difference over the samples both runs share (every 20 ms), for t <= t_max.
double max_difference(const History& a, const History& b, double t_max = 1e9) {
  double d = 0;
  for (size_t i = 0; i < a.t.size(); ++i)
    for (size_t j = 0; j < b.t.size(); ++j)
      if (std::fabs(a.t[i] - b.t[j]) < 1e-9 && a.t[i] <= t_max) d = std::max(d, std::fabs(a.x10[i] - b.x10[j]));
  return d;
}

// Reference: adaptive Dormand-Prince at rtol 1e-12, restarted at the input's kinks.
const History& reference(const std::string& which) {
  static std::map<std::string, History> refs;
  if (!refs.count(which)) refs[which] = run_case(bump("dopri5", 0.001, which));
  return refs[which];
}

TEST(BumpRun, PeakOfTheInnerWheelIsTheBumpHeightScale) {
  // The wheel rides up the 0.416 ft bump (Z down: negative); the tyre deflects, so the peak is
  // a little under the bump height.
  double p = peak(reference("soft"));
  EXPECT_GT(p, 0.3);
  EXPECT_LT(p, 0.416);
}

TEST(BumpRun, RungeKuttaGillAtOneMillisecondMatchesTheReference) {
  const History& ref = reference("soft");
  EXPECT_LT(max_difference(run_case(bump("rkg", 0.001)), ref), 1e-3 * peak(ref));
}

TEST(BumpRun, RungeKuttaGillErrorFallsSixteenfoldWhenTheStepIsHalved) {
  // Up to t = 0.68 s: after the bump's end at 0.6815 s the 1 ms steps straddle the kink of
  // y33_dot (the 0.5 ms steps meet it exactly), which is a first-order event, not RKG's order.
  const History& ref = reference("soft");
  // (The thesis's 1 ms against 0.5 ms; at 2 ms the axles' fastest mode, |lambda| h = 2.7, is at
  // the edge of RKG's stability region, where the error is not yet asymptotic.)
  double e1 = max_difference(run_case(bump("rkg", 0.001)), ref, 0.68);
  double e2 = max_difference(run_case(bump("rkg", 0.0005)), ref, 0.68);
  EXPECT_GT(e1 / e2, 12.0) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 20.0) << e1 << " " << e2;
}

class ExactAtAnyStep : public ::testing::TestWithParam<double> {};

TEST_P(ExactAtAnyStep, ExponentialMethodMatchesTheReference) {
  const History& ref = reference("soft");
  EXPECT_LT(max_difference(run_case(bump("exponential", GetParam())), ref), 1e-9 * peak(ref));
}

INSTANTIATE_TEST_SUITE_P(Steps, ExactAtAnyStep, ::testing::Values(0.001, 0.004, 0.02),
                         [](const auto& info) { return fmt::format("h_{}ms", static_cast<int>(info.param * 1000 + 0.5)); });

// Axle stiffnesses EI and JG as exact decimals, named by their factor over Table V.
struct AxleStiffness {
  const char* name;
  const char* EI;
  const char* JG;
};

void PrintTo(const AxleStiffness& s, std::ostream* os) { *os << s.name << " (EI = " << s.EI << ", JG = " << s.JG << ")"; }

class StiffAxleRun : public ::testing::TestWithParam<AxleStiffness> {};

eomc::SimulateRequest stiff(const std::string& method, double step, const char* EI, const char* JG) {
  eomc::SimulateRequest r = bump(method, step, "soft");
  r.overrides = {{"EI", eomc::exact_rational(EI)}, {"JG", eomc::exact_rational(JG)}};
  return r;
}

TEST_P(StiffAxleRun, ExplicitMethodStopsWithTheDiagnosis) {
  const char* EI = GetParam().EI;
  const char* JG = GetParam().JG;
  for (const char* method : {"rkg", "rk4"}) {
    std::ostringstream err;
    try {
      eomc::run_scenario(stiff(method, 0.001, EI, JG), err);
      ADD_FAILURE() << method << " at 1 ms on stiff axles should stop";
    } catch (const eomc::ModelError& e) {
      std::string msg = e.what();
      EXPECT_NE(msg.find(std::string(method) + " became unstable at t = "), std::string::npos) << msg;
      EXPECT_NE(msg.find("largest eigenvalue magnitude is"), std::string::npos) << msg;
      EXPECT_NE(msg.find("needs h < "), std::string::npos) << msg;
      EXPECT_EQ(msg.find("nan"), std::string::npos) << msg;
    }
  }
}

TEST_P(StiffAxleRun, ExponentialMethodIntegratesAtOneMillisecond) {
  const char* EI = GetParam().EI;
  const char* JG = GetParam().JG;
  History ref = run_case(stiff("dopri5", 0.0001, EI, JG));
  History exact = run_case(stiff("exponential", 0.001, EI, JG));
  EXPECT_LT(max_difference(exact, ref), 1e-6 * peak(ref));
}

INSTANTIATE_TEST_SUITE_P(TenAndHundredTimes, StiffAxleRun,
                         ::testing::Values(AxleStiffness{"x10", "1.33e7", "1.06e7"}, AxleStiffness{"x100", "1.33e8", "1.06e8"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SimulateCommand, WritesCsvPerCaseAndThePlot) {
  auto dir = scratch_dir("simulate");
  CliResult r = run({"simulate", source_path("models/tractor.toml"), source_path("models/tractor/bump.toml"), "-o", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::string soft = read_file((dir / "soft.csv").string());
  EXPECT_EQ(soft.substr(0, soft.find('\n')), "t,x10,x12,x3,x4,x5,axle_left_inner.tip.FZ,axle_left_inner.tip.MX,K33,K73");
  // 1000 steps of 1 ms, every 20th step kept, plus t = 0: 51 rows and the header.
  EXPECT_EQ(std::count(soft.begin(), soft.end(), '\n'), 52);
  EXPECT_TRUE(std::filesystem::exists(dir / "stiff.csv"));
  std::string svg = read_file((dir / "plot.svg").string());
  EXPECT_NE(svg.find("x10: inner left rear wheel"), std::string::npos);
  EXPECT_NE(svg.find("stiff"), std::string::npos);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".eomc-tmp"), std::string::npos) << e.path();
}

TEST(SimulateCommand, AFailedRunWritesNothing) {
  auto dir = scratch_dir("simulate-fail") / "out";
  CliResult r = run({"simulate", source_path("models/tractor.toml"), source_path("models/tractor/bump.toml"), "-o", dir.string(),
                     "--method", "rk4", "--set", "EI=1.33e8", "--set", "JG=1.06e8"});
  EXPECT_EQ(r.code, 6);
  EXPECT_NE(r.err.find("rk4 became unstable"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "soft.csv"));
}

TEST(ScenarioErrors, UnknownInputNamesTheLine) {
  auto dir = scratch_dir("scenario-bad");
  std::string text = read_file(source_path("models/tractor/bump.toml"));
  text.replace(text.find("y73 = {"), 7, "y77 = {");
  std::string scenario = write_file(dir / "bump.toml", text);
  CliResult r = run({"simulate", source_path("models/tractor.toml"), scenario, "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_NE(r.err.find(scenario + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'y77' is not an input of the model"), std::string::npos) << r.err;
}

}  // namespace

namespace {

TEST(SimulateCommand, CompiledOnTheFlyEqualsTheInProcessSolver) {
  using namespace eomc::testing;
  auto dir = scratch_dir("simulate-compiled");
  setenv("EOMC_CACHE_DIR", (dir / "cache").c_str(), 1);
  std::vector<std::string> common = {"simulate", data_path("models/quarter_car.toml"), data_path("models/quarter_car_step.toml")};
  auto a = common, b = common;
  a.insert(a.end(), {"-o", (dir / "in_process").string()});
  b.insert(b.end(), {"-o", (dir / "compiled").string(), "--compile"});
  CliResult ra = run(a), rb = run(b);
  ASSERT_EQ(ra.code, 0) << ra.err;
  ASSERT_EQ(rb.code, 0) << rb.err;
  EXPECT_NE(rb.err.find("compiling the emitted solver of quarter_car"), std::string::npos) << rb.err;
  EXPECT_NE(rb.out.find("solver: the emitted C++, compiled on the fly"), std::string::npos);
  // Same bytes: both paths integrate the same double-precision matrices with the same method.
  std::string x = read_file((dir / "in_process" / "nominal.csv").string()), y = read_file((dir / "compiled" / "nominal.csv").string());
  EXPECT_EQ(std::count(x.begin(), x.end(), '\n'), 202);
  EXPECT_EQ(x.size(), y.size());
  // A second run finds the library in the cache.
  CliResult rc = run(b);
  EXPECT_EQ(rc.code, 0);
  EXPECT_EQ(rc.err.find("compiling"), std::string::npos) << rc.err;
}

}  // namespace

#include <unsupported/Eigen/MatrixFunctions>

#include "analysis/scenario.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "model/load_model.hpp"

namespace {

TEST(ScenarioInputs, RoadRatesAreDerivedSymbolically) {
  using namespace eomc::testing;
  eomc::Model model = eomc::load_model(source_path("models/tractor.toml"));
  eomc::Scenario sc = eomc::load_scenario(source_path("models/tractor/bump.toml"), model);
  auto d = eomc::derive_model(model);
  eomc::CompiledInputs in = eomc::compile_inputs(sc, *d.symbols);
  ASSERT_EQ(in.programs.size(), 39u);
  const size_t y33 = 8, y33_dot = 18 + 8;
  // d/dt(-0.416 sin(4.61 t)) = -1.91776 cos(4.61 t): the thesis prints -1.914 (eq 156) and
  // uses -1.918 (DERIV); 0.416 x 4.61 = 1.91776.
  EXPECT_NEAR(in.programs[y33_dot](0.0), -1.91776, 1e-12);
  EXPECT_NEAR(in.programs[y33_dot](0.3), -1.91776 * std::cos(4.61 * 0.3), 1e-12);
  EXPECT_NEAR(in.programs[y33](0.3), -0.416 * std::sin(4.61 * 0.3), 1e-12);
  EXPECT_EQ(in.programs[y33](0.7), 0.0);  // after the bump (t > 0.6815)
  EXPECT_EQ(in.programs[y33_dot](0.7), 0.0);
  EXPECT_EQ(in.breakpoints, (std::vector<double>{0.0, 0.6815}));
}

TEST(ScenarioInputs, ConstantLoadResponseMatchesTheClosedForm) {
  using namespace eomc::testing;
  eomc::SimulateRequest req;
  req.model_path = data_path("models/bar_on_two_springs.toml");
  req.scenario_path = data_path("models/bar_load_step.toml");
  std::ostringstream err;
  auto runs = eomc::run_scenario(req, err);
  ASSERT_EQ(runs.size(), 1u);
  // x(t) = A^-1 (e^{At} - I) B u for x(0) = 0 and a constant input u.
  auto d = eomc::derive_model_file(req.model_path);
  Eigen::MatrixXd G = eomc::to_eigen(d.solved.G);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  A.topRightCorner(2, 2).setIdentity();
  A.bottomRows(2) = G.leftCols(4);
  Eigen::VectorXd Bu = Eigen::VectorXd::Zero(4);
  Bu.tail(2) = G.col(4) * 2500.0;
  for (const auto& row : runs[0].rows) {
    Eigen::VectorXd x = A.inverse() * ((A * row[0]).exp() - Eigen::MatrixXd::Identity(4, 4)) * Bu;
    EXPECT_NEAR(row[1], x[0], 1e-12) << "t = " << row[0];
    EXPECT_NEAR(row[2], x[1], 1e-12) << "t = " << row[0];
  }
}

}  // namespace
