// Undamped and damped modes by Eigen's generalized symmetric and general eigensolvers.
#include "eomc/modal_analysis.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "eomc/state_space.hpp"

namespace eomc::rt {

ModalResult modal_analysis(const Eigen::MatrixXd& M, const Eigen::MatrixXd& C, const Eigen::MatrixXd& K, double zero_tolerance) {
  ModalResult r;
  r.zero_tolerance = zero_tolerance;
  const Eigen::Index n = M.rows();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(K, M);  // A x = lambda B x, B = M > 0
  const Eigen::VectorXd& w2 = ges.eigenvalues();
  const double scale = w2.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < n; ++j) {
    UndampedMode m;
    m.eigenvalue = w2[j];
    m.zero_mode = std::fabs(w2[j]) <= zero_tolerance * scale;
    m.frequency_hz = m.zero_mode ? 0.0 : std::sqrt(std::max(w2[j], 0.0)) / (2 * M_PI);
    Eigen::VectorXd v = ges.eigenvectors().col(j);
    v /= std::sqrt(v.dot(M * v));  // Eigen already normalizes to v^T M v = 1; make it exact
    Eigen::Index big;
    v.cwiseAbs().maxCoeff(&big);
    if (v[big] < 0) v = -v;
    m.shape = v;
    r.zero_modes += m.zero_mode;
    const double res = (K * v - w2[j] * (M * v)).norm() / (std::max(1e-300, K.norm()) * v.norm());
    r.residual = std::max(r.residual, res);
    r.undamped.push_back(std::move(m));
  }
  // State matrix [[0, I], [-M^-1 K, -M^-1 C]].
  Eigen::MatrixXd G(n, 2 * n), A, B;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  G.leftCols(n) = -ldlt.solve(K);
  G.rightCols(n) = -ldlt.solve(C);
  companion_form(G, A, B);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    std::complex<double> l = es.eigenvalues()[i];
    if (l.imag() < 0) continue;  // one per conjugate pair
    double mag = std::abs(l);
    r.damped.push_back({l, mag / (2 * M_PI), l.imag() / (2 * M_PI), mag > 0 ? -l.real() / mag : 0.0});
  }
  double largest = 0;
  for (const auto& m : r.damped) largest = std::max(largest, std::abs(m.eigenvalue));
  for (auto& m : r.damped) {
    if (std::abs(m.eigenvalue) <= std::sqrt(zero_tolerance) * largest) {
      m = DampedMode{{0.0, 0.0}, 0.0, 0.0, 0.0, true};
      continue;
    }
    double re = m.eigenvalue.real(), im = m.eigenvalue.imag();
    if (std::fabs(re) <= damped_noise_floor * largest) re = 0;
    if (std::fabs(im) <= damped_noise_floor * largest) im = 0;
    double mag = std::abs(std::complex<double>(re, im));
    double zeta = mag > 0 && re != 0 ? -re / mag : 0.0;  // never -0
    m = DampedMode{{re, im}, mag / (2 * M_PI), im / (2 * M_PI), zeta, false};
  }
  std::sort(r.damped.begin(), r.damped.end(), [](const DampedMode& a, const DampedMode& b) {
    return std::abs(a.eigenvalue) != std::abs(b.eigenvalue) ? std::abs(a.eigenvalue) < std::abs(b.eigenvalue)
                                                              : a.eigenvalue.real() < b.eigenvalue.real();
  });
  return r;
}

std::vector<double> energy_shares(const Eigen::VectorXd& v, const std::vector<Eigen::MatrixXd>& parts) {
  double total = 0;
  std::vector<double> e;
  for (const auto& p : parts) {
    e.push_back(v.dot(p * v));
    total += e.back();
  }
  for (auto& x : e) x = total > 0 ? x / total : 0;
  return e;
}

}  // namespace eomc::rt
