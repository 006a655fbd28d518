// Studies without re-derivation (generator/commands/study.hpp): Monte Carlo and grid points
// equal to single-point runs, the same bytes for any number of threads, seeded draws, summary
// statistics against hand values, a failing point that names itself and writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "analysis/simulation.hpp"
#include "analysis/study.hpp"
#include "commands/study_command.hpp"
#include "eomc/statistics.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

eomc::StudyRequest tractor_study(int samples, int threads) {
  eomc::StudyRequest r;
  r.simulate.model_path = source_path("models/tractor.toml");
  r.simulate.scenario_path = source_path("models/tractor/bump.toml");
  r.simulate.only_case = "soft";
  r.draws = {eomc::parse_draw("EI=normal:1.33e6:1.33e5"), eomc::parse_draw("JG=lognormal:13.87:0.1")};
  r.samples = samples;
  r.seed = 42;
  r.statistics = {eomc::parse_statistic("peak:x10"), eomc::parse_statistic("rms:x12"),
                  eomc::parse_statistic("peak:axle_left_inner.tip.MX"), eomc::parse_statistic("f1")};
  r.threads = threads;
  return r;
}

// The single-point reference: the ordinary simulate path (exact derivation at the point's
// values, rounded once to double), sampled at every step.
std::vector<double> single_point(const std::vector<double>& values) {
  auto dir = scratch_dir("study_single");
  std::string scenario = read_file(source_path("models/tractor/bump.toml"));
  size_t at = scenario.find("output_every = 20");
  EXPECT_NE(at, std::string::npos);
  scenario.replace(at, 17, "output_every = 1");
  eomc::SimulateRequest req;
  req.model_path = source_path("models/tractor.toml");
  req.scenario_path = write_file(dir / "bump_every_step.toml", scenario);
  req.only_case = "soft";
  req.skip_check = true;
  req.overrides = {{"EI", eomc::exact_rational(fmt::format("{}", values[0]))}, {"JG", eomc::exact_rational(fmt::format("{}", values[1]))}};
  std::ostringstream err;
  std::vector<eomc::CaseRun> runs = eomc::run_scenario(req, err);
  const eomc::CaseRun& run = runs.front();
  auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(run.columns.begin(), run.columns.end(), name) - run.columns.begin()) + 1;
  };
  double peak10 = 0, square12 = 0, peakMX = 0;
  for (const auto& row : run.rows) {
    peak10 = std::max(peak10, std::abs(row[column("x10")]));
    square12 += row[column("x12")] * row[column("x12")];
    peakMX = std::max(peakMX, std::abs(row[column("axle_left_inner.tip.MX")]));
  }
  return {peak10, std::sqrt(square12 / static_cast<double>(run.rows.size())), peakMX};
}

TEST(MonteCarlo, EverySampleEqualsItsSinglePointRun) {
  std::ostringstream err;
  eomc::StudyResult r = eomc::run_study(tractor_study(3, 2), err);
  ASSERT_EQ(r.statistics.size(), 3u);
  EXPECT_EQ(r.topologies, 1u);
  for (size_t k = 0; k < 3; ++k) {
    std::vector<double> ref = single_point(r.parameters[k]);
    // The study evaluates the compiled model program in double; the single run rounds the
    // exact G once: the two agree to round-off, far inside 1e-9 of each value.
    for (size_t s = 0; s < 3; ++s) EXPECT_NEAR(r.statistics[k][s], ref[s], 1e-9 * std::abs(ref[s])) << "sample " << k << " stat " << s;
  }
}

TEST(MonteCarlo, SameBytesForOneAndTwoThreads) {
  auto one = scratch_dir("study_one"), two = scratch_dir("study_two");
  eomc::StudyRequest a = tractor_study(24, 1), b = tractor_study(24, 2);
  std::ostringstream out, err;
  ASSERT_EQ(eomc::study_command(a, one.string(), out, err), 0) << err.str();
  ASSERT_EQ(eomc::study_command(b, two.string(), out, err), 0) << err.str();
  for (const char* f : {"samples.csv", "summary.csv", "histogram.svg"}) EXPECT_EQ(read_file((one / f).string()), read_file((two / f).string())) << f;
  std::istringstream rows(read_file((one / "samples.csv").string()));
  std::string header;
  std::getline(rows, header);
  EXPECT_EQ(header, "point,EI,JG,peak:x10,rms:x12,peak:axle_left_inner.tip.MX,f1");
}

