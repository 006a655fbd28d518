// The CVODE adapter (internal to the runtime): a NonlinearModel under SUNDIALS CVODE, BDF with
// the model's exact dense Jacobian and CVODE's root finding on its switching functions, so stiff
// nonlinear runs (stiff axles with lift-off tyres) take steps the stiffness does not limit.
#pragma once

#include "eomc/nonlinear_run.hpp"

namespace eomc::rt::detail {

// Integrates run.problem with CVODE and records it in run.result (samples from CVodeGetDky on the
// output grid, every internal step in the trace, events at the roots, restarts there and at the
// input breakpoints by CVodeReInit). CVODE's failures become a status and a message.
void run_cvode(NonlinearRun& run);

}  // namespace eomc::rt::detail
