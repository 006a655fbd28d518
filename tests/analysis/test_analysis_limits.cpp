// The analyses' limits and overrides: every count and size is checked before anything is
// allocated, with the limit in the message; an override that cannot be honoured is refused at
// its option, never ignored; nothing non-finite leaves an analysis.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "analysis/scenario.hpp"
#include "analysis/simulation.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

const char* kScenario = "[scenario]\nduration = 0.5\nstep = 0.001\noutputs = [\"zs\"]\n\n[inputs]\nzr = { expr = \"0.01\", from = 0.1 }\n";

// The one diagnostic line of a refused command, its exit code, and no output folder.
void expect_refused(const std::vector<std::string>& args, const std::filesystem::path& out, int code, const std::string& line) {
  CliResult r = run(args);
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_EQ(r.err, line + "\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(SimulateOverrides, AStepThatIsNotPositiveAndFiniteIsAUsageError) {
  auto dir = scratch_dir("limits-step");
  std::string sc = write_file(dir / "s.toml", kScenario);
  const std::string qc = data_path("models/quarter_car.toml");
  for (const char* h : {"0", "-1", "nan", "inf"})
    expect_refused({"simulate", qc, sc, "-o", (dir / "out").string(), "--step", h}, dir / "out", eomc::exit_usage,
                   fmt::format("--step: error: the step must be positive, finite and not longer than the duration 0.5 s, got {}",
                               std::stod(h)));
  // 0.5 s / 1e-9 s = 5e8 steps: past the limit of 1e8 that the scenario's own step obeys.
  expect_refused({"simulate", qc, sc, "-o", (dir / "out").string(), "--step", "1e-9"}, dir / "out", eomc::exit_usage,
                 "--step: error: duration / step is 5e+08 steps; a run may have at most 1e+08");
  // An accepted override is used: 0.5 s at 0.01 s is 50 steps, 51 samples.
  CliResult ok = run({"simulate", qc, sc, "-o", (dir / "ok").string(), "--step", "0.01"});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("case nominal: 50 steps by rkg at h = 0.01 s, 51 samples"), std::string::npos) << ok.out;
}

TEST(SimulateOverrides, AnUnknownMethodIsAUsageErrorAtTheOption) {
  auto dir = scratch_dir("limits-method");
  std::string sc = write_file(dir / "s.toml", kScenario);
  expect_refused({"simulate", data_path("models/quarter_car.toml"), sc, "-o", (dir / "out").string(), "--method", "euler"},
                 dir / "out", eomc::exit_usage, "--method: error: unknown method 'euler' (rkg, rk4, dopri5, cvode, exponential)");
  // In the scenario file it is the file's error, at the [scenario] table.
  std::string text = "[scenario]\nduration = 0.5\nmethod = \"euler\"\n";
  std::string in_file = write_file(dir / "m.toml", text);
  expect_refused({"simulate", data_path("models/quarter_car.toml"), in_file, "-o", (dir / "out").string()}, dir / "out",
                 eomc::exit_model_error, in_file + ":1:1: error: unknown method 'euler' (rkg, rk4, dopri5, cvode, exponential)");
}

