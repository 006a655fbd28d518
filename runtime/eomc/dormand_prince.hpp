// Adaptive explicit Runge-Kutta integrator: the Dormand-Prince 5(4) pair with dense output.
#pragma once

#include <functional>

#include <Eigen/Dense>

#include "eomc/ode.hpp"

namespace eomc::rt {

// The Dormand-Prince RK5(4)7M embedded pair: J. R. Dormand, P. J. Prince, "A family of embedded
// Runge-Kutta formulae", J. Comput. Appl. Math. 6(1):19-26, 1980. The step is advanced with the
// 5th-order weights b5 (local extrapolation), the 4th-order weights b4 only estimate the error.
// The last stage is evaluated at the new solution, so its derivative is reused as the first
// stage of the next step (FSAL): 6 right-hand-side evaluations per accepted step.
//
//    c    | a
//   ------+----------------------------------------------------------------------------
//    0    |
//    1/5  | 1/5
//    3/10 | 3/40         9/40
//    4/5  | 44/45       -56/15        32/9
//    8/9  | 19372/6561  -25360/2187   64448/6561   -212/729
//    1    | 9017/3168   -355/33       46732/5247    49/176   -5103/18656
//    1    | 35/384       0            500/1113      125/192  -2187/6784     11/84
//   ------+----------------------------------------------------------------------------
//    b5   | 35/384       0            500/1113      125/192  -2187/6784     11/84      0
//    b4   | 5179/57600   0            7571/16695    393/640  -92097/339200  187/2100   1/40
//
// Step-size control and the starting step follow E. Hairer, S. P. Norsett, G. Wanner, "Solving
// Ordinary Differential Equations I", 2nd ed., Springer 1993, Sec. II.4; the dense output is the
// 4th-order continuous extension of their Sec. II.6 and their code DOPRI5 (CONTD5).
//
// Step sizes h are magnitudes (h > 0); the direction of integration is that of t_end - t, so
// integrating backwards in time works the same way.
class DormandPrince54 {
 public:
  // Tolerances of the scaled RMS error norm: a component's error is measured against
  // atol + rtol * max(|x_old|, |x_new|). Expects atol > 0 (or rtol > 0 and no zero component).
  DormandPrince54(double rtol, double atol);

  // Takes one accepted step from (t, x) towards t_end, retrying smaller after rejections, and
  // never past t_end. On entry h is the step to try (h <= 0: choose one by the HNW heuristic);
  // on return with ok, t and x are advanced and h is the proposed next step. On any other status
  // t and x are left at the last accepted point. t == t_end returns ok without stepping.
  //   rhs_failed      f returned < 0, or > 0 still after 10 halvings of the step
  //   step_too_small  the error test forced h below 1e-14 * max(1, |t|)
  //   blew_up         the trial state, the stage derivative at it, or the error is non-finite
  StepStatus step(const Rhs& f, double& t, Eigen::VectorXd& x, double& h, double t_end);

  // The continuous extension of the last accepted step, 4th order for t in [t_prev(), t_curr()]
  // (outside it is extrapolation). Returns an empty vector before the first accepted step.
  Eigen::VectorXd interpolate(double t) const;
  double t_prev() const { return t_prev_; }
  double t_curr() const { return t_curr_; }
  // The 5th-order solution of the last step tried, accepted or not (after blew_up: the trial
  // state that was not finite, or whose derivative or error was not), and where it was.
  const Eigen::VectorXd& trial_state() const { return x5_; }
  double trial_time() const { return t_trial_; }

  // Integrates x from t0 to t1 and calls at_output(t, x) at t0, at every multiple k *
  // output_interval strictly between t0 and t1 (from the dense output, so outputs never shorten
  // steps; output_interval <= 0 means none), and at t1. Starts from the HNW step guess and resets
  // the counters. On a status other than ok, x holds the state at t_curr(), the last output
  // time is at most t_curr(), and t1 is not output.
  StepStatus integrate(const Rhs& f, double t0, Eigen::VectorXd& x, double t1,
                       const std::function<void(double, const Eigen::VectorXd&)>& at_output,
                       double output_interval);

  // Counters since construction or the start of the last integrate(). rejected_steps() counts
  // both failed error tests and retries after a recoverable (> 0) right-hand-side failure.
  long accepted_steps() const { return accepted_; }
  long rejected_steps() const { return rejected_; }
  long rhs_evaluations() const { return evaluations_; }

 private:
  int eval(const Rhs& f, double t, const Eigen::VectorXd& x, Eigen::VectorXd& dx);
  int stages(const Rhs& f, double t, const Eigen::VectorXd& x, double hs, double t_new);
  double error_norm(const Eigen::VectorXd& err, const Eigen::VectorXd& x_old,
                    const Eigen::VectorXd& x_new) const;
  double initial_step(const Rhs& f, double t, const Eigen::VectorXd& x, double span);

  double rtol_;
  double atol_;

  Eigen::VectorXd k_[7];  // stage derivatives; k_[0] is f(t, x) at the current point
  Eigen::VectorXd stage_;  // argument of the stage being evaluated
  Eigen::VectorXd x5_;     // 5th-order trial solution
  Eigen::VectorXd err_;    // x5 - x4
  bool have_step_ = false;  // the dense output and x_curr_ describe an accepted step

  // Dense output of the last accepted step in DOPRI5's form, s = (t - t_prev) / (t_curr - t_prev):
  // x(s) = r0 + s (r1 + (1-s) (r2 + s (r3 + (1-s) r4))).
  Eigen::VectorXd r_[5];
  Eigen::VectorXd x_curr_;  // the state at t_curr_, to recognise when k_[0] can be reused
  double t_prev_ = 0;
  double t_curr_ = 0;
  double t_trial_ = 0;

  long accepted_ = 0;
  long rejected_ = 0;
  long evaluations_ = 0;
};

}  // namespace eomc::rt
