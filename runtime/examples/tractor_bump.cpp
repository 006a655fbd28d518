// An application of the generated tractor solver: the thesis's bump run (section VIII) through
// the runtime API, soft axles and axles ten times stiffer, without regenerating anything.
#include <cmath>
#include <cstdio>

#include "eomc/simulation.hpp"
#include "tractor/tractor.hpp"

namespace {

using Tractor = eomc::generated::tractor::System;

// The left rear wheels meet y33 = y73 = -0.416 sin(4.61 t) for 0 <= t <= 0.6815 s (eq 155).
void bump(double t, Eigen::VectorXd& u) {
  u.setZero();
  if (t < 0 || t > 0.6815) return;
  const int y33 = 8, y73 = 14, rates = Tractor::kRoadInputs;  // input order: y11 y12 y13 y21 ...
  u[y33] = u[y73] = -0.416 * std::sin(4.61 * t);
  u[rates + y33] = u[rates + y73] = -0.416 * 4.61 * std::cos(4.61 * t);
}

double peak_x10(Tractor& model, eomc::rt::Method method) {
  eomc::rt::SimulationProblem p;
  p.A = model.A();
  p.B = model.B();
  p.rhs = [&model](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) {
    dx.resize(x.size());
    return model.rhs(t, x.data(), u.data(), dx.data());
  };
  p.inputs = bump;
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
  for (const auto& s : r.samples) peak = std::fmax(peak, std::fabs(s.x[9]));  // x10
  return peak;
}

}  // namespace

int main() {
  Tractor soft;
  std::printf("soft axles, RKG at 1 ms: peak |x10| = %.6f ft\n", peak_x10(soft, eomc::rt::Method::rkg));
  Tractor stiff;
  stiff.params().P_EI *= 10;  // parameters are settable at run time: no regeneration
  stiff.params().P_JG *= 10;
  stiff.update();
  std::printf("stiff axles, exact LTI at 1 ms: peak |x10| = %.6f ft\n", peak_x10(stiff, eomc::rt::Method::exponential));
  std::printf("stiff axles, RKG at 1 ms: ");
  peak_x10(stiff, eomc::rt::Method::rkg);  // prints the stability diagnosis
  return 0;
}
