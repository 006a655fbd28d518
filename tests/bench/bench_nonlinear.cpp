// CVODE (BDF, exact Jacobian) against dopri5 on a stiff nonlinear model: the quarter car with a
// stiff, heavily damped lift-off tyre (kt x 1e4) over a smooth bump, as in
// NonlinearStiffTyre.CvodeTakesFarFewerStepsThanDopri5. The counters report the steps taken.
#include <benchmark/benchmark.h>

#include <cmath>

#include "eomc/nonlinear_simulation.hpp"
#include "test_systems.hpp"

namespace {

using eomc::rt::Method;

void stiff_run(benchmark::State& state, Method method) {
  eomc::testing::QuarterCarParameters p;
  p.kt *= 1e4;
  p.ct = 1e6;
  p.cs = 1500;
  eomc::testing::LiftOffQuarterCar car(p);
  eomc::rt::NonlinearProblem prob;
  prob.inputs = [](double t, Eigen::VectorXd& u) {
    const double a = 0.02, t0 = 0.1, T = 0.2, w = 2 * M_PI / T;
    const bool on = t > t0 && t < t0 + T;
    u << (on ? 0.5 * a * (1 - std::cos(w * (t - t0))) : 0.0), (on ? 0.5 * a * w * std::sin(w * (t - t0)) : 0.0);
  };
  prob.breakpoints = {0.1, 0.3};
  prob.x0 = car.static_equilibrium();
  prob.t1 = 1.0;
  eomc::rt::NonlinearOptions o;
  o.method = method;
  o.rtol = 1e-7;
  o.atol = 1e-10;
  o.output_interval = 5e-3;
  o.record_steps = false;
  long steps = 0;
  for (auto _ : state) {
    auto r = eomc::rt::simulate_nonlinear(car, prob, o);
    if (r.status != eomc::rt::NonlinearStatus::ok) state.SkipWithError(r.message.c_str());
    steps = r.accepted_steps;
    benchmark::DoNotOptimize(r.samples.back().x.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
}

void BM_StiffTyre_Cvode(benchmark::State& s) { stiff_run(s, Method::cvode); }
void BM_StiffTyre_Dopri5(benchmark::State& s) { stiff_run(s, Method::dopri5); }
BENCHMARK(BM_StiffTyre_Cvode)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StiffTyre_Dopri5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
