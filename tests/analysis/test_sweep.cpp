// eomc modes --sweep (generator/commands/sweep.hpp): the shuttle's frequencies against the Booster liquid
// level (the report's Figure 6), its files, its progress, and a failing point.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "analysis/modes.hpp"
#include "analysis/topology_cache.hpp"
#include "model/load_model.hpp"
#include "model/symbols.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

const std::vector<std::string> kOrbiterFull = {"--set", "level5=0.983", "--set", "level7=0.983"};

TEST(Sweep, BoosterLevelsCsvSvgAndProgressEqualToSinglePointRuns) {
  auto dir = scratch_dir("sweep");
  std::vector<std::string> args = {"modes", source_path("models/shuttle.toml"), "--sweep", "level1=0:0.983:4", "--sweep", "level3=0:0.983:4",
                                   "--sweep-min-hz", "5", "--sweep-modes", "6", "-o", dir.string()};
  args.insert(args.end(), kOrbiterFull.begin(), kOrbiterFull.end());
  CliResult r = run(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("[1/4] level1=0 level3=0 ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[4/4] level1=0.983 level3=0.983 ("), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("4 sweep points"), std::string::npos) << r.out;

  auto rows = read_csv((dir / "sweep.csv").string());
  ASSERT_EQ(rows.size(), 5u) << "header and one row per point";
  EXPECT_EQ(rows[0], (std::vector<std::string>{"point", "level1", "level3", "f1", "f2", "f3", "f4", "f5", "f6"}));
  double previous = -1;
  for (size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 9u);
    double level = std::stod(rows[k][1]);
    EXPECT_GT(level, previous) << "the level column rises";
    EXPECT_NEAR(level, 0.983 * static_cast<double>(k - 1) / 3, 1e-12);
    EXPECT_EQ(rows[k][1], rows[k][2]) << "both Booster tanks advance together";
    previous = level;
    // The same point run alone: the lowest six elastic frequencies at or above 5 Hz, to the CSV's
    // ten significant digits.
    std::map<std::string, GiNaC::numeric> o = {{"level5", eomc::exact_rational("0.983")}, {"level7", eomc::exact_rational("0.983")}};
    GiNaC::numeric exact = eomc::exact_rational("0.983") * GiNaC::numeric(static_cast<int>(k - 1), 3);
    o["level1"] = o["level3"] = exact;
    auto m = eomc::analyse_modes(eomc::derive_model_file(source_path("models/shuttle.toml"), o), 1e-10);
    std::vector<double> single;
    for (const auto& mode : m.modes.undamped)
      if (!mode.zero_mode && mode.frequency_hz >= 5 && single.size() < 6) single.push_back(mode.frequency_hz);
    ASSERT_EQ(single.size(), 6u);
    for (size_t j = 0; j < 6; ++j) EXPECT_NEAR(std::stod(rows[k][3 + j]), single[j], 1e-9 * single[j]) << "point " << k << " f" << j + 1;
  }
  std::string svg = read_file((dir / "sweep.svg").string());
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("natural frequencies against level1 (with level3)"), std::string::npos);
  EXPECT_NE(svg.find(">f6<"), std::string::npos) << "a legend entry per frequency";
}

// Level 1.5 puts h~ above the tank top (shell1_c of negative length): the third point fails, the
// sweep stops naming it, exits with the model error's code and writes no file.
TEST(Sweep, AFailingPointIsNamedAndNothingIsWritten) {
  auto dir = scratch_dir("sweep-fail");
  CliResult r = run({"modes", source_path("models/shuttle.toml"), "--sweep", "level1=0.9:1.5:3", "--skip-check", "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("[2/3] level1=1.2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error: at sweep point 3/3 (level1=1.5): element 'shell1_c' length 'l1 - hl1'"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "sweep.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "sweep.svg"));
}

TEST(Sweep, BadSweepsAreUsageErrors) {
  std::string model = source_path("models/shuttle.toml");
  for (std::vector<std::string> bad : {std::vector<std::string>{"--sweep", "level1=0:1"},
                                       {"--sweep", "level1=0:1:x"},
                                       {"--sweep", "level1=0:0.5:3", "--sweep", "level3=0:0.5:4"},
                                       {"--sweep", "h1=0:1:3"},
                                       {"--sweep", "level1=0:1:3", source_path("models/tractor/bump.toml")}}) {
    std::vector<std::string> args = {"modes", model};
    args.insert(args.end(), bad.begin(), bad.end());
    CliResult r = run(args);
    EXPECT_EQ(r.code, 1) << bad[1] << ": " << r.err;
    EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
  }
}

}  // namespace

namespace {

// The topology cache: one derivation per set of items kept by the `when` conditions; a point
// evaluated from its topology's derivation has exactly the matrices of a fresh derivation there.
TEST(TopologyCache, OneDerivationPerTopologyAndExactlyTheFreshMatrices) {
  eomc::Model base = eomc::load_model(source_path("models/shuttle.toml"));
  eomc::TopologyCache cache(base, false);
  auto at = [](const char* level) {
    return std::map<std::string, GiNaC::numeric>{{"level1", eomc::exact_rational(level)}, {"level3", eomc::exact_rational(level)}};
  };
  // 0: empty tanks; 0.2 and 0.3: filled, both liquid-height orders the same way (h~ < h*).
  EXPECT_EQ(cache.topology_key(at("0.2")), cache.topology_key(at("0.3")));
  EXPECT_NE(cache.topology_key(at("0")), cache.topology_key(at("0.2")));
  EXPECT_TRUE(cache.evaluate(at("0.2")).derived_here);
  eomc::EvaluatedPoint p = cache.evaluate(at("0.3"));
  EXPECT_FALSE(p.derived_here);
  EXPECT_EQ(cache.topologies(), 1u);
  eomc::Derivation fresh = eomc::derive_model(base, at("0.3"));
  ASSERT_EQ(p.solved.coordinates, fresh.solved.coordinates);
  // Exact where the entry is rational; entries with transcendental parts (pi, Bessel functions
  // of the slosh model) are GiNaC floats of 20 digits, evaluated in another order: 1e-15.
  for (auto [a, b] : {std::pair{&p.solved.M, &fresh.solved.M}, {&p.solved.K, &fresh.solved.K}, {&p.solved.G, &fresh.solved.G}})
    for (unsigned i = 0; i < a->rows(); ++i)
      for (unsigned j = 0; j < a->cols(); ++j) {
        GiNaC::numeric x = GiNaC::ex_to<GiNaC::numeric>((*a)(i, j)), y = GiNaC::ex_to<GiNaC::numeric>((*b)(i, j));
        if (x.is_rational() && y.is_rational()) ASSERT_TRUE(x == y) << i << "," << j << ": " << x << " vs " << y;
        else ASSERT_LE(std::abs((x - y).to_double()), 1e-15 * std::abs(y.to_double())) << i << "," << j;
      }
  cache.evaluate(at("0"));
  EXPECT_EQ(cache.topologies(), 2u);
}

}  // namespace
