// CVODE's contact releases on the reliability issue's quarter car (ms 250 kg, mu 40 kg,
// ks 16 kN/m, cs 1 kN s/m, kt 160 kN/m, a contact tyre, gravity) over a 0.10 m, 0.1 s
// half-sine bump: the wheel is thrown off just after the crest. CVODE used to return that root
// with the penetration exactly zero, which the side test (g >= 0 is contact) read as no change,
// and recorded the release a step later as "not located". Against the closed form of the
// contact phase (linear, with a sinusoidal input) and dopri5.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include <Eigen/Dense>

#include "test_systems.hpp"
#include "eomc/nonlinear_simulation.hpp"

namespace {

using eomc::rt::Method;
using eomc::rt::NonlinearOptions;
using eomc::rt::NonlinearProblem;
using eomc::rt::NonlinearResult;
using eomc::rt::NonlinearStatus;
using eomc::testing::LiftOffQuarterCar;
using eomc::testing::QuarterCarParameters;

constexpr double bump_height = 0.10, bump_length = 0.1;

QuarterCarParameters issue_car() {
  QuarterCarParameters p;
  p.ms = 250;
  p.mu = 40;
  p.ks = 16000;
  p.cs = 1000;
  p.kt = 160000;
  p.ct = 0;
  p.g = 9.81;
  return p;
}

NonlinearProblem bump(const LiftOffQuarterCar& car) {
  NonlinearProblem p;
  p.inputs = [](double t, Eigen::VectorXd& u) {
    const double w = std::numbers::pi / bump_length;
    const bool on = t >= 0 && t <= bump_length;
    u << (on ? bump_height * std::sin(w * t) : 0.0), (on ? bump_height * w * std::cos(w * t) : 0.0);
  };
  p.breakpoints = {bump_length};
  p.x0 = car.static_equilibrium();
  p.t0 = 0;
  p.t1 = 0.3;
  return p;
}

// The contact phase from the static equilibrium xs: x' = A x + b zr(t) + c with
// zr = a sin(W t) = Im(a e^(iWt)), so x = xs + Im(X e^(iWt)) + e^(At) (x0 - xs - Im X) with
// (iW - A) X = b a, and x0 = xs. e^(At) by A's eigenvectors (its four eigenvalues are distinct).
// The release is the first root of the penetration zr - zu: a scan at 10 us, then bisection.
struct ContactPhase {
  Eigen::Matrix4d A;
  Eigen::Vector4d xs;
  Eigen::Vector4cd X;
  Eigen::Matrix4cd V, Vinv;
  Eigen::Vector4cd lambda;
  double W;

