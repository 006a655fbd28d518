// The large-motion right-hand side (state derivative from state) of SymPy's n-link pendulum on a
// cart, n = 5 ... 80: eomc's emitted solver and its interpreted tape against MuJoCo (mj_forward)
// and Simbody (realize(Acceleration)) on the same mechanism and state, in one run. The engines'
// cases are registered only where they were found at configure time.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "analysis/compile_model.hpp"
#include "eomc/multibody_model.hpp"
#include "multibody_test_models.hpp"
#include "output/multibody_program.hpp"

#ifdef EOMC_BENCH_MUJOCO
#include <mujoco/mujoco.h>
#endif
#ifdef EOMC_BENCH_SIMBODY
#include "bench_multibody_simbody.hpp"
#endif

namespace {

constexpr double cart_mass = 2.0, bob_mass = 1.0, link_length = 0.5, gravity = 9.81, force = 0.3;

// The state every engine starts from: angles 0.3 sin(i), rates 0.2 cos(i), cart at 0.1 moving 0.05.
std::vector<double> state(int n) {
  std::vector<double> x(static_cast<size_t>(2 * (n + 1)));
  x[0] = 0.1;
  x[static_cast<size_t>(n + 1)] = 0.05;
  for (int i = 1; i <= n; ++i) {
    x[static_cast<size_t>(i)] = 0.3 * std::sin(i);
    x[static_cast<size_t>(n + 1 + i)] = 0.2 * std::cos(i);
  }
  return x;
}

void run_eomc(benchmark::State& st, std::shared_ptr<eomc::rt::MultibodyModel> model, int n) {
  std::vector<double> x = state(n), dx(x.size());
  double u[1] = {force};
  for (auto _ : st) {
    model->rhs(0, x.data(), u, dx.data());
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
  }
  // The cart's acceleration, printed beside every engine's: the same mechanism and state.
  st.counters["cart_acc"] = dx[static_cast<size_t>(n + 1)];
}

#ifdef EOMC_BENCH_MUJOCO
// The chain in MuJoCo's relative joint angles (hinge i turns link i against link i-1): the
// absolute angles of the state converted, so that the mechanism and its configuration match.
std::string mjcf(int n) {
  std::string s = fmt::format(
      "<mujoco><option gravity=\"0 -9.81 0\" timestep=\"0.001\"><flag contact=\"disable\" constraint=\"disable\"/></option>"
      "<worldbody><body name=\"cart\"><joint name=\"rail\" type=\"slide\" axis=\"1 0 0\"/>"
      "<inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"1e-9 1e-9 1e-9\"/>",
      cart_mass);
  for (int i = 1; i <= n; ++i)
    s += fmt::format("<body name=\"link{0}\" pos=\"0 {1} 0\"><joint name=\"hinge{0}\" type=\"hinge\" axis=\"0 0 1\"/>"
                     "<inertial pos=\"0 {2} 0\" mass=\"{3}\" diaginertia=\"1e-9 1e-9 1e-9\"/>",
                     i, i == 1 ? 0.0 : -link_length, -link_length, bob_mass);
  for (int i = 0; i <= n; ++i) s += "</body>";
  return s + "</worldbody></mujoco>";
}

void run_mujoco(benchmark::State& st, int n) {
  char error[1000] = "";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string xml = mjcf(n);
  mj_makeEmptyFileVFS(&vfs, "chain.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs.filedata[vfs.nfile - 1], xml.data(), xml.size());
  mjModel* m = mj_loadXML("chain.xml", &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!m) {
    st.SkipWithError(error);
    return;
  }
  mjData* d = mj_makeData(m);
  const std::vector<double> x = state(n);
  for (int i = 0; i <= n; ++i) {
    // Relative angles and rates from the absolute ones.
    const double prev = i >= 2 ? x[static_cast<size_t>(i - 1)] : 0, prev_rate = i >= 2 ? x[static_cast<size_t>(n + i)] : 0;
    d->qpos[i] = i == 0 ? x[0] : x[static_cast<size_t>(i)] - prev;
    d->qvel[i] = i == 0 ? x[static_cast<size_t>(n + 1)] : x[static_cast<size_t>(n + 1 + i)] - prev_rate;
  }
  d->qfrc_applied[0] = force;
  for (auto _ : st) {
    mj_forward(m, d);  // positions, velocities, M and its factor, bias forces, qacc
    benchmark::DoNotOptimize(d->qacc);
    benchmark::ClobberMemory();
  }
  st.counters["cart_acc"] = d->qacc[0];
  mj_deleteData(d);
  mj_deleteModel(m);
}
#endif

#ifdef EOMC_BENCH_SIMBODY
void run_simbody(benchmark::State& st, int n) {
  const std::vector<double> x = state(n);
  SimbodyChain* chain = simbody_chain_create(n, cart_mass, bob_mass, link_length, gravity, force, x.data(), x.data() + n + 1);
  double cart = 0;
  for (auto _ : st) benchmark::DoNotOptimize(cart = simbody_chain_accelerations(chain));
  st.counters["cart_acc"] = cart;
  simbody_chain_destroy(chain);
}
#endif

}  // namespace

// The chain lengths: EOMC_BENCH_SIZES="5,10" runs fewer (each emitted solver is compiled, or
// found in the cache, before the cases run: the n = 80 one takes minutes to compile at -O2).
std::vector<int> sizes() {
  const char* e = std::getenv("EOMC_BENCH_SIZES");
  if (!e || !*e) return {5, 10, 20, 40, 80};
  std::vector<int> out;
  std::stringstream ss(e);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stoi(item));
  return out;
}

int main(int argc, char** argv) {
  setenv("EOMC_CACHE_DIR", EOMC_BENCH_CACHE, 0);
  std::vector<std::shared_ptr<eomc::rt::MultibodyModel>> keep;
  for (int n : sizes()) {
    const eomc::MultibodyEquations eq = eomc::test::n_link_pendulum_on_cart(n);
    std::ostringstream log;
    auto emitted = eomc::compile_and_load_multibody(eq, eq.model_name, eq.model_name, log);
    auto interpreted = std::make_shared<eomc::rt::MultibodyModel>(std::make_shared<eomc::rt::MultibodyProgram>(eomc::multibody_program(eq)));
    keep.push_back(emitted);
    keep.push_back(interpreted);
    benchmark::RegisterBenchmark(fmt::format("rhs/eomc_emitted/{}", n).c_str(), run_eomc, emitted, n);
    benchmark::RegisterBenchmark(fmt::format("rhs/eomc_interpreted/{}", n).c_str(), run_eomc, interpreted, n);
#ifdef EOMC_BENCH_MUJOCO
    benchmark::RegisterBenchmark(fmt::format("rhs/mujoco/{}", n).c_str(), run_mujoco, n);
#endif
#ifdef EOMC_BENCH_SIMBODY
    benchmark::RegisterBenchmark(fmt::format("rhs/simbody/{}", n).c_str(), run_simbody, n);
#endif
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
