// Benchmarks of the emitted tractor solver and the runtime: RHS cost against a dense product,
// the thesis's 1000-step RKG bump run, the stiff case by the exact method and by RK4 at the
// step RK4 needs, emission and compilation of the solver. The *Ratio benchmarks time both sides
// of a ratio in one run, alternating, and report each side and their quotient as counters.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <time.h>

#include "derive/pipeline.hpp"
#include "eomc/simulation.hpp"
#include "eomc/stability.hpp"
#include "output/emit_cpp.hpp"
#include "tractor/tractor.hpp"

namespace {

using Tractor = eomc::generated::tractor::System;

std::string source(const std::string& rel) { return std::string(EOMC_SOURCE_DIR) + "/" + rel; }

void BM_EmitTractor(benchmark::State& state) {
  auto d = eomc::derive_model_file(source("models/tractor.toml"));
  std::ifstream in(source("models/tractor.toml"));
  std::stringstream bytes;
  bytes << in.rdbuf();
  for (auto _ : state) benchmark::DoNotOptimize(eomc::emit_model(d, "models/tractor.toml", bytes.str()));
}
BENCHMARK(BM_EmitTractor)->Unit(benchmark::kMillisecond);

void BM_GeneratedRhs(benchmark::State& state) {
  Tractor sys;
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(58, -1, 1), u = Eigen::VectorXd::LinSpaced(39, 1, -1), dx(58);
  for (auto _ : state) {
    sys.rhs(0, x.data(), u.data(), dx.data());
    benchmark::DoNotOptimize(dx.data());
  }
  long nonzeros = (sys.A().array() != 0).count() - 29 + (sys.B().array() != 0).count();
  state.counters["G_nonzeros"] = static_cast<double>(nonzeros);
}
BENCHMARK(BM_GeneratedRhs);

void BM_DenseRhs(benchmark::State& state) {
  Tractor sys;
  Eigen::MatrixXd A = sys.A(), B = sys.B();
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(58, -1, 1), u = Eigen::VectorXd::LinSpaced(39, 1, -1), dx(58);
  for (auto _ : state) {
    dx.noalias() = A * x;
    dx.noalias() += B * u;
    benchmark::DoNotOptimize(dx.data());
  }
  state.counters["dense_terms"] = static_cast<double>(A.size() + B.size());
}
BENCHMARK(BM_DenseRhs);

eomc::rt::SimulationProblem bump_problem(Tractor& sys) {
  eomc::rt::SimulationProblem p;
  p.A = sys.A();
  p.B = sys.B();
  p.rhs = [&sys](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) {
    dx.resize(x.size());
    return sys.rhs(t, x.data(), u.data(), dx.data());
  };
  p.inputs = [](double t, Eigen::VectorXd& u) {
    u.setZero();
    if (t >= 0 && t <= 0.6815) {
      u[8] = u[14] = -0.416 * std::sin(4.61 * t);
      u[26] = u[32] = -0.416 * 4.61 * std::cos(4.61 * t);
    }
  };
  p.breakpoints = {0.0, 0.6815};
  p.active_inputs = {8, 14, 26, 32};  // y33, y73 and their rates: the only nonzero inputs
  p.x0 = Eigen::VectorXd::Zero(58);
  p.t1 = 1.0;
  return p;
}

// This thread's CPU time in ns (the "CPU" column of the other benchmarks).
double cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

// Each iteration runs `a` then `b` `reps` times each; counters: the mean CPU time of one call
// of each (ns) and b / a. Alternating spreads the machine's load changes over both sides.
template <class A, class B>
void time_ratio(benchmark::State& state, const char* a_name, A a, const char* b_name, B b, int reps) {
  double ta = 0, tb = 0;
  for (auto _ : state) {
    double t0 = cpu_ns();
    for (int r = 0; r < reps; ++r) a();
    double t1 = cpu_ns();
    for (int r = 0; r < reps; ++r) b();
    double t2 = cpu_ns();
    ta += t1 - t0;
    tb += t2 - t1;
  }
  const double calls = static_cast<double>(state.iterations()) * reps;
  state.counters[std::string(a_name) + "_ns"] = ta / calls;
  state.counters[std::string(b_name) + "_ns"] = tb / calls;
  state.counters[std::string(b_name) + "/" + a_name] = tb / ta;
}

// Goal: the emitted RHS at least 5 times faster than the dense product of the same matrices.
void BM_RhsRatio(benchmark::State& state) {
  Tractor sys;
  Eigen::MatrixXd A = sys.A(), B = sys.B();
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(58, -1, 1), u = Eigen::VectorXd::LinSpaced(39, 1, -1), dx(58), dy(58);
  time_ratio(
      state, "generated",
      [&] {
        sys.rhs(0, x.data(), u.data(), dx.data());
        benchmark::DoNotOptimize(dx.data());
        benchmark::ClobberMemory();
      },
      "dense",
      [&] {
        dy.noalias() = A * x;
        dy.noalias() += B * u;
        benchmark::DoNotOptimize(dy.data());
        benchmark::ClobberMemory();
      },
      1000);
}
BENCHMARK(BM_RhsRatio);

void BM_RkgBump1000Steps(benchmark::State& state) {
  Tractor sys;
  auto p = bump_problem(sys);
  eomc::rt::SimulationOptions o;
  o.method = eomc::rt::Method::rkg;
  o.h = 1e-3;
  o.output_every = 20;
  for (auto _ : state) benchmark::DoNotOptimize(eomc::rt::simulate(p, o));
  // The machine's speed in this run, for reading the absolute goal (0.6 ms) on a loaded machine:
  // the dense product of BM_DenseRhs (630 ns when issue 13 was measured).
  Eigen::MatrixXd A = sys.A(), B = sys.B();
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(58, -1, 1), u = Eigen::VectorXd::LinSpaced(39, 1, -1), dx(58);
  const double t0 = cpu_ns();
  for (int r = 0; r < 20000; ++r) {
    dx.noalias() = A * x;
    dx.noalias() += B * u;
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
  }
  state.counters["dense_rhs_ns"] = (cpu_ns() - t0) / 20000;
}
BENCHMARK(BM_RkgBump1000Steps)->Unit(benchmark::kMillisecond);

void BM_StiffBump(benchmark::State& state) {
  // range(0): axle stiffness factor; range(1): 0 exact LTI at 1 ms, 1 RK4 at 0.9 x its limit.
  Tractor sys;
  sys.params().EI *= static_cast<double>(state.range(0));
  sys.params().JG *= static_cast<double>(state.range(0));
  sys.update();
  auto p = bump_problem(sys);
  eomc::rt::SimulationOptions o;
  if (state.range(1) == 0) {
    o.method = eomc::rt::Method::exponential;
    o.h = 1e-3;
  } else {
    o.method = eomc::rt::Method::rk4;
    o.h = 1.0 / std::ceil(1.0 / (0.9 * eomc::rt::rk4_step_limit(sys.A()).h_max));
  }
  o.output_every = 1000000;
  long steps = 0;
  for (auto _ : state) {
    auto r = eomc::rt::simulate(p, o);
    steps = r.steps;
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_StiffBump)->Args({10, 0})->Args({10, 1})->Args({100, 0})->Args({100, 1})->Unit(benchmark::kMillisecond);

// Goal: at x100 axles the exponential method (1 ms) at least 5 times faster than RK4 at 0.9 of
// its stability limit; both runs in one benchmark.
void BM_StiffRatio(benchmark::State& state) {
  Tractor sys;
  sys.params().EI *= static_cast<double>(state.range(0));
  sys.params().JG *= static_cast<double>(state.range(0));
  sys.update();
  auto p = bump_problem(sys);
  eomc::rt::SimulationOptions e, r;
  e.method = eomc::rt::Method::exponential;
  e.h = 1e-3;
  r.method = eomc::rt::Method::rk4;
  r.h = 1.0 / std::ceil(1.0 / (0.9 * eomc::rt::rk4_step_limit(sys.A()).h_max));
  e.output_every = r.output_every = 1000000;
  time_ratio(
      state, "exponential", [&] { benchmark::DoNotOptimize(eomc::rt::simulate(p, e)); }, "rk4",
      [&] { benchmark::DoNotOptimize(eomc::rt::simulate(p, r)); }, 1);
}
BENCHMARK(BM_StiffRatio)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_CompileEmittedSolver(benchmark::State& state) {
  auto tmp = std::filesystem::temp_directory_path() / "eomc-bench-compile.so";
  std::string cmd = "c++ -std=c++20 -O2 -fPIC -shared -I" + source("runtime") + " -I/usr/include/eigen3 -I" + source("generated/tractor") +
                    " " + source("generated/tractor/tractor.cpp") + " -o " + tmp.string();
  for (auto _ : state)
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("compile failed");
}
BENCHMARK(BM_CompileEmittedSolver)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);  // the compiler is a child: wall time

}  // namespace

BENCHMARK_MAIN();
