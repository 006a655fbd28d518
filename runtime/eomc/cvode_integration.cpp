// The CVODE adapter: callbacks into the model, the one-step loop, roots and restarts, flags.
#include "eomc/cvode_integration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <fmt/format.h>

namespace eomc::rt::detail {

namespace {

// What the callbacks need; CVODE passes it back as user_data.
struct Callbacks {
  NonlinearRun* run;
  std::string error;  // CVODE's last error message (its error handler, instead of stderr)
};

int cv_rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
  NonlinearRun& run = *static_cast<Callbacks*>(data)->run;
  return run.model.rhs(t, N_VGetArrayPointer(y), run.inputs(t).data(), N_VGetArrayPointer(ydot));
}

int cv_jac(realtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  NonlinearRun& run = *static_cast<Callbacks*>(data)->run;
  // SUNDenseMatrix stores columns contiguously (element (i, j) at i + n j), as the model does.
  return run.model.jacobian(t, N_VGetArrayPointer(y), run.inputs(t).data(), SUNDenseMatrix_Data(J));
}

int cv_roots(realtype t, N_Vector y, realtype* g, void* data) {
  NonlinearRun& run = *static_cast<Callbacks*>(data)->run;
  run.model.events(t, N_VGetArrayPointer(y), run.inputs(t).data(), g);
  return 0;
}

void cv_error(int code, const char* module, const char* function, char* msg, void* data) {
  if (code < 0) static_cast<Callbacks*>(data)->error = fmt::format("{} ({}, {})", msg, module, function);
}

// CVODE's resources, freed in reverse order of creation.
struct Resources {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, dky = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~Resources() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (dky) N_VDestroy(dky);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by CVODE
  std::string out = name ? name : fmt::format("flag {}", flag);
  std::free(name);
  return out;
}

// A CVODE failure flag as a status and a cause in words.
NonlinearStatus flag_status(int flag, std::string& cause) {
  switch (flag) {
    case CV_TOO_MUCH_ACC:
      cause = "the tolerance is too tight for the machine precision";
      return NonlinearStatus::step_too_small;
    case CV_ERR_FAILURE:
      cause = "the error test failed repeatedly or the step reached its minimum";
      return NonlinearStatus::step_too_small;
    case CV_CONV_FAILURE:
      cause = "the Newton iteration failed to converge repeatedly (a wrong Jacobian, or a step across a kink)";
      return NonlinearStatus::solver_failed;
    case CV_LSETUP_FAIL:
      cause = "the linear solver setup failed (the model's Jacobian failed, or the Newton matrix is singular)";
      return NonlinearStatus::solver_failed;
    case CV_LSOLVE_FAIL:
      cause = "the linear solve failed";
      return NonlinearStatus::solver_failed;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
      cause = "the model's right-hand side failed";
      return NonlinearStatus::rhs_failed;
    case CV_RTFUNC_FAIL:
      cause = "the model's switching functions failed";
      return NonlinearStatus::rhs_failed;
    default:
      cause = "CVODE failed";
      return NonlinearStatus::solver_failed;
  }
}

}  // namespace

