// The state-space form of a derived linear system, with static condensation.
#include "eomc/state_space.hpp"

namespace eomc::rt {

StateSpace state_space(Eigen::MatrixXd M, Eigen::MatrixXd C, Eigen::MatrixXd K, Eigen::MatrixXd By, Eigen::MatrixXd Byd,
                       Eigen::MatrixXd BF, const std::vector<int>& dynamic, const std::vector<int>& condensed) {
  if (!condensed.empty()) {
    const std::vector<int>& dyn = dynamic;
    const std::vector<int>& con = condensed;
    const Eigen::MatrixXd T = K(dyn, con) * K(con, con).fullPivLu().inverse();  // K_dc K_cc^-1
    By = (By(dyn, Eigen::all) - T * By(con, Eigen::all)).eval();
    BF = (BF(dyn, Eigen::all) - T * BF(con, Eigen::all)).eval();
    Byd = Byd(dyn, Eigen::all).eval();
    K = (K(dyn, dyn) - T * K(con, dyn)).eval();
    M = M(dyn, dyn).eval();
    C = C(dyn, dyn).eval();
  }
  StateSpace s;
  const Eigen::Index n = M.rows(), nu = By.cols() + Byd.cols() + BF.cols();
  Eigen::MatrixXd rhs(n, 2 * n + nu);
  rhs << -K, -C, By, Byd, BF;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  s.G = ldlt.solve(rhs);
  // isPositive() accepts a zero pivot (positive semi-definite), which LDLT's solve then treats as
  // a zero acceleration: a coordinate without mass that was not condensed. Every pivot must be
  // positive.
  s.ok = ldlt.info() == Eigen::Success && ldlt.isPositive() && (ldlt.vectorD().array() > 0).all() && rhs.allFinite() &&
         s.G.allFinite();
  companion_form(s.G, s.A, s.B);
  s.M = std::move(M);
  s.C = std::move(C);
  s.K = std::move(K);
  return s;
}

void companion_form(const Eigen::MatrixXd& G, Eigen::MatrixXd& A, Eigen::MatrixXd& B) {
  const Eigen::Index n = G.rows(), nu = G.cols() - 2 * n;
  A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomRows(n) = G.leftCols(2 * n);
  B = Eigen::MatrixXd::Zero(2 * n, nu);
  B.bottomRows(n) = G.rightCols(nu);
}

Eigen::MatrixXd solve_interaction_system(const Eigen::MatrixXd& E, const Eigen::MatrixXd& H) { return E.partialPivLu().solve(H); }

}  // namespace eomc::rt
