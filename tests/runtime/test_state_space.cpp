// The state space of M q'' + C q' + K q = B_y y + B_ydot y' + B_F F (state_space.hpp) against
// hand algebra: the block form of A and B, static condensation of a massless node (springs in
// series), a mass matrix that is not positive definite, and the interaction system's solve.
#include <gtest/gtest.h>

#include <limits>

#include <Eigen/Dense>

#include "eomc/state_space.hpp"

namespace {

using eomc::rt::StateSpace;

TEST(StateSpace, BlockFormOfTwoMasses) {
  // Two masses on springs k1 (to the road y) and k2 (between them), dampers c1, c2, a force F
  // on the second mass.
  const double m1 = 40, m2 = 250, k1 = 2e5, k2 = 2e4, c1 = 100, c2 = 1500;
  Eigen::MatrixXd M(2, 2), C(2, 2), K(2, 2), By(2, 1), Byd(2, 1), BF(2, 1);
  M << m1, 0, 0, m2;
  C << c1 + c2, -c2, -c2, c2;
  K << k1 + k2, -k2, -k2, k2;
  By << k1, 0;
  Byd << c1, 0;
  BF << 0, 1;
  const StateSpace s = eomc::rt::state_space(M, C, K, By, Byd, BF, {0, 1}, {});
  ASSERT_TRUE(s.ok);
  ASSERT_EQ(s.A.rows(), 4);
  ASSERT_EQ(s.B.cols(), 3);
  // A = [0 I; -M^-1 K, -M^-1 C], B = [0; M^-1 [By Byd BF]]: M is diagonal, so each entry is one
  // division (the LDL^T solve of a diagonal matrix divides too): equal to 1 ulp-level, 1e-15.
  Eigen::MatrixXd A(4, 4), B(4, 3);
  A << 0, 0, 1, 0,  //
      0, 0, 0, 1,   //
      -(k1 + k2) / m1, k2 / m1, -(c1 + c2) / m1, c2 / m1,  //
      k2 / m2, -k2 / m2, c2 / m2, -c2 / m2;
  B << 0, 0, 0,  //
      0, 0, 0,   //
      k1 / m1, c1 / m1, 0,  //
      0, 0, 1 / m2;
  EXPECT_LE((s.A - A).cwiseAbs().maxCoeff(), 1e-15 * A.cwiseAbs().maxCoeff());
  EXPECT_LE((s.B - B).cwiseAbs().maxCoeff(), 1e-15 * B.cwiseAbs().maxCoeff());
  // G = q'' over [q; q'; y; y'; F]: the bottom rows of [A B].
  ASSERT_EQ(s.G.cols(), 7);
  EXPECT_EQ(s.G.leftCols(4), s.A.bottomRows(2));
  EXPECT_EQ(s.G.rightCols(3), s.B.bottomRows(2));
  EXPECT_EQ(s.M, M);  // nothing condensed: the matrices as given
  EXPECT_EQ(s.K, K);
}

TEST(StateSpace, CondensedMasslessNodeIsSpringsInSeries) {
  // A mass m on q0, a massless node q1 on k1 to the ground, k2 between q1 and q0, a force F on
  // the node: condensing q1 gives the series stiffness k1 k2 / (k1 + k2) and the share
  // k2 / (k1 + k2) of F reaching the mass (K_dc K_cc^-1 B_c, by hand).
  const double m = 2, k1 = 300, k2 = 600;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2, 2), C = Eigen::MatrixXd::Zero(2, 2), K(2, 2);
  M(0, 0) = m;
  K << k2, -k2, -k2, k1 + k2;
  Eigen::MatrixXd By = Eigen::MatrixXd::Zero(2, 0), Byd = Eigen::MatrixXd::Zero(2, 0), BF(2, 1);
  BF << 0, 1;
  const StateSpace s = eomc::rt::state_space(M, C, K, By, Byd, BF, {0}, {1});
  ASSERT_TRUE(s.ok);
  ASSERT_EQ(s.A.rows(), 2);
  const double ks = k1 * k2 / (k1 + k2);  // 200
  EXPECT_NEAR(s.K(0, 0), ks, 1e-12 * ks);
  EXPECT_NEAR(s.A(1, 0), -ks / m, 1e-12 * ks / m);
  EXPECT_EQ(s.A(0, 1), 1.0);
  EXPECT_NEAR(s.B(1, 0), k2 / (k1 + k2) / m, 1e-15);
  EXPECT_EQ(s.B(0, 0), 0.0);
}

TEST(StateSpace, MassMatrixNotPositiveDefiniteIsNotOk) {
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(2, 2), E = Eigen::MatrixXd::Zero(2, 0);
  Eigen::MatrixXd M(2, 2);
  M << 1, 0, 0, -1;
  EXPECT_FALSE(eomc::rt::state_space(M, Z, Eigen::MatrixXd::Identity(2, 2), E, E, E, {0, 1}, {}).ok);
  M << 1, 0, 0, 0;  // a coordinate without mass that was not condensed
  EXPECT_FALSE(eomc::rt::state_space(M, Z, Eigen::MatrixXd::Identity(2, 2), E, E, E, {0, 1}, {}).ok);
  M << 1, 0, 0, 1;
  Eigen::MatrixXd K = Eigen::MatrixXd::Identity(2, 2);
  K(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(eomc::rt::state_space(M, Z, K, E, E, E, {0, 1}, {}).ok);
}

TEST(StateSpace, InteractionSystemSolve) {
  // E z = H with E needing a row exchange (E(0, 0) = 0) and a known solution.
  Eigen::Matrix3d E;
  E << 0, 2, 1, 1, 1, 0, 3, 0, 1;
  Eigen::MatrixXd Z(3, 2);
  Z << 1, -2, 0.5, 4, -3, 0.25;
  const Eigen::MatrixXd H = E * Z;
  const Eigen::MatrixXd z = eomc::rt::solve_interaction_system(E, H);
  EXPECT_LE((z - Z).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