  explicit ContactPhase(const LiftOffQuarterCar& car) {
    const QuarterCarParameters& p = car.parameters();
    const Eigen::Vector4d x0 = car.static_equilibrium();
    const double u[2] = {0, 0};
    car.jacobian(0, x0.data(), u, A.data());
    xs = x0;
    W = std::numbers::pi / bump_length;
    const Eigen::Vector4cd b(0, 0, 0, p.kt / p.mu * bump_height);
    X = (std::complex<double>(0, W) * Eigen::Matrix4cd::Identity() - A.cast<std::complex<double>>()).partialPivLu().solve(b);
    Eigen::EigenSolver<Eigen::Matrix4d> es(A);
    V = es.eigenvectors();
    lambda = es.eigenvalues();
    Vinv = V.inverse();
  }
  Eigen::Vector4d state(double t) const {
    const Eigen::Vector4cd e = (lambda * t).array().exp();
    const Eigen::Vector4d hom = (V * e.asDiagonal() * Vinv * (-X.imag()).cast<std::complex<double>>()).real();
    return xs + (X * std::exp(std::complex<double>(0, W * t))).imag() + hom;
  }
  double penetration(double t) const { return bump_height * std::sin(W * t) - state(t)[1]; }
  double release() const {
    double a = 0, b = 1e-5;
    while (penetration(b) >= 0) {
      a = b;
      b += 1e-5;
    }
    while (b - a > 1e-15) {
      const double c = 0.5 * (a + b);
      if (c <= a || c >= b) break;
      (penetration(c) >= 0 ? a : b) = c;
    }
    return b;
  }
  // How fast the penetration falls at t: zr' - zu'.
  double rate(double t) const { return bump_height * W * std::cos(W * t) - state(t)[3]; }
};

NonlinearOptions options(Method m, double rtol, double atol) {
  NonlinearOptions o;
  o.method = m;
  o.rtol = rtol;
  o.atol = atol;
  o.h = 1e-3;
  return o;
}

TEST(CvodeEvents, ReleaseOverTheBumpIsLocatedAtTheClosedForm) {
  LiftOffQuarterCar car(issue_car());
  const ContactPhase cf(car);
  const double t_release = cf.release(), rate = std::abs(cf.rate(t_release));
  // The closed form: thrown off after the crest (0.05 s), the penetration falling at ~1.6 m/s.
  EXPECT_GT(t_release, 0.05);
  EXPECT_LT(t_release, 0.06);
  ASSERT_GT(rate, 1.0);
  for (const auto& [method, rtol, dz] : {std::tuple{Method::dopri5, 1e-10, 1e-9}, std::tuple{Method::cvode, 1e-10, 3e-8},
                                         std::tuple{Method::cvode, 1e-9, 3e-7}}) {
    const char* name = eomc::rt::method_name(method);
    const NonlinearResult r = simulate_nonlinear(car, bump(car), options(method, rtol, rtol * 1e-3));
    ASSERT_EQ(r.status, NonlinearStatus::ok) << name << ": " << r.message;
    ASSERT_GE(r.events.size(), 2u) << name;  // released, lands again
    const auto& e = r.events[0];
    std::printf("%s at rtol %g: release at %.10f s (%s), closed form %.10f s, difference %.3g s\n", name, rtol, e.t,
                e.located ? "located" : "not located", t_release, e.t - t_release);
    EXPECT_EQ(e.event, 0);
    EXPECT_FALSE(e.rising);
    EXPECT_TRUE(e.located) << name << " at rtol " << rtol;
    EXPECT_LE(e.step_start, e.t);
    // The state error at the root over its crossing rate: dopri5 at rtol 1e-10 within 1e-9 m of
    // the closed form over this 0.06 s, BDF some hundred times its local tolerance (3e-8 m at
    // rtol 1e-10, 3e-7 m at 1e-9).
    EXPECT_NEAR(e.t, t_release, dz / rate) << name << " at rtol " << rtol;
    // Released, then in the air: the next event is the landing.
    EXPECT_TRUE(r.events[1].rising);
    // Every event of the run is a located root.
    long located = 0;
    for (const auto& ev : r.events) located += ev.located ? 1 : 0;
    EXPECT_EQ(located, static_cast<long>(r.events.size())) << name;
  }
}

TEST(CvodeEvents, RootDirectionDecidesTheSideWhenGIsZero) {
  // The two roots of the test above on the same car, but both tyres identical (two functions
  // with the same root): recorded together, once each, every one located, as dopri5 does.
  class Twin : public LiftOffQuarterCar {
   public:
    using LiftOffQuarterCar::LiftOffQuarterCar;
    int n_events() const override { return 2; }
    void events(double t, const double* x, const double* u, double* g) const override {
      LiftOffQuarterCar::events(t, x, u, g);
      g[1] = g[0];
    }
  } car(issue_car());
  for (Method m : {Method::dopri5, Method::cvode}) {
    const NonlinearResult r = simulate_nonlinear(car, bump(car), options(m, 1e-9, 1e-12));
    ASSERT_EQ(r.status, NonlinearStatus::ok) << r.message;
    ASSERT_GE(r.events.size(), 4u);
    ASSERT_EQ(r.events.size() % 2, 0u);
    for (size_t k = 0; k < r.events.size(); k += 2) {
      EXPECT_TRUE(r.events[k].located && r.events[k + 1].located) << eomc::rt::method_name(m) << " " << k;
      EXPECT_EQ(r.events[k].t, r.events[k + 1].t);
      EXPECT_EQ(r.events[k].rising, k % 4 == 2);  // release, landing, release, ...
    }
  }
}

}  // namespace
