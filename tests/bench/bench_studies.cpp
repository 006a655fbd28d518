// Benchmarks of studies without re-derivation: a shuttle sweep point derived afresh against one
// evaluated from its topology's derivation, and Monte Carlo runs of the tractor's bump.
#include <benchmark/benchmark.h>

#include <sstream>

#include "analysis/modes.hpp"
#include "analysis/study.hpp"
#include "analysis/topology_cache.hpp"
#include "derive/pipeline.hpp"
#include "model/load_model.hpp"
#include "model/symbols.hpp"

namespace {

std::string source(const char* path) { return std::string(EOMC_SOURCE_DIR) + "/" + path; }

std::map<std::string, GiNaC::numeric> shuttle_point() {
  return {{"level1", eomc::exact_rational("0.5")}, {"level3", eomc::exact_rational("0.5")}, {"level5", eomc::exact_rational("0.983")},
          {"level7", eomc::exact_rational("0.983")}};
}

// The sweep before the topology cache: every point derived (and then analysed) afresh.
void BM_ShuttleSweepPointDerivedAfresh(benchmark::State& state) {
  eomc::Model m = eomc::load_model(source("models/shuttle.toml"));
  for (auto _ : state) {
    eomc::Derivation d = eomc::derive_model(m, shuttle_point());
    benchmark::DoNotOptimize(eomc::analyse_modes(d, 1e-10));
  }
}
BENCHMARK(BM_ShuttleSweepPointDerivedAfresh)->Unit(benchmark::kMillisecond);

// A point of a topology already derived: exact evaluation from the symbolic matrices.
void BM_ShuttleSweepPointFromItsTopology(benchmark::State& state) {
  eomc::TopologyCache cache(eomc::load_model(source("models/shuttle.toml")), false);
  cache.evaluate(shuttle_point());
  for (auto _ : state) {
    eomc::EvaluatedPoint p = cache.evaluate(shuttle_point());
    benchmark::DoNotOptimize(eomc::analyse_modes(*p.derivation, p.solved, p.values, 1e-10));
  }
}
BENCHMARK(BM_ShuttleSweepPointFromItsTopology)->Unit(benchmark::kMillisecond);

// N bump runs (RKG, 1 ms, 1 s) of the tractor with EI and JG drawn around Table V, on every
// core, including the one derivation and check; the goal is 10,000 in under 60 s.
void BM_TractorMonteCarlo(benchmark::State& state) {
  eomc::StudyRequest r;
  r.simulate.model_path = source("models/tractor.toml");
  r.simulate.scenario_path = source("models/tractor/bump.toml");
  r.simulate.only_case = "soft";
  r.draws = {eomc::parse_draw("EI=normal:1.33e6:1.33e5"), eomc::parse_draw("JG=normal:1.06e6:1.06e5")};
  r.samples = static_cast<int>(state.range(0));
  r.statistics = {eomc::parse_statistic("peak:x10"), eomc::parse_statistic("peak:axle_left_inner.tip.MX")};
  std::ostringstream err;
  for (auto _ : state) benchmark::DoNotOptimize(eomc::run_study(r, err));
  state.counters["samples"] = static_cast<double>(r.samples);
}
BENCHMARK(BM_TractorMonteCarlo)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
