// Hand-written nonlinear models for the tests and benchmarks of the nonlinear runtime: a quarter
// car whose tyre lifts off, and an oscillator between two bump stops.
#pragma once

#include <algorithm>
#include <cmath>
#include <ostream>

#include <Eigen/Dense>

#include "eomc/nonlinear_model.hpp"
#include "eomc/simulation.hpp"

namespace eomc::rt {
// Parameterized tests over methods print the method's name, not its bytes.
inline void PrintTo(Method m, std::ostream* os) { *os << method_name(m); }
}  // namespace eomc::rt

namespace eomc::testing {

// Quarter car under gravity: sprung mass ms on the suspension (ks, cs) on the unsprung mass mu,
// whose tyre is a unilateral spring-damper (kt, ct) on the road: it pushes while the tyre is
// compressed (penetration p = zr - zu > 0) and carries nothing while lifted. Coordinates are
// measured upwards from the unstressed reference (both springs unstressed with zr = 0).
// States [zs, zu, zs', zu'], inputs [zr, zr'], outputs [tyre force, suspension force],
// one switching function: the tyre's penetration p.
struct QuarterCarParameters {
  double ms = 400, mu = 40, ks = 20000, cs = 0, kt = 200000, ct = 0, g = 9.81;
};

class LiftOffQuarterCar : public rt::NonlinearModel {
 public:
  explicit LiftOffQuarterCar(QuarterCarParameters p = {}) : p_(p) {}
  const QuarterCarParameters& parameters() const { return p_; }

  const char* model_name() const override { return "lift_off_quarter_car"; }
  int n_states() const override { return 4; }
  int n_inputs() const override { return 2; }
  int n_outputs() const override { return 2; }
  const char* state_name(int i) const override {
    static const char* names[] = {"zs", "zu", "zs_dot", "zu_dot"};
    return names[i];
  }
  const char* input_name(int i) const override { return i == 0 ? "zr" : "zr_dot"; }
  const char* output_name(int i) const override { return i == 0 ? "tyre_force" : "suspension_force"; }

  // The tyre's force on the wheel (upwards) and the suspension's tension.
  double tyre_force(const double* x, const double* u) const {
    const double pen = u[0] - x[1];
    return pen > 0 ? p_.kt * pen + p_.ct * (u[1] - x[3]) : 0.0;
  }
  double suspension_tension(const double* x) const { return p_.ks * (x[0] - x[1]) + p_.cs * (x[2] - x[3]); }

  int rhs(double, const double* x, const double* u, double* dx) const override {
    const double fs = suspension_tension(x), ft = tyre_force(x, u);
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = (-fs - p_.ms * p_.g) / p_.ms;
    dx[3] = (fs + ft - p_.mu * p_.g) / p_.mu;
    return 0;
  }
  int jacobian(double, const double* x, const double* u, double* J) const override {
    const bool contact = u[0] - x[1] >= 0;  // the contact branch on the surface (the contract)
    const double kt = contact ? p_.kt : 0, ct = contact ? p_.ct : 0;
    const double ks = p_.ks, cs = p_.cs, ms = p_.ms, mu = p_.mu;
    auto at = [J](int i, int j) -> double& { return J[i + 4 * j]; };
    std::fill(J, J + 16, 0.0);
    at(0, 2) = 1;
    at(1, 3) = 1;
    at(2, 0) = -ks / ms, at(2, 1) = ks / ms, at(2, 2) = -cs / ms, at(2, 3) = cs / ms;
    at(3, 0) = ks / mu, at(3, 1) = -(ks + kt) / mu, at(3, 2) = cs / mu, at(3, 3) = -(cs + ct) / mu;
    return 0;
  }
  void outputs(double, const double* x, const double* u, double* out) const override {
    out[0] = tyre_force(x, u);
    out[1] = suspension_tension(x);
  }
  int n_events() const override { return 1; }
  const char* event_name(int) const override { return "tyre"; }
  void events(double, const double* x, const double* u, double* g) const override { g[0] = u[0] - x[1]; }

  // Static equilibrium on a level road at zr = 0: the tyre carries both weights, the suspension
  // the sprung one (hand statics).
  Eigen::VectorXd static_equilibrium() const {
    const double zu = -(p_.ms + p_.mu) * p_.g / p_.kt;
    const double zs = zu - p_.ms * p_.g / p_.ks;
    return Eigen::Vector4d(zs, zu, 0, 0);
  }

 private:
  QuarterCarParameters p_;
};

// A mass on a spring k0 between two bump stops kb with a clearance c on either side: zero stop
// force for |x| <= c, kb (|x| - c) against the motion outside. Undamped, so its energy
// E = m v^2 / 2 + k0 x^2 / 2 + kb max(0, |x| - c)^2 / 2 is constant. States [x, x'], no inputs;
// switching functions x - c (upper stop) and -x - c (lower stop).
class BumpStopOscillator : public rt::NonlinearModel {
 public:
  double m = 2, k0 = 50, kb = 5000, c = 0.01;

  const char* model_name() const override { return "bump_stop_oscillator"; }
  int n_states() const override { return 2; }
  int n_inputs() const override { return 0; }
  int n_outputs() const override { return 1; }
  const char* state_name(int i) const override { return i == 0 ? "x" : "x_dot"; }
  const char* input_name(int) const override { return ""; }
  const char* output_name(int) const override { return "stop_force"; }

  double stop_force(double x) const { return x > c ? -kb * (x - c) : x < -c ? -kb * (x + c) : 0.0; }
  double energy(const Eigen::VectorXd& s) const {
    const double over = std::max(0.0, std::abs(s[0]) - c);
    return 0.5 * m * s[1] * s[1] + 0.5 * k0 * s[0] * s[0] + 0.5 * kb * over * over;
  }

  int rhs(double, const double* x, const double*, double* dx) const override {
    dx[0] = x[1];
    dx[1] = (-k0 * x[0] + stop_force(x[0])) / m;
    return 0;
  }
  int jacobian(double, const double* x, const double*, double* J) const override {
    const bool stop = x[0] - c >= 0 || -x[0] - c >= 0;
    J[0] = 0, J[1] = -(k0 + (stop ? kb : 0)) / m, J[2] = 1, J[3] = 0;
    return 0;
  }
  void outputs(double, const double* x, const double*, double* out) const override { out[0] = stop_force(x[0]); }
  int n_events() const override { return 2; }
  const char* event_name(int k) const override { return k == 0 ? "upper_stop" : "lower_stop"; }
  void events(double, const double* x, const double*, double* g) const override {
    g[0] = x[0] - c;
    g[1] = -x[0] - c;
  }
};

}  // namespace eomc::testing
