// Central finite differences of a NonlinearModel's rhs and their comparison with its jacobian().
#include "eomc/jacobian_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eomc::rt {

Eigen::MatrixXd finite_difference_jacobian(const NonlinearModel& model, double t, const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& u, double scale, double rel_step,
                                           std::vector<int>* straddled) {
  const int n = model.n_states(), ne = model.n_events();
  if (rel_step <= 0) rel_step = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::MatrixXd D(n, n);
  Eigen::VectorXd xp = x, fp(n), fm(n), g0(ne), g(ne);
  if (ne > 0) model.events(t, x.data(), u.data(), g0.data());
  auto crosses = [&](const Eigen::VectorXd& xs) {
    if (ne == 0) return false;
    model.events(t, xs.data(), u.data(), g.data());
    for (int k = 0; k < ne; ++k)
      if ((g[k] >= 0) != (g0[k] >= 0)) return true;
    return false;
  };
  for (int j = 0; j < n; ++j) {
    // The step is made exactly representable (x + h - x == h), so the quotient uses the true step.
    const volatile double xh = x[j] + rel_step * std::max(std::abs(x[j]), scale);
    const double h = xh - x[j];
    bool across = false;
    xp[j] = x[j] + h;
    if (model.rhs(t, xp.data(), u.data(), fp.data()) != 0) return {};
    across |= crosses(xp);
    xp[j] = x[j] - h;
    if (model.rhs(t, xp.data(), u.data(), fm.data()) != 0) return {};
    across |= crosses(xp);
    xp[j] = x[j];
    D.col(j) = (fp - fm) / (2 * h);
    if (across && straddled) straddled->push_back(j);
  }
  return D;
}

JacobianComparison compare_jacobian(const NonlinearModel& model, double t, const Eigen::VectorXd& x,
                                    const Eigen::VectorXd& u, double scale, double floor) {
  JacobianComparison c;
  const int n = model.n_states();
  c.J_exact.resize(n, n);
  if (model.jacobian(t, x.data(), u.data(), c.J_exact.data()) != 0) return c;
  c.J_numeric = finite_difference_jacobian(model, t, x, u, scale, 0, &c.straddled);
  if (c.J_numeric.size() == 0) return c;
  c.ok = true;
  const double level = floor * std::max(c.J_exact.cwiseAbs().maxCoeff(), c.J_numeric.cwiseAbs().maxCoeff());
  for (int j = 0; j < n; ++j) {
    if (std::find(c.straddled.begin(), c.straddled.end(), j) != c.straddled.end()) continue;
    for (int i = 0; i < n; ++i) {
      const double a = c.J_exact(i, j), b = c.J_numeric(i, j);
      const double denom = std::max({std::abs(a), std::abs(b), level});
      const double err = denom > 0 ? std::abs(a - b) / denom : 0.0;
      if (err > c.max_error || c.row < 0) {
        c.max_error = err;
        c.row = i;
        c.col = j;
        c.exact = a;
        c.numeric = b;
      }
    }
  }
  return c;
}

}  // namespace eomc::rt
