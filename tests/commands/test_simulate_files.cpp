// commands/simulate_command: the files of a nonlinear run as documented (docs/simulation.md):
// the events CSV's columns, with the fixed-step methods' linear root estimate inside the step
// that crossed, and the loss intervals.
#include <gtest/gtest.h>

#include <filesystem>

#include <fmt/format.h>

#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

TEST(SimulateFiles, EventsCsvHasTheDocumentedColumnsAndAnEstimateInsideEachCrossingStep) {
  auto dir = scratch_dir("simulate-events-csv");
  // The liftoff quarter car over a 0.08 m half-sine bump: the wheel leaves the road.
  std::string scenario = write_file(dir / "bump.toml", R"S([scenario]
duration = 0.5
step = 0.0005
method = "rk4"
outputs = ["zs", "zu", "tyre"]

[inputs]
zr = { expr = "0.08*sin(2*Pi*t/0.1)", from = 0.0, to = 0.05 }
)S");
  CliResult r = run({"simulate", data_path("models/quarter_car_liftoff.toml"), scenario, "-o", (dir / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = read_file((dir / "out" / "nominal_events.csv").string());
  EXPECT_EQ(text.substr(0, text.find('\n')), "event,time,direction,located,step_start,t_estimate");
  auto rows = read_csv((dir / "out" / "nominal_events.csv").string());
  ASSERT_GE(rows.size(), 2u);  // a release and a touch-down at least
  for (const auto& e : rows) {
    EXPECT_EQ(e.at("located"), "no");  // rk4 steps across
    const double t = std::stod(e.at("time")), start = std::stod(e.at("step_start")), est = std::stod(e.at("t_estimate"));
    EXPECT_NEAR(t - start, 0.0005, 1e-12);
    EXPECT_LE(start, est);
    EXPECT_LE(est, t);
  }
  EXPECT_EQ(rows.front().at("direction"), "release");
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "nominal_loss.csv"));
}

}  // namespace
