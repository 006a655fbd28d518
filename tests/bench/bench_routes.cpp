// Benchmarks: deriving and checking the tractor, the tram's bond stage, how the Newton-Euler Gauss-Jordan
// elimination grows with model size (a cantilever of N lumped masses on N beam sections), and how derive + check
// scales on generated models of N nodes (issue 13 goal 3: growth at most N^1.3, N = 1000 under 10 s).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "derive/pipeline.hpp"
#include "generated_models.hpp"
#include "model/load_model.hpp"

namespace {

std::string tractor_path() { return std::string(EOMC_SOURCE_DIR) + "/models/tractor.toml"; }

void BM_DeriveTractor(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(eomc::derive_model_file(tractor_path()));
}
BENCHMARK(BM_DeriveTractor)->Unit(benchmark::kMillisecond);

void BM_CheckTractor(benchmark::State& state) {
  auto d = eomc::derive_model_file(tractor_path());
  for (auto _ : state) benchmark::DoNotOptimize(eomc::check(d, 3));
}
BENCHMARK(BM_CheckTractor)->Unit(benchmark::kMillisecond);

// CPU seconds of finished child processes (the machine is shared: wall time counts the others).
double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Runs a command per iteration; the counter child_cpu_s is its CPU time per run.
void run_process(benchmark::State& state, const std::string& command) {
  const double before = children_cpu_seconds();
  for (auto _ : state)
    if (std::system(command.c_str()) != 0) state.SkipWithError(("failed: " + command).c_str());
  state.counters["child_cpu_s"] = benchmark::Counter((children_cpu_seconds() - before) / static_cast<double>(state.iterations()));
}

// Issue 13 goal 2: `eomc check models/tractor.toml` as a whole process (both routes, the exact check).
void BM_CheckTractorProcess(benchmark::State& state) {
  run_process(state, fmt::format("{} check {} > /dev/null", EOMC_BINARY, tractor_path()));
}
BENCHMARK(BM_CheckTractorProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

std::string as_text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << GiNaC::dflt << e;
  return os.str();
}

// SymPy's LagrangesMethod on the tractor's own energies (one route, no check): T - V as the
// Lagrangian, the dissipation and the load work as generalized forces (a point per coordinate
// moving with its rate), then the mass matrix and forcing. Skipped without python3-sympy.
void BM_SympyLagrangeTractor(benchmark::State& state) {
  if (std::system("python3 -c 'import sympy' 2> /dev/null") != 0) {
    state.SkipWithError("python3-sympy is not installed");
    return;
  }
  auto d = eomc::derive_model_file(tractor_path());
  const eomc::SymbolTable& s = *d.symbols;
  std::string names;
  auto add_names = [&](const std::vector<GiNaC::symbol>& v) {
    for (const auto& x : v) names += fmt::format("'{}', ", x.get_name());
  };
  for (auto* v : {&s.parameters(), &s.coordinates(), &s.rates(), &s.road(), &s.road_rates(), &s.loads()}) add_names(*v);
  std::string coords, Q;
  for (size_t i = 0; i < s.n_coordinates(); ++i) {
    coords += fmt::format("'{}', ", s.x(i).get_name());
    Q += fmt::format("'{}', ", as_text(d.energies.Q[i]));
  }
  const std::string script = fmt::format(R"(import sympy as sp
from sympy.physics.mechanics import dynamicsymbols, LagrangesMethod, ReferenceFrame, Point
names = [{}]
coords = [{}]
sym = {{n: sp.Symbol(n) for n in names}}
P = lambda text: sp.sympify(text, locals=sym)
T, V, F = P('{}'), P('{}'), P('{}')
Q = [P(x) for x in [{}]]
t = dynamicsymbols._t
q = dynamicsymbols(coords)
to_q = {{}}
for c, qi in zip(coords, q):
    to_q[sym[c]] = qi
    to_q[sym[c + '_dot']] = qi.diff(t)
N = ReferenceFrame('N')
forces = []
for c, qi, Qi in zip(coords, q, Q):
    p = Point('P_' + c)
    p.set_vel(N, qi.diff(t) * N.x)
    forces.append((p, (Qi - F.diff(sym[c + '_dot'])).subs(to_q) * N.x))
lm = LagrangesMethod((T - V).subs(to_q), q, forcelist=forces, frame=N)
lm.form_lagranges_equations()
M, f = lm.mass_matrix, lm.forcing
assert M.shape == ({}, {})
)",
                                         names, coords, as_text(d.energies.T), as_text(d.energies.V), as_text(d.energies.F), Q,
                                         s.n_coordinates(), s.n_coordinates());
  const auto path = std::filesystem::temp_directory_path() / "eomc_bench_sympy_tractor.py";
  std::ofstream(path) << script;
  run_process(state, "python3 " + path.string());
}
BENCHMARK(BM_SympyLagrangeTractor)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// Large motion (issue 22): the n-link pendulum on a cart (models/gen_pendulum_cart.py), derive +
// check as a whole process, against SymPy's KanesMethod deriving the same model
// (sympy.physics.mechanics.models.n_link_pendulum_on_cart, its mass matrix and forcing) in the
// same run. Goals: n = 20 under 0.5 s, n = 40 under 2 s, growth at most n^2. SymPy is skipped
// without python3-sympy.
std::string pendulum_cart_model(int n) {
  const auto path = std::filesystem::temp_directory_path() / fmt::format("eomc_bench_pendulum_cart_n{}.toml", n);
  if (std::system(fmt::format("python3 {}/models/gen_pendulum_cart.py {} > {}", EOMC_SOURCE_DIR, n, path.string()).c_str()) != 0)
    return {};
  return path.string();
}

