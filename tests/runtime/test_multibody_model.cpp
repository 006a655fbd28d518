// rt::MultibodyModel interpreted from hand-written equations with closed forms: the rhs equals
// the textbook accelerations, the exact Jacobian agrees with central differences, parameters
// set by name reach the derived ones, a singular M is refused with its time, and a dopri5 run
// of the simple pendulum keeps its energy and has the elliptic-integral period.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "eomc/jacobian_check.hpp"
#include "eomc/multibody_model.hpp"
#include "eomc/nonlinear_simulation.hpp"
#include "multibody_test_models.hpp"
#include "output/multibody_program.hpp"

namespace {

using eomc::rt::MultibodyModel;

std::shared_ptr<MultibodyModel> interpreted(const eomc::MultibodyEquations& eq) {
  return std::make_shared<MultibodyModel>(std::make_shared<eomc::rt::MultibodyProgram>(eomc::multibody_program(eq)));
}

double relative(double a, double b) { return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-300}); }

TEST(MultibodyModel, SimplePendulumRhsIsTheClosedForm) {
  auto model = interpreted(eomc::test::simple_pendulum(1.3, 0.7, 9.81));
  ASSERT_EQ(model->n_states(), 2);
  EXPECT_STREQ(model->state_name(1), "theta_dot");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int k = 0; k < 20; ++k) {
    double x[2] = {U(rng), U(rng)}, dx[2];
    ASSERT_EQ(model->rhs(0, x, nullptr, dx), 0);
    EXPECT_EQ(dx[0], x[1]);
    EXPECT_LE(relative(dx[1], -9.81 / 0.7 * std::sin(x[0])), 1e-14) << x[0];
  }
}

TEST(MultibodyModel, DoublePendulumRhsIsTheClosedForm) {
  auto model = interpreted(eomc::test::double_pendulum());
  const double m1 = 1.2, m2 = 0.8, l1 = 0.9, l2 = 0.6, g = 9.81;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int k = 0; k < 20; ++k) {
    double x[4] = {U(rng), U(rng), U(rng), U(rng)}, dx[4];
    ASSERT_EQ(model->rhs(0, x, nullptr, dx), 0);
    // The textbook solution (absolute angles).
    const double d = x[0] - x[1], w1 = x[2], w2 = x[3];
    const double den = 2 * m1 + m2 - m2 * std::cos(2 * d);
    const double a1 = (-g * (2 * m1 + m2) * std::sin(x[0]) - m2 * g * std::sin(x[0] - 2 * x[1]) -
                       2 * std::sin(d) * m2 * (w2 * w2 * l2 + w1 * w1 * l1 * std::cos(d))) / (l1 * den);
    const double a2 = 2 * std::sin(d) * (w1 * w1 * l1 * (m1 + m2) + g * (m1 + m2) * std::cos(x[0]) + w2 * w2 * l2 * m2 * std::cos(d)) / (l2 * den);
    EXPECT_NEAR(dx[2], a1, 1e-12 * std::max(1.0, std::fabs(a1)));
    EXPECT_NEAR(dx[3], a2, 1e-12 * std::max(1.0, std::fabs(a2)));
  }
}

TEST(MultibodyModel, PendulumOnCartRhsIsTheClosedForm) {
  auto model = interpreted(eomc::test::pendulum_on_cart());
  const double mc = 2.0, m = 0.5, l = 0.8, g = 9.81;
  ASSERT_EQ(model->n_inputs(), 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int k = 0; k < 20; ++k) {
    double x[4] = {U(rng), U(rng), U(rng), U(rng)}, u[1] = {U(rng)}, dx[4];
    ASSERT_EQ(model->rhs(0, x, u, dx), 0);
    const double s = std::sin(x[1]), c = std::cos(x[1]), w = x[3];
    const double den = mc + m * s * s;
    const double xdd = (u[0] + m * s * (l * w * w + g * c)) / den;
    const double thdd = (-u[0] * c - m * l * w * w * c * s - (mc + m) * g * s) / (l * den);
    EXPECT_NEAR(dx[2], xdd, 1e-12 * std::max(1.0, std::fabs(xdd)));
    EXPECT_NEAR(dx[3], thdd, 1e-12 * std::max(1.0, std::fabs(thdd)));
  }
}

// The exact Jacobian against central differences (rt::compare_jacobian, step eps^(1/3)): the
// worst relative entry error stays below 1e-6 at random states of all three models.
TEST(MultibodyModel, JacobianAgreesWithFiniteDifferences) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-2, 2);
  for (const auto& eq : {eomc::test::simple_pendulum(), eomc::test::double_pendulum(), eomc::test::pendulum_on_cart()}) {
    auto model = interpreted(eq);
    for (int k = 0; k < 5; ++k) {
      Eigen::VectorXd x(model->n_states()), u(model->n_inputs());
      for (auto& v : x) v = U(rng);
      for (auto& v : u) v = U(rng);
      auto c = eomc::rt::compare_jacobian(*model, 0.0, x, u);
      ASSERT_TRUE(c.ok) << eq.model_name;
      EXPECT_LT(c.max_error, 1e-6) << eq.model_name << " entry (" << c.row << ", " << c.col << "): " << c.exact << " vs " << c.numeric;
    }
  }
}

