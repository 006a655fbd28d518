// An application of two emitted solvers built by an installed eomc: the tractor's bump run (as
// runtime/examples/tractor_bump.cpp prints it) and a quarter car over a road ramp.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "eomc/input_signals.hpp"
#include "eomc/simulation.hpp"
#include "quarter_car/quarter_car.hpp"
#include "tractor/tractor.hpp"

namespace {

namespace tractor = eomc::generated::tractor;
namespace quarter_car = eomc::generated::quarter_car;

// The left rear wheels meet y33 = y73 = -0.416 sin(4.61 t) for 0 <= t <= 0.6815 s (eq 155); the
// rates y33' and y73' are given, so u(t) is exact at the bump's ends too.
eomc::rt::InputSignals bump() {
  auto on = [](double t) { return t >= 0 && t <= 0.6815; };
  auto y = [on](double t) { return on(t) ? -0.416 * std::sin(4.61 * t) : 0.0; };
  auto y_rate = [on](double t) { return on(t) ? -0.416 * 4.61 * std::cos(4.61 * t) : 0.0; };
  auto u = eomc::rt::InputSignals::of<tractor::System>();
  u.road(tractor::input::y33, y, y_rate).road(tractor::input::y73, y, y_rate);
  return u;
}

// Peak |x[state]| of a run from rest over [0, t1] at 1 ms, a sample every 20 steps.
template <class Model>
double peak(Model& model, eomc::rt::Method method, eomc::rt::InputFunction inputs, std::vector<double> breakpoints,
            double t1, int state) {
  eomc::rt::SimulationProblem p;
  p.A = model.A();
  p.B = model.B();
  p.rhs = [&model](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) {
    dx.resize(x.size());
    return model.rhs(t, x.data(), u.data(), dx.data());
  };
  p.inputs = std::move(inputs);
  p.breakpoints = std::move(breakpoints);
  p.x0 = Eigen::VectorXd::Zero(Model::kStates);
  p.t1 = t1;
  eomc::rt::SimulationOptions o;
  o.method = method;
  o.h = 0.001;
  o.output_every = 20;
  auto r = eomc::rt::simulate(p, o);
  if (r.status != eomc::rt::StepStatus::ok) {
    std::printf("%s\n", r.message.c_str());
    return NAN;
  }
  double m = 0;
  for (const auto& s : r.samples) m = std::fmax(m, std::fabs(s.x[state]));
  return m;
}

}  // namespace

int main() {
  tractor::System soft;
  std::printf("soft axles, RKG at 1 ms: peak |x10| = %.6f ft\n",
              peak(soft, eomc::rt::Method::rkg, bump(), {0.0, 0.6815}, 1.0, tractor::state::x10));
  tractor::System stiff;
  stiff.params().EI *= 10;  // parameters are settable at run time, by the model's names: no regeneration
  stiff.params().JG *= 10;
  stiff.update();
  std::printf("stiff axles, exact LTI at 1 ms: peak |x10| = %.6f ft\n",
              peak(stiff, eomc::rt::Method::exponential, bump(), {0.0, 0.6815}, 1.0, tractor::state::x10));

  // The quarter car over a smooth 5 cm road ramp (a half cosine over 0.1 s); the rate zr' by
  // central difference, as no rate is given: the sprung mass overshoots.
  quarter_car::System car;
  auto ramp = [](double t) { return t <= 0 ? 0.0 : t >= 0.1 ? 0.05 : 0.025 * (1 - std::cos(std::numbers::pi * t / 0.1)); };
  auto road = eomc::rt::InputSignals::of<quarter_car::System>();
  road.road(quarter_car::input::zr, ramp);
  std::printf("quarter car (%s, %s), 5 cm road ramp, exact LTI at 1 ms: peak zs = %.6f m\n",
              quarter_car::System::kCoordinateNames[0], quarter_car::System::kCoordinateNames[1],
              peak(car, eomc::rt::Method::exponential, road, {0.0, 0.1}, 2.0, quarter_car::state::zs));
  return 0;
}
