// Dormand-Prince 5(4): the stepper, its error control, starting step and dense output.
#include "eomc/dormand_prince.hpp"

#include <algorithm>
#include <cmath>

namespace eomc::rt {

namespace {

// Nodes and coupling coefficients of RK5(4)7M (Dormand & Prince 1980).
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
// The 5th-order weights, also the last row of a (FSAL); b2 = b7 = 0.
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                 b6 = 11.0 / 84;
// e = b5 - b4 (the 4th-order weights 5179/57600, 0, 7571/16695, 393/640, -92097/339200,
// 187/2100, 1/40), so h * sum(e_i k_i) = x5 - x4.
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// Dense output (HNW, DOPRI5's CONTD5); d2 = 0.
constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                 d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                 d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;

// Step-size controller: safety factor and the bounds on the change of h per step.
constexpr double safety = 0.9, fac_min = 0.2, fac_max = 5.0;
constexpr int max_rhs_retries = 10;

}  // namespace

DormandPrince54::DormandPrince54(double rtol, double atol) : rtol_(rtol), atol_(atol) {}

int DormandPrince54::eval(const Rhs& f, double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx) {
  ++evaluations_;
  const Eigen::Index n = x.size();
  dx.resize(n);
  int rc = f(t, x, dx);
  // A derivative of the wrong length cannot be stepped with; treat it as a hard failure.
  if (rc == 0 && dx.size() != n) rc = -1;
  return rc;
}

double DormandPrince54::error_norm(const Eigen::VectorXd& err, const Eigen::VectorXd& x_old,
                                   const Eigen::VectorXd& x_new) const {
  if (err.size() == 0) return 0.0;
  const Eigen::ArrayXd scale = atol_ + rtol_ * x_old.array().abs().max(x_new.array().abs());
  return std::sqrt((err.array() / scale).square().mean());
}

// HNW Sec. II.4, "Starting step size": one explicit Euler step estimates the second derivative.
// k_[0] holds f(t, x). A failing or non-finite trial evaluation falls back to the first guess.
double DormandPrince54::initial_step(const Rhs& f, double t, const Eigen::VectorXd& x,
                                     double span) {
  const double dir = span > 0 ? 1.0 : -1.0;
  const double h_max = std::abs(span);
  const double d0 = error_norm(x, x, x);
  const double d1n = error_norm(k_[0], x, x);
  double h0 = (d0 < 1e-5 || d1n < 1e-5) ? 1e-6 : 0.01 * d0 / d1n;
  h0 = std::min(h0, h_max);

  stage_ = x + dir * h0 * k_[0];
  if (eval(f, t + dir * h0, stage_, k_[1]) != 0 || !k_[1].allFinite()) return h0;
  const double d2 = error_norm(k_[1] - k_[0], x, x) / h0;
  const double dmax = std::max(d1n, d2);
  // (0.01 / max(d1, d2))^(1/(p+1)) with p = 4, the order of the error estimator.
  const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / 5);
  return std::min({100 * h0, h1, h_max});
}

// Stages 2..7 of a step of signed size hs from (t, x) ending at t_new; k_[0] is f(t, x). Returns
// the first non-zero right-hand-side status. When x5_ comes out non-finite the last stage is not
// evaluated (the caller checks x5_ first).
int DormandPrince54::stages(const Rhs& f, double t, const Eigen::VectorXd& x, double hs,
                            double t_new) {
  const Eigen::VectorXd& k1 = k_[0];
  Eigen::VectorXd &k2 = k_[1], &k3 = k_[2], &k4 = k_[3], &k5 = k_[4], &k6 = k_[5], &k7 = k_[6];
  int rc = 0;
  stage_ = x + hs * (a21 * k1);
  if ((rc = eval(f, t + c2 * hs, stage_, k2)) != 0) return rc;
  stage_ = x + hs * (a31 * k1 + a32 * k2);
  if ((rc = eval(f, t + c3 * hs, stage_, k3)) != 0) return rc;
  stage_ = x + hs * (a41 * k1 + a42 * k2 + a43 * k3);
  if ((rc = eval(f, t + c4 * hs, stage_, k4)) != 0) return rc;
  stage_ = x + hs * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4);
  if ((rc = eval(f, t + c5 * hs, stage_, k5)) != 0) return rc;
  stage_ = x + hs * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5);
  if ((rc = eval(f, t_new, stage_, k6)) != 0) return rc;
  x5_ = x + hs * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
  if (!x5_.allFinite()) return 0;
  return eval(f, t_new, x5_, k7);
}