void run_cvode(NonlinearRun& run) {
  const NonlinearOptions& o = run.options;
  const NonlinearProblem& p = run.problem;
  NonlinearResult& res = run.result;
  Callbacks cb{&run, {}};
  Resources r;
  double t = p.t0;
  Eigen::VectorXd x = p.x0, g_at, x_out(run.n);
  // The side of each switching function (contact_side at t0), changed only by an event: at a
  // root CVODE's direction decides it, not the sign of g there, which may be exactly zero (a
  // release returned with g = 0 would otherwise look like contact still, and be recorded a step
  // later as a crossing that was not located).
  std::vector<bool> side(static_cast<size_t>(run.n_events));
  for (int k = 0; k < run.n_events; ++k) side[static_cast<size_t>(k)] = contact_side(run.g0[k]);
  std::vector<int> roots(static_cast<size_t>(run.n_events));
  // The last (re)start and g there: a function exactly zero at a restart is inactive in CVODE's
  // root finding until it moves away from zero, and then on the side it moved to; if that is a
  // change of side, the event is at the restart itself (where g = 0).
  double t_restart = t;
  Eigen::VectorXd g_restart = run.g0;
  auto record = [&](const ContactEvent& e) {
    // In time order (an event at the restart may follow a later one of a lower index).
    auto at = std::upper_bound(res.events.begin(), res.events.end(), e.t,
                               [](double te, const ContactEvent& o) { return te < o.t; });
    res.events.insert(at, e);
  };

  // Counters of the current CVODE history, added to the run's before each restart and at the end.
  auto add_counters = [&] {
    long nst = 0, nfe = 0, nje = 0, netf = 0, ncf = 0;
    CVodeGetNumSteps(r.mem, &nst);
    CVodeGetNumRhsEvals(r.mem, &nfe);
    CVodeGetNumJacEvals(r.mem, &nje);
    CVodeGetNumErrTestFails(r.mem, &netf);
    CVodeGetNumNonlinSolvConvFails(r.mem, &ncf);
    res.rhs_evaluations += nfe;
    res.jacobian_evaluations += nje;
    res.rejected_steps += netf + ncf;
  };
  auto failed = [&](int flag, const char* what) {
    std::string cause;
    const NonlinearStatus status = flag_status(flag, cause);
    std::string detail = cb.error.empty() ? "" : ": " + cb.error;
    run.fail(status, t, fmt::format("{} ({} returned {}{})", cause, what, flag_name(flag), detail));
  };

  if (SUNContext_Create(nullptr, &r.ctx) != 0) return run.fail(NonlinearStatus::solver_failed, t, "cannot create a SUNDIALS context");
  r.y = N_VNew_Serial(run.n, r.ctx);
  r.dky = N_VNew_Serial(run.n, r.ctx);
  r.A = SUNDenseMatrix(run.n, run.n, r.ctx);
  r.mem = CVodeCreate(CV_BDF, r.ctx);
  if (!r.y || !r.dky || !r.A || !r.mem) return run.fail(NonlinearStatus::solver_failed, t, "CVODE could not allocate its memory");
  r.LS = SUNLinSol_Dense(r.y, r.A, r.ctx);
  if (!r.LS) return run.fail(NonlinearStatus::solver_failed, t, "CVODE could not allocate its dense linear solver");
  double* y = N_VGetArrayPointer(r.y);
  auto to_y = [&](const Eigen::VectorXd& v) { std::copy(v.data(), v.data() + run.n, y); };
  auto from_y = [&](Eigen::VectorXd& v) { v = Eigen::Map<const Eigen::VectorXd>(y, run.n); };
  to_y(x);

  int flag = CVodeSetErrHandlerFn(r.mem, cv_error, &cb);
  if (flag == CV_SUCCESS) flag = CVodeInit(r.mem, cv_rhs, t, r.y);
  if (flag == CV_SUCCESS) flag = CVodeSetUserData(r.mem, &cb);
  if (flag == CV_SUCCESS) flag = CVodeSStolerances(r.mem, o.rtol, o.atol);
  if (flag == CV_SUCCESS) flag = CVodeSetLinearSolver(r.mem, r.LS, r.A);
  if (flag == CV_SUCCESS) flag = CVodeSetJacFn(r.mem, cv_jac);
  if (flag == CV_SUCCESS && run.n_events > 0) flag = CVodeRootInit(r.mem, run.n_events, cv_roots);
  if (flag == CV_SUCCESS && run.n_events > 0) flag = CVodeSetNoInactiveRootWarn(r.mem);
  if (flag == CV_SUCCESS && o.max_step > 0) flag = CVodeSetMaxStep(r.mem, o.max_step);
  if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(r.mem, -1);  // no limit per call: count here
  if (flag != CV_SUCCESS) return failed(flag, "setting up CVODE");

  auto dense = [&](double s) {
    // The output grid inside the last step (CVODE's interpolant is valid on [tn - hu, tn]).
    if (CVodeGetDky(r.mem, s, 0, r.dky) != CV_SUCCESS) return x;  // not reached: s lies in the step
    x_out = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(r.dky), run.n);
    return x_out;
  };
  auto restart = [&](double at) {
    add_counters();
    to_y(x);
    t_restart = at;
    run.events(at, x, g_restart);
    cb.error.clear();
    const int rc = CVodeReInit(r.mem, at, r.y);
    ++res.restarts;
    return rc;
  };

  for (double stop : [&] {
         std::vector<double> s;
         for (double b : p.breakpoints)
           if (b > p.t0 && b < p.t1) s.push_back(b);
         s.push_back(p.t1);
         std::sort(s.begin(), s.end());
         return s;
       }()) {
    if (stop <= t) continue;
    if (t > p.t0 && (flag = restart(t)) != CV_SUCCESS) return failed(flag, "CVodeReInit at a breakpoint");
    if ((flag = CVodeSetStopTime(r.mem, stop)) != CV_SUCCESS) return failed(flag, "CVodeSetStopTime");
    while (t < stop) {
      double t_ret = t;
      flag = CVode(r.mem, stop, r.y, &t_ret, CV_ONE_STEP);
      if (flag < 0) {
        add_counters();
        return failed(flag, "CVode");
      }
      double tn = t_ret, hu = 0;
      CVodeGetCurrentTime(r.mem, &tn);
      CVodeGetLastStep(r.mem, &hu);
      const double step_start = tn - hu;
      from_y(x);
      if (!x.allFinite()) {
        add_counters();
        return run.fail(NonlinearStatus::blew_up, t_ret, "the state is not finite: " + run.non_finite_entry(x));
      }
      if (!run.count_step(t_ret)) return add_counters();
      run.samples_until(t_ret, dense);
      run.events(t_ret, x, g_at);
      // At a root CVODE returns the root it located (its g may be on either side of zero, or
      // zero) with the direction of each function that has one there: +1 rising (a touch-down,
      // now in contact), -1 falling (a release, now lifted). A side change at a plain step's end
      // is a root CVODE did not report (g exactly zero at a restart, then inactive): recorded at
      // the step's end as not located.
      const bool at_root = flag == CV_ROOT_RETURN;
      if (at_root && (flag = CVodeGetRootInfo(r.mem, roots.data())) != CV_SUCCESS) {
        add_counters();
        return failed(flag, "CVodeGetRootInfo");
      }
      for (int k = 0; k < run.n_events; ++k) {
        const size_t i = static_cast<size_t>(k);
        if (at_root && roots[i] != 0) {
          const bool rising = roots[i] > 0;
          if (rising != side[i]) record({k, t_ret, rising, true, step_start, t_ret});
          side[i] = rising;
        } else if (contact_side(g_at[k]) != side[i]) {
          side[i] = contact_side(g_at[k]);
          if (g_restart[k] == 0) record({k, t_restart, side[i], true, t_restart, t_restart});
          else record({k, t_ret, side[i], false, step_start, t_ret});
        }
      }
      t = t_ret;
      run.step_point(t, x);
      run.report_progress(t);
      if (at_root && t < stop) {
        // Restart across the kink: BDF's history from the other side of it is dropped.
        if ((flag = restart(t)) != CV_SUCCESS) return failed(flag, "CVodeReInit at an event");
        if ((flag = CVodeSetStopTime(r.mem, stop)) != CV_SUCCESS) return failed(flag, "CVodeSetStopTime");
      }
    }
  }
  add_counters();
  // Steps are counted per CVode return (each one internal step), restarts included.
  run.finish(t, x);
}

}  // namespace eomc::rt::detail