void BM_CheckPendulumCartProcess(benchmark::State& state) {
  const std::string model = pendulum_cart_model(static_cast<int>(state.range(0)));
  if (model.empty()) {
    state.SkipWithError("could not write the model (python3 models/gen_pendulum_cart.py)");
    return;
  }
  run_process(state, fmt::format("{} check {} > /dev/null", EOMC_BINARY, model));
}
BENCHMARK(BM_CheckPendulumCartProcess)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void BM_SympyKanePendulumCart(benchmark::State& state) {
  if (std::system("python3 -c 'import sympy' 2> /dev/null") != 0) {
    state.SkipWithError("python3-sympy is not installed");
    return;
  }
  const auto path = std::filesystem::temp_directory_path() / "eomc_bench_sympy_kane.py";
  std::ofstream(path) << "import sys\nfrom sympy.physics.mechanics.models import n_link_pendulum_on_cart\n"
                         "kane = n_link_pendulum_on_cart(int(sys.argv[1]), cart_force=True, joint_torques=False)\n"
                         "M, f = kane.mass_matrix_full, kane.forcing_full\n";
  run_process(state, fmt::format("python3 {} {}", path.string(), state.range(0)));
}
BENCHMARK(BM_SympyKanePendulumCart)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The tram bogie: the bond stage alone (geometric derivation of E, D, U, F, bond rows and the
// exact elimination to W) against the whole derivation (bond stage, then both routes in the 23
// generalized coordinates and the solve).
std::string tram_path() { return std::string(EOMC_SOURCE_DIR) + "/models/tram.toml"; }

void BM_TramBondStage(benchmark::State& state) {
  eomc::Model m = eomc::load_model(tram_path());
  for (auto _ : state) benchmark::DoNotOptimize(eomc::reduce_bonds(m, {}));
}
BENCHMARK(BM_TramBondStage)->Unit(benchmark::kMillisecond);

void BM_DeriveTram(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(eomc::derive_model_file(tram_path()));
}
BENCHMARK(BM_DeriveTram)->Unit(benchmark::kMillisecond);

// A cantilever along +X discretized into n massless sections with a lumped mass at each node:
// 2 coordinates (w, theta) and 12 + 3 interaction unknowns per node.
std::string cantilever_model(int n) {
  std::string m = "[model]\nname = \"chain\"\n[parameters]\nm = 2.5\nJ = 0.01\nEI = 3.0e4\nJG = 2.0e4\nL = 0.5\n[coordinates]\n";
  for (int i = 1; i <= n; ++i) m += fmt::format("w{} = \"deflection Z at node {}\"\nth{} = \"rotation about Y at node {}\"\n", i, i, i, i);
  for (int i = 1; i <= n; ++i)
    m += fmt::format("[[bodies]]\nname = \"node{}\"\nmass = \"m\"\ninertia = [\"J\", \"J\", \"J\"]\ntranslation = [0, 0, \"w{}\"]\n"
                     "rotation = [0, \"th{}\", 0]\npoints = {{ at = [0, 0, 0] }}\n",
                     i, i, i);
  for (int i = 1; i <= n; ++i)
    m += fmt::format("[[elements]]\nname = \"section{}\"\nkind = \"beam\"\nroot = \"{}\"\ntip = \"node{}.at\"\naxis = \"+X\"\n"
                     "length = \"L\"\nEI = \"EI\"\nJG = \"JG\"\n",
                     i, i == 1 ? std::string("ground") : fmt::format("node{}.at", i - 1), i);
  return m;
}

void BM_NewtonEliminationChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto d = eomc::derive_model(eomc::load_model_from_string(cantilever_model(n), "chain.toml"));
  auto values = d.symbols->parameter_values();
  for (auto _ : state) benchmark::DoNotOptimize(eomc::solve_interactions(*d.symbols, d.newton.interactions, values));
  state.counters["unknowns"] = static_cast<double>(d.newton.interactions.unknowns.size());
}
BENCHMARK(BM_NewtonEliminationChain)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_DeriveAndCheckCantilever(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::string text = cantilever_model(n);
  for (auto _ : state) {
    auto d = eomc::derive_model(eomc::load_model_from_string(text, "chain.toml"));
    benchmark::DoNotOptimize(eomc::check(d, 1));
  }
}
BENCHMARK(BM_DeriveAndCheckCantilever)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

// Load, derive (both routes, the solve) and check (exact entries, G at one random point) a
// generated model of N nodes; the check must find the routes identical.
void derive_and_check(benchmark::State& state, const std::string& text, const char* file) {
  for (auto _ : state) {
    auto d = eomc::derive_model(eomc::load_model_from_string(text, file));
    auto report = eomc::check(d, 1);
    if (!report.identical()) state.SkipWithError("the routes differ");
    state.counters["coordinates"] = static_cast<double>(report.coordinates);
    state.counters["interactions"] = static_cast<double>(report.interactions);
  }
}

// Chain of N nodes (1 coordinate each) on N beam sections clamped at both ends and N damped ground springs.
void BM_DeriveAndCheckChain(benchmark::State& state) {
  derive_and_check(state, eomc::bench::chain_model(static_cast<int>(state.range(0))), "chain.toml");
}
BENCHMARK(BM_DeriveAndCheckChain)->Arg(100)->Arg(300)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

// Grid of N masses (1 coordinate each), ground springs and damped springs to the neighbours.
void BM_DeriveAndCheckGrid(benchmark::State& state) {
  derive_and_check(state, eomc::bench::grid_model(static_cast<int>(state.range(0))), "grid.toml");
}
BENCHMARK(BM_DeriveAndCheckGrid)->Arg(100)->Arg(300)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
