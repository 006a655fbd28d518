// Exact LTI stepping by one matrix exponential per step size.
#include "eomc/lti_exponential.hpp"

#include <cmath>
#include <limits>

#include <Eigen/SparseCore>

namespace eomc::rt {

namespace {

// A diagonal balancing X = D Xb D^-1 with powers of two (Parlett and Reinsch 1969, as LAPACK's
// gebal without permutations): returns Xb, D in d. D is exact, so e^X = D e^Xb D^-1 loses nothing.
Eigen::MatrixXd balance(Eigen::MatrixXd X, Eigen::VectorXd& d) {
  const Eigen::Index n = X.rows();
  d = Eigen::VectorXd::Ones(n);
  for (bool changed = true; changed;) {
    changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = X.col(i).cwiseAbs().sum() - std::fabs(X(i, i)), r = X.row(i).cwiseAbs().sum() - std::fabs(X(i, i));
      if (c == 0 || r == 0) continue;
      const double total = c + r;
      double f = 1;
      while (c < r / 2) c *= 2, r /= 2, f *= 2;
      while (c >= r * 2) c /= 2, r *= 2, f /= 2;
      if (c + r < 0.95 * total) {
        d[i] *= f;
        X.row(i) /= f;
        X.col(i) *= f;
        changed = true;
      }
    }
  }
  return X;
}

// e^X for X = [[X11, X12], [0, X22]] (X11 n x n; the augmented matrix) by scaling and squaring
// with a Taylor polynomial: e^X = T_m(X / 2^s)^(2^s), T_m by Horner's rule whose every product
// is sparse X times a dense matrix (X is mostly zero: A's pattern, B's columns, the shifts), the
// squarings blockwise ([[E, F], [0, G]]^2 = [[E^2, E F + F G], [0, G^2]], the zero block never
// formed). s and m minimize the work under theta^(m+1) / (m+1)! <= 1e-18, theta = |X|_1 / 2^s:
// the remainder is below rounding at theta ~ 2, where the series does not cancel. For the x100
// tractor at 1 ms (size 90, |X|_1 = 16.4 balanced) this is a third of the products of Eigen's
// dense Pade 13 with its solve (in multiply-adds).
Eigen::MatrixXd taylor_exp_block_upper(const Eigen::MatrixXd& X, Eigen::Index n) {
  const Eigen::Index size = X.rows(), r = size - n;
  const Eigen::SparseMatrix<double> S0 = X.sparseView();
  const double norm = X.cwiseAbs().colwise().sum().maxCoeff();
  const double product = static_cast<double>(S0.nonZeros()) * static_cast<double>(size);
  const double square = static_cast<double>(n * n * n + n * n * r + n * r * r + r * r * r);
  int best_s = 0, best_m = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= 60; ++s) {
    const double theta = std::ldexp(norm, -s);
    int m = 0;
    for (double rest = theta; rest > 1e-18 && m < 60; rest *= theta / (m + 1)) ++m;  // rest = theta^(m+1)/(m+1)!
    if (m >= 60) continue;
    const double cost = m * product + s * square;
    if (cost < best) best = cost, best_s = s, best_m = m;
  }
  // Row-major: each nonzero S(i, k) then adds a whole row of M to row i, a vector operation.
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> S = S0 * std::ldexp(1.0, -best_s);
  RowMatrix M = RowMatrix::Identity(size, size), SM(size, size);
  for (int k = best_m; k >= 1; --k) {  // M = I + S M / k
    SM.noalias() = S * M;
    M = SM / static_cast<double>(k);
    M.diagonal().array() += 1.0;
  }
  for (int i = 0; i < best_s; ++i) {
    const RowMatrix E = M.topLeftCorner(n, n), F = M.topRightCorner(n, r), G = M.bottomRightCorner(r, r);
    M.topRightCorner(n, r).noalias() = E * F;
    M.topRightCorner(n, r).noalias() += F * G;
    M.topLeftCorner(n, n).noalias() = E * E;
    M.bottomRightCorner(r, r).noalias() = G * G;
  }
  return M;
}

// e^X of the balanced matrix: an oscillator's [[0, 1], [-w^2, 0]] h has norm w^2 h, its balanced
// form w h, so far fewer squarings amplify the rounding (measured in tests/test_hardening.cpp).
Eigen::MatrixXd balanced_exp(const Eigen::MatrixXd& X, Eigen::Index n) {
  Eigen::VectorXd d;
  const Eigen::MatrixXd e = taylor_exp_block_upper(balance(X, d), n);
  return d.asDiagonal() * e * d.cwiseInverse().asDiagonal();
}

}  // namespace