TEST(MultibodyModel, ParametersByNameReachTheDerivedOnes) {
  auto model = interpreted(eomc::test::simple_pendulum(1.3, 0.7, 9.81));
  ASSERT_EQ(model->derived_values().size(), 1u);
  EXPECT_NEAR(model->derived_values()[0], 1.3 * 0.49, 1e-15);
  ASSERT_TRUE(model->set_parameter("l", 2.0));
  EXPECT_FALSE(model->set_parameter("length", 2.0));
  EXPECT_NEAR(model->derived_values()[0], 1.3 * 4.0, 1e-15);
  double x[2] = {0.4, 0}, dx[2];
  ASSERT_EQ(model->rhs(0, x, nullptr, dx), 0);
  EXPECT_LE(relative(dx[1], -9.81 / 2.0 * std::sin(0.4)), 1e-15);
  double out[4];
  model->outputs(0, x, nullptr, out);
  EXPECT_LE(relative(out[0], 2.0 * std::sin(0.4)), 1e-15);
  EXPECT_LE(relative(out[3], dx[1]), 1e-15);  // the output that reads q''
}

TEST(MultibodyModel, RefusesAMassMatrixThatIsNotPositiveDefinite) {
  auto model = interpreted(eomc::test::simple_pendulum(1.3, 0.7, 9.81));
  ASSERT_TRUE(model->set_parameter("m", 0.0));
  double x[2] = {0.4, 0}, dx[2], J[4];
  EXPECT_GT(model->rhs(0.5, x, nullptr, dx), 0);
  EXPECT_NE(model->last_error().find("not positive definite at t = 0.5"), std::string::npos) << model->last_error();
  EXPECT_NE(model->last_error().find("theta"), std::string::npos);
  EXPECT_GT(model->jacobian(0.5, x, nullptr, J), 0);
  ASSERT_TRUE(model->set_parameter("m", -1.0));
  EXPECT_GT(model->rhs(0.5, x, nullptr, dx), 0);
}

TEST(MultibodyModel, LdltSolvesASymmetricPositiveDefiniteSystem) {
  // A = [[4, 2, 0.4], [2, 5, 1], [0.4, 1, 3]] packed; x = A^-1 b against Eigen.
  double A[6] = {4, 2, 5, 0.4, 1, 3}, d[3], b[3] = {1, -2, 0.5};
  Eigen::Matrix3d E;
  E << 4, 2, 0.4, 2, 5, 1, 0.4, 1, 3;
  Eigen::Vector3d expected = E.ldlt().solve(Eigen::Vector3d(1, -2, 0.5));
  ASSERT_EQ(eomc::rt::ldlt_factor(3, A, d), -1);
  eomc::rt::ldlt_solve(3, A, d, b);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], expected[i], 1e-15);
  double S[3] = {1, 1, 1}, ds[2];  // [[1, 1], [1, 1]]: singular, pivot 1
  EXPECT_EQ(eomc::rt::ldlt_factor(2, S, ds), 1);
}

eomc::rt::NonlinearOptions tight() {
  eomc::rt::NonlinearOptions o;
  o.method = eomc::rt::Method::dopri5;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.h = 1e-3;
  o.output_interval = 0.01;
  o.record_steps = true;
  return o;
}

// 2 rad amplitude: energy kept to 1e-9 relative over 10 periods (dopri5, rtol 1e-12), and the
// period 4 sqrt(l/g) K(sin(1)) to 1e-8 relative. The period is measured, not assumed: the
// trace brackets the second return of theta' to zero, Newton steps on theta'(t) (fresh runs to
// each iterate, theta'' from the rhs) refine it.
TEST(MultibodyModel, SimplePendulumKeepsEnergyAndHasTheEllipticPeriod) {
  const double l = 0.7, g = 9.81;
  auto model = interpreted(eomc::test::simple_pendulum(1.3, l, g));
  const double T = 4 * std::sqrt(l / g) * std::comp_ellint_1(std::sin(1.0));
  eomc::rt::NonlinearProblem p;
  p.x0 = Eigen::Vector2d(2.0, 0.0);
  p.t0 = 0;
  p.t1 = 10.5 * T;
  auto r = eomc::rt::simulate_nonlinear(*model, p, tight());
  ASSERT_EQ(r.status, eomc::rt::NonlinearStatus::ok) << r.message;
  auto energy = [&](const Eigen::VectorXd& x) {
    double out[4];
    model->outputs(0, x.data(), nullptr, out);
    return out[2];
  };
  const double E0 = energy(p.x0);
  double worst = 0;
  for (const auto& s : r.samples) worst = std::max(worst, std::fabs(energy(s.x) - E0) / std::fabs(E0));
  std::printf("energy: worst relative drift %.3g over %zu samples, %ld steps\n", worst, r.samples.size(), r.accepted_steps);
  EXPECT_LE(worst, 1e-9);

  // theta' goes from > 0 to <= 0 again at the end of the first period.
  double a = 0, b = 0;
  for (size_t k = 1; k < r.steps.size(); ++k)
    if (r.steps[k - 1].t > 0.75 * T / 2 && r.steps[k - 1].x[1] > 0 && r.steps[k].x[1] <= 0) {
      a = r.steps[k - 1].t, b = r.steps[k].t;
      break;
    }
  ASSERT_GT(b, a);
  double t = 0.5 * (a + b);
  for (int it = 0; it < 4; ++it) {
    p.t1 = t;
    auto run = eomc::rt::simulate_nonlinear(*model, p, tight());
    ASSERT_EQ(run.status, eomc::rt::NonlinearStatus::ok) << run.message;
    const Eigen::VectorXd& x = run.samples.back().x;
    double dx[2];
    ASSERT_EQ(model->rhs(t, x.data(), nullptr, dx), 0);
    t -= x[1] / dx[1];
  }
  std::printf("period: %.15g measured, %.15g = 4 sqrt(l/g) K(sin 1), relative %.3g\n", t, T, std::fabs(t - T) / T);
  EXPECT_LE(std::fabs(t - T) / T, 1e-8);
}

}  // namespace
