// An application of the generated tractor solver: the thesis's bump run (section VIII) through
// the runtime API, soft axles and axles ten times stiffer, without regenerating anything.
#include <cmath>
#include <cstdio>

#include "eomc/input_signals.hpp"
#include "eomc/simulation.hpp"
#include "tractor/tractor.hpp"

namespace {

namespace tractor = eomc::generated::tractor;
using Tractor = tractor::System;

// The left rear wheels meet y33 = y73 = -0.416 sin(4.61 t) for 0 <= t <= 0.6815 s (eq 155),
// with their rates given (exact at the bump's ends, where a difference quotient would straddle
// the kink).
eomc::rt::InputSignals bump() {
  auto on = [](double t) { return t >= 0 && t <= 0.6815; };
  auto y = [on](double t) { return on(t) ? -0.416 * std::sin(4.61 * t) : 0.0; };
  auto y_rate = [on](double t) { return on(t) ? -0.416 * 4.61 * std::cos(4.61 * t) : 0.0; };
  auto u = eomc::rt::InputSignals::of<Tractor>();
  u.road(tractor::input::y33, y, y_rate).road(tractor::input::y73, y, y_rate);
  return u;
}

double peak_x10(Tractor& model, eomc::rt::Method method) {
  eomc::rt::SimulationProblem p;
  p.A = model.A();
  p.B = model.B();
  p.rhs = [&model](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) {
    dx.resize(x.size());
    return model.rhs(t, x.data(), u.data(), dx.data());
  };
  p.inputs = bump();
  p.breakpoints = {0.0, 0.6815};
  p.x0 = Eigen::VectorXd::Zero(Tractor::kStates);
  p.t1 = 1.0;
  eomc::rt::SimulationOptions o;
  o.method = method;
  o.h = 0.001;
  o.output_every = 20;
  auto r = eomc::rt::simulate(p, o);
  if (r.status != eomc::rt::StepStatus::ok) {
    std::printf("%s\n", r.message.c_str());
    return NAN;
  }
  double peak = 0;
  for (const auto& s : r.samples) peak = std::fmax(peak, std::fabs(s.x[tractor::state::x10]));
  return peak;
}

}  // namespace

int main() {
  Tractor soft;
  std::printf("soft axles, RKG at 1 ms: peak |x10| = %.6f ft\n", peak_x10(soft, eomc::rt::Method::rkg));
  Tractor stiff;
  stiff.params().EI *= 10;  // parameters are settable at run time, by the model's names: no regeneration
  stiff.params().JG *= 10;
  stiff.update();
  std::printf("stiff axles, exact LTI at 1 ms: peak |x10| = %.6f ft\n", peak_x10(stiff, eomc::rt::Method::exponential));
  std::printf("stiff axles, RKG at 1 ms: ");
  peak_x10(stiff, eomc::rt::Method::rkg);  // prints the stability diagnosis
  return 0;
}