LtiExponential::LtiExponential(Eigen::MatrixXd A, Eigen::MatrixXd B, int input_degree)
    : A_(std::move(A)), B_(std::move(B)), degree_(input_degree), u_(B_.cols()) {
  const int p = degree_;
  nodes_.resize(p + 1);
  for (int k = 0; k <= p; ++k) nodes_[k] = 0.5 - 0.5 * std::cos(M_PI * (2.0 * k + 1) / (2.0 * (p + 1)));
  // Values at the nodes = V g with V(k, j) = tau_k^j / j!; invert once.
  Eigen::MatrixXd V(p + 1, p + 1);
  for (int k = 0; k <= p; ++k) {
    double fact = 1.0;
    for (int j = 0; j <= p; ++j) {
      if (j > 0) fact *= j;
      V(k, j) = std::pow(nodes_[k], j) / fact;
    }
  }
  to_monomial_ = V.inverse();
}

Eigen::MatrixXd LtiExponential::augmented(double h) const {
  const Eigen::Index n = A_.rows(), m = B_.cols();
  const int p = degree_;
  const Eigen::Index size = n + m * (p + 1);
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(size, size);
  big.topLeftCorner(n, n) = A_ * h;
  big.block(0, n, n, m) = B_ * h;
  for (int j = 0; j < p; ++j) big.block(n + m * j, n + m * (j + 1), m, m) = Eigen::MatrixXd::Identity(m, m);
  return big;
}

const Eigen::MatrixXd* LtiExponential::cached(double h) const {
  auto it = cache_.lower_bound(h * (1 - 1e-12));
  return it != cache_.end() && it->first <= h * (1 + 1e-12) ? &it->second : nullptr;
}

const Eigen::MatrixXd& LtiExponential::discretization(double h) {
  if (const Eigen::MatrixXd* d = cached(h)) return *d;
  const Eigen::Index n = A_.rows(), m = B_.cols();
  const int p = degree_;
  const Eigen::Index size = n + m * (p + 1);
  const Eigen::MatrixXd e = balanced_exp(augmented(h), n);
  // [Phi W]: Phi = e^{Ah}, then W_k = sum_j Gamma_j T(j, k) for node k (Gamma_j = e's block (0, j)).
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, size);
  d.leftCols(n) = e.topLeftCorner(n, n);
  for (int k = 0; k <= p; ++k)
    for (int j = 0; j <= p; ++j) d.middleCols(n + m * k, m) += to_monomial_(j, k) * e.block(0, n + m * j, n, m);
  return cache_.emplace(h, std::move(d)).first->second;
}

// e^Z [x; g] without forming e^Z: Z balanced (Zb = D^-1 Z D, as balanced_exp), then s =
// ceil(|Zb|_1) substeps of the Taylor series of e^{Zb/s}, each term a sparse product, summed
// until two terms in a row no longer change the sum (Al-Mohy and Higham 2011, with the simplest
// choice of s and degree). Every substep has norm <= 1, so the series does not cancel.
void LtiExponential::step_once(double h) {
  const Eigen::Index n = A_.rows(), m = B_.cols();
  const int p = degree_;
  // The node values in w_ to monomial coefficients g_j, as the augmented vector wants them.
  Eigen::VectorXd v(w_.size());
  v.head(n) = w_.head(n);
  for (int j = 0; j <= p; ++j) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m);
    for (int k = 0; k <= p; ++k) g += to_monomial_(j, k) * w_.segment(n + m * k, m);
    v.segment(n + m * j, m) = g;
  }
  Eigen::VectorXd d;
  const Eigen::MatrixXd Zb = balance(augmented(h), d);
  const Eigen::SparseMatrix<double> Z = Zb.sparseView();
  const int s = std::max(1, static_cast<int>(std::ceil(Zb.cwiseAbs().colwise().sum().maxCoeff())));
  v = v.cwiseQuotient(d);
  Eigen::VectorXd term(v.size());
  for (int sub = 0; sub < s; ++sub) {
    Eigen::VectorXd sum = v;
    term = v;
    int quiet = 0;
    for (int k = 1; k <= 100 && quiet < 2; ++k) {
      term = (Z * term) / (static_cast<double>(s) * k);
      sum += term;
      quiet = term.cwiseAbs().maxCoeff() <= 1e-17 * sum.cwiseAbs().maxCoeff() ? quiet + 1 : 0;
    }
    v = sum;
  }
  next_ = d.head(n).cwiseProduct(v.head(n));
}

StepStatus LtiExponential::step(const InputFunction& u, double& t, Eigen::VectorXd& x, double h, bool reuse) {
  const Eigen::Index n = A_.rows(), m = B_.cols();
  w_.resize(n + m * (degree_ + 1));
  w_.head(n) = x;
  for (int k = 0; k <= degree_; ++k) {
    u(t + nodes_[k] * h, u_);
    w_.segment(n + m * k, m) = u_;
  }
  if (!reuse && !cached(h)) {
    step_once(h);
  } else {
    const Eigen::MatrixXd& d = discretization(h);
    // Inputs that are zero over the whole step add exact zeros: the state part alone.
    if ((w_.tail(w_.size() - n).array() == 0).all()) next_.noalias() = d.leftCols(n) * x;
    else next_.noalias() = d * w_;
  }
  x = next_;
  t += h;
  return x.allFinite() ? StepStatus::ok : StepStatus::blew_up;
}

}  // namespace eomc::rt
