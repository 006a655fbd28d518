// From M q'' + C q' + K q = B_y y + B_ydot y' + B_F F to the state space x' = A x + B u
// (x = [q; q'], u = [y; y'; F]), shared by emitted solvers and interpreted model programs, so
// that an emitted solver's source holds no matrix decomposition (it compiles in seconds).
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace eomc::rt {

struct StateSpace {
  Eigen::MatrixXd M, C, K;  // after condensation: the dynamic coordinates'
  Eigen::MatrixXd G;        // q'' = G [q; q'; y; y'; F]
  Eigen::MatrixXd A, B;
  bool ok = false;          // M positive definite and every entry finite
};

// Condenses the massless coordinates `condensed` statically (K_red = K_dd - K_dc K_cc^-1 K_cd,
// likewise the inputs; they carry no mass or damping), then G = M^-1 [-K, -C, B_y, B_ydot, B_F]
// by LDL^T (M symmetric positive definite).
StateSpace state_space(Eigen::MatrixXd M, Eigen::MatrixXd C, Eigen::MatrixXd K, Eigen::MatrixXd By, Eigen::MatrixXd Byd,
                       Eigen::MatrixXd BF, const std::vector<int>& dynamic, const std::vector<int>& condensed);

// The first-order form of q'' = G [q; q'; u] (G of n rows): x = [q; q'], x' = A x + B u with
// A = [0 I; G_q G_v] and B = [0; G_u]. Every linear path (emitted solvers, simulate, the modal
// analysis's state matrix) builds its A and B here.
void companion_form(const Eigen::MatrixXd& G, Eigen::MatrixXd& A, Eigen::MatrixXd& B);

// The interaction system E z = H w (thesis eqs 97-98) solved by LU with partial pivoting.
Eigen::MatrixXd solve_interaction_system(const Eigen::MatrixXd& E, const Eigen::MatrixXd& H);

}  // namespace eomc::rt