StepStatus DormandPrince54::step(const Rhs& f, double& t, Eigen::VectorXd& x, double& h,
                                 double t_end) {
  const double span = t_end - t;
  if (span == 0) return StepStatus::ok;
  const double dir = span > 0 ? 1.0 : -1.0;

  // FSAL: the last stage of the previous step is f at its end point; reuse it only if the caller
  // continues from exactly that point.
  const bool fsal = have_step_ && t == t_curr_ && x.size() == x_curr_.size() && x == x_curr_;
  if (!fsal) {
    if (eval(f, t, x, k_[0]) != 0) return StepStatus::rhs_failed;
    if (!k_[0].allFinite()) return StepStatus::blew_up;
  }
  if (h <= 0) h = initial_step(f, t, x, span);

  bool rejected = false;
  int rhs_retries = 0;
  for (;;) {
    // Take the rest of the interval when it is at most 1% more than h, so no sliver is left.
    // Every retry shrinks h by 0.9 or more (0.9 * 1.01 < 1), so a retry is never clipped back up.
    const bool last = 1.01 * h >= std::abs(span);
    if (last) h = std::abs(span);
    const double hs = dir * h;
    const double t_new = last ? t_end : t + hs;  // land on t_end exactly, not t + (t_end - t)

    t_trial_ = t_new;
    const int rc = stages(f, t, x, hs, t_new);
    if (rc == 0 && !(x5_.allFinite() && k_[6].allFinite())) return StepStatus::blew_up;
    if (rc != 0) {
      if (rc < 0 || ++rhs_retries > max_rhs_retries) return StepStatus::rhs_failed;
      h *= 0.5;
      ++rejected_;
      rejected = true;
      continue;
    }

    const Eigen::VectorXd &k1 = k_[0], &k3 = k_[2], &k4 = k_[3], &k5 = k_[4], &k6 = k_[5],
                          &k7 = k_[6];
    err_ = hs * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const double err = error_norm(err_, x, x5_);
    if (!std::isfinite(err)) return StepStatus::blew_up;

    if (err > 1) {
      h *= std::max(fac_min, safety * std::pow(err, -0.2));
      ++rejected_;
      rejected = true;
      if (h < 1e-14 * std::max(1.0, std::abs(t))) return StepStatus::step_too_small;
      continue;
    }

    double fac = err == 0 ? fac_max : std::clamp(safety * std::pow(err, -0.2), fac_min, fac_max);
    // A step that needed a retry must not propose a larger one straight away (HNW II.4).
    if (rejected) fac = std::min(fac, 1.0);

    // Dense output coefficients in DOPRI5's form (CONTD5).
    r_[0] = x;
    r_[1] = x5_ - x;
    r_[2] = hs * k1 - r_[1];
    r_[3] = r_[1] - hs * k7 - r_[2];
    r_[4] = hs * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
    t_prev_ = t;
    t_curr_ = t_new;
    x_curr_ = x5_;
    have_step_ = true;
    std::swap(k_[0], k_[6]);  // FSAL: f(t_curr, x_curr) is the next step's first stage

    t = t_new;
    x = x5_;
    h *= fac;
    ++accepted_;
    return StepStatus::ok;
  }
}

Eigen::VectorXd DormandPrince54::interpolate(double t) const {
  if (!have_step_) return {};
  const double s = (t - t_prev_) / (t_curr_ - t_prev_);
  const double s1 = 1.0 - s;
  return r_[0] + s * (r_[1] + s1 * (r_[2] + s * (r_[3] + s1 * r_[4])));
}

StepStatus DormandPrince54::integrate(
    const Rhs& f, double t0, Eigen::VectorXd& x, double t1,
    const std::function<void(double, const Eigen::VectorXd&)>& at_output, double output_interval) {
  accepted_ = rejected_ = evaluations_ = 0;
  have_step_ = false;
  t_prev_ = t_curr_ = t0;

  if (at_output) at_output(t0, x);
  if (t1 == t0) return StepStatus::ok;
  const double dir = t1 >= t0 ? 1.0 : -1.0;
  const bool grid = output_interval > 0 && at_output;
  // Grid points closer than this to t0 or t1 are those end outputs, up to rounding of k * dt.
  const double tie = 1e-9 * output_interval;
  // Index of the next grid point k * output_interval after t0 in the direction of integration.
  double k = 0;
  if (grid) {
    k = dir > 0 ? std::floor(t0 / output_interval) + 1 : std::ceil(t0 / output_interval) - 1;
    if (std::abs(k * output_interval - t0) <= tie) k += dir;
  }

  double t = t0;
  double h = 0;  // let step() choose the first step
  while (t != t1) {
    const StepStatus status = step(f, t, x, h, t1);
    if (status != StepStatus::ok) return status;
    for (; grid; k += dir) {
      const double tk = k * output_interval;
      if (dir * (t1 - tk) <= tie || dir * (tk - t) > 0) break;
      at_output(tk, tk == t ? x : interpolate(tk));
    }
  }
  if (at_output) at_output(t1, x);
  return StepStatus::ok;
}

}  // namespace eomc::rt