TEST(SimulateOverrides, ADopri5RunIsNamedByItsTolerancesNotAStep) {
  auto dir = scratch_dir("limits-dopri5");
  std::string sc = write_file(dir / "s.toml", kScenario);
  CliResult r = run({"simulate", data_path("models/quarter_car.toml"), sc, "-o", (dir / "out").string(), "--method", "dopri5"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("by dopri5 at rtol = 1e-09, atol = 1e-12,"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("dopri5 at h ="), std::string::npos) << r.out;
}

TEST(ScenarioLimits, TolerancesOutsideTheirRangeAreLocatedAtTheirKeys) {
  eomc::Model qc = eomc::load_model(data_path("models/quarter_car.toml"));
  auto refused = [&](const std::string& text) {
    try {
      eomc::load_scenario_from_string(text, "s.toml", qc);
    } catch (const eomc::ModelError& e) {
      return e.diagnostic();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused("[scenario]\nrtol = 1e6\n"), "s.toml:2:8: error: rtol must lie in [1e-14, 0.1] (a relative error per step), got 1e+06");
  EXPECT_EQ(refused("[scenario]\nrtol = 1e-20\n"), "s.toml:2:8: error: rtol must lie in [1e-14, 0.1] (a relative error per step), got 1e-20");
  EXPECT_EQ(refused("[scenario]\natol = 1e300\n"),
            "s.toml:2:8: error: atol must lie in (0, 0.001] (an absolute error per step, in the state's units), got 1e+300");
  EXPECT_EQ(refused("[scenario]\nrtol = 1e-6\natol = 1e-9\n"), "accepted");
}

TEST(ScenarioLimits, RoadHarmonicsAreBoundedAndTheRoadFileMustExist) {
  auto dir = scratch_dir("limits-road");
  eomc::Model qc = eomc::load_model(data_path("models/quarter_car.toml"));
  write_file(dir / "road.toml", "[road]\nclass = \"C\"\n[wheels]\nzr = { track = \"left\", distance = 0 }\n");
  auto refused = [&](const std::string& road) {
    std::string path = write_file(dir / "s.toml", "[scenario]\nduration = 1\nstep = 0.001\n\n[road]\n" + road);
    try {
      eomc::load_scenario(path, qc);
    } catch (const eomc::ModelError& e) {
      return e.diagnostic().substr(path.size());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused("file = \"road.toml\"\nspeed = 10\nharmonics = 2000000000\n"),
            ":8:1: error: harmonics is 2000000000; a road may have at most 100000");
  // 20000 harmonics over 1000 steps: 2e7 evaluations, accepted; 100000 over 1e5 steps: 1e10, refused.
  EXPECT_EQ(refused("file = \"road.toml\"\nspeed = 10\nharmonics = 20000\n"), "accepted");
  std::string path = write_file(dir / "long.toml", "[scenario]\nduration = 100\nstep = 0.001\n\n[road]\nfile = \"road.toml\"\nspeed = 10\nharmonics = 100000\n");
  try {
    eomc::load_scenario(path, qc);
    ADD_FAILURE() << "accepted";
  } catch (const eomc::ModelError& e) {
    EXPECT_NE(e.diagnostic().find(":8:1: error: 100000 harmonics over 100000 steps are 1e+10 harmonic evaluations per wheel; at most 1e+09"),
              std::string::npos)
        << e.diagnostic();
  }
  EXPECT_EQ(refused("file = \"nowhere.toml\"\nspeed = 10\n"),
            fmt::format(":6:8: error: no road file '{}' (a path relative to the scenario's folder)", (dir / "nowhere.toml").string()));
}

TEST(StudyLimits, SamplesThreadsAndDrawsAreCheckedBeforeTheRun) {
  auto dir = scratch_dir("limits-study");
  std::string sc = write_file(dir / "s.toml", kScenario);
  const std::string qc = data_path("models/quarter_car.toml");
  std::vector<std::string> base = {"simulate", qc, sc, "-o", (dir / "out").string(), "--stat", "peak:zs"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  expect_refused(with({"--draw", "ks=uniform:1e4:2e4", "--samples", "2000000000"}), dir / "out", eomc::exit_usage,
                 "--samples: error: 2000000000 samples; a study may have at most 10000000");
  expect_refused(with({"--draw", "ks=uniform:1e4:2e4", "--samples", "4", "--threads", "10000"}), dir / "out", eomc::exit_usage,
                 "--threads: error: 10000 threads; a study runs on 0 (every core) to 1024");
  // exp(800) overflows a double: the first sample's draw is infinite.
  expect_refused(with({"--draw", "ks=lognormal:800:1", "--samples", "4"}), dir / "out", eomc::exit_usage,
                 "--draw: error: sample 1: the draw of 'ks' is not finite (inf): its distribution reaches past the largest double");
}

TEST(FrequencyLimits, PointsAreBetweenTwoAndTheLimit) {
  auto dir = scratch_dir("limits-frf");
  const std::string qc = data_path("models/quarter_car.toml");
  std::vector<std::string> frf = {"frf", qc, "--input", "zr", "--output", "zs", "-o", (dir / "out").string()};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = frf;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  expect_refused(with({"--from", "1", "--to", "1", "--points", "1"}), dir / "out", eomc::exit_usage,
                 "--points: error: a band needs at least 2 frequencies, got 1");
  expect_refused(with({"--from", "1", "--to", "10", "--points", "2000000000"}), dir / "out", eomc::exit_usage,
                 "--points: error: 2000000000 frequencies; a band may have at most 1000000");
  write_file(dir / "road.toml", "[road]\nclass = \"C\"\n[wheels]\nzr = { track = \"left\", distance = 0 }\n");
  expect_refused({"psd", qc, (dir / "road.toml").string(), "--speed", "10", "--output", "zs", "--points", "2000000000", "-o",
                  (dir / "out").string()},
                 dir / "out", eomc::exit_usage, "--points: error: 2000000000 frequencies; a band may have at most 1000000");
}

TEST(FrequencyLimits, APsdThatOverflowsIsRefusedAndWritesNothing) {
  auto dir = scratch_dir("limits-psd-inf");
  const std::string qc = data_path("models/quarter_car.toml");
  // A PSD table of 1e300 m^3 at 1e-9 m/s: the temporal road PSD G(n)/v is past the largest double.
  std::string road = write_file(dir / "road.toml", "[road]\npsd = [[0.01, 1e300], [1e12, 1e300]]\n[wheels]\nzr = { track = \"left\", distance = 0 }\n");
  CliResult r = run({"psd", qc, road, "--speed", "1e-9", "--output", "zs", "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, eomc::exit_run_failed) << r.err;
  EXPECT_NE(r.err.find(road + ": error: the PSD of output 'zs' is not finite at"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