// A sample's values depend only on the seed and its index; the draws have the stated moments
// (2000 normal draws: the mean within 4 standard errors, the deviation within 10 %).
TEST(MonteCarlo, SeededDrawsHaveTheStatedMoments) {
  eomc::rt::Distribution normal{eomc::rt::Distribution::Kind::normal, 10.0, 2.0};
  std::vector<double> v;
  for (int k = 0; k < 2000; ++k) v.push_back(eomc::rt::SampleStream(5, static_cast<std::uint64_t>(k)).draw(normal));
  eomc::rt::Summary s = eomc::rt::summarize(v);
  EXPECT_NEAR(s.mean, 10.0, 4 * 2.0 / std::sqrt(2000.0));
  EXPECT_NEAR(s.std, 2.0, 0.2);
  EXPECT_EQ(eomc::rt::SampleStream(5, 17).draw(normal), v[17]);
  EXPECT_NE(eomc::rt::SampleStream(6, 17).draw(normal), v[17]);
  eomc::rt::Distribution uniform{eomc::rt::Distribution::Kind::uniform, -1.0, 3.0};
  for (int k = 0; k < 200; ++k) {
    double u = eomc::rt::SampleStream(1, static_cast<std::uint64_t>(k)).draw(uniform);
    EXPECT_GT(u, -1.0);
    EXPECT_LT(u, 3.0);
  }
}

// Hand values: 1..5 has mean 3, sample deviation sqrt(2.5); type-7 percentiles interpolate at
// h = 4 p: p5 = 1 + 0.2 = 1.2, p95 = 4 + 0.8 = 4.8.
TEST(MonteCarlo, SummaryStatisticsByHand) {
  eomc::rt::Summary s = eomc::rt::summarize({5, 1, 4, 2, 3});
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(s.p5, 1.2);
  EXPECT_DOUBLE_EQ(s.p50, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);
}

TEST(MonteCarlo, GridStudyOverTheAxleStiffness) {
  auto dir = scratch_dir("study_grid");
  CliResult r = run({"simulate", source_path("models/tractor.toml"), source_path("models/tractor/bump.toml"), "--case", "soft", "--sweep",
                     "EI=1.33e6:2.66e6:3", "--stat", "peak:x10", "--skip-check", "-o", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream rows(read_file((dir / "samples.csv").string()));
  std::vector<std::string> lines;
  for (std::string line; std::getline(rows, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1].rfind("1,1330000,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("2,1995000,", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind("3,2660000,", 0), 0u) << lines[3];
}

// Axles ten times stiffer than Table V need a smaller RKG step (the thesis's section IX): the
// grid's second point fails in the parallel part; the study names that point and its value,
// exits with the run's code (6) and writes nothing. A negative mass fails at the topology's
// derivation, at the first point, with the loader's diagnostic.
TEST(MonteCarlo, FailingPointNamesItselfAndWritesNothing) {
  auto dir = scratch_dir("study_fail");
  CliResult r = run({"simulate", source_path("models/tractor.toml"), source_path("models/tractor/bump.toml"), "--case", "soft", "--sweep",
                     "EI=1.33e6:1.33e7:3", "--stat", "peak:x10", "--skip-check", "-o", dir.string()});
  EXPECT_EQ(r.code, 6) << r.err;
  EXPECT_NE(r.err.find("bump.toml:22:1: error: at study point 2/3 (EI=7315000): rkg became unstable at t = "), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "samples.csv"));
  r = run({"simulate", source_path("models/tractor.toml"), source_path("models/tractor/bump.toml"), "--case", "soft", "--draw",
           "M5=uniform:-20:-10", "--samples", "4", "--stat", "peak:x10", "--skip-check", "-o", dir.string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("at study point 1/4 (M5=-"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a body's mass must be positive"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "samples.csv"));
}

TEST(MonteCarlo, BadStudyOptionsAreUsageErrors) {
  for (std::vector<std::string> bad : {std::vector<std::string>{"--draw", "EI=normal:1:0", "--samples", "2", "--stat", "f1"},
                                       {"--draw", "EI=gamma:1:2", "--samples", "2", "--stat", "f1"},
                                       {"--draw", "EI=normal:1e6:1e5", "--samples", "2", "--stat", "peak"},
                                       {"--draw", "EI=normal:1e6:1e5", "--samples", "2"},
                                       {"--draw", "EIX=normal:1e6:1e5", "--samples", "2", "--stat", "f1"},
                                       {"--draw", "EI=normal:1e6:1e5", "--samples", "2", "--stat", "peak:nothing"}}) {
    std::vector<std::string> args = {"simulate", source_path("models/tractor.toml"), source_path("models/tractor/bump.toml"), "--skip-check"};
    args.insert(args.end(), bad.begin(), bad.end());
    CliResult r = run(args);
    EXPECT_EQ(r.code, 1) << fmt::format("{}", fmt::join(bad, " ")) << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
