// A simulate case of a large-motion model: M(q) q'' = f integrated from the scenario's initial
// coordinates and rates (absolute: the reference configuration is q = 0) by the runtime's
// nonlinear integrators, on the interpreted model built from the derived equations.
#include <fmt/format.h>

#include "analysis/simulation.hpp"
#include "eomc/nonlinear_simulation.hpp"
#include "model/model_error.hpp"
#include "output/multibody_program.hpp"

namespace eomc {

CaseRun run_multibody_case(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c, const Derivation& d,
                           const rt::NonlinearModel* emitted) {
  const MultibodyEquations& eq = d.multibody->equations;
  std::unique_ptr<rt::MultibodyModel> interpreted;
  if (!emitted) interpreted = std::make_unique<rt::MultibodyModel>(std::make_shared<rt::MultibodyProgram>(multibody_program(eq)));
  const rt::NonlinearModel& model = emitted ? *emitted : *interpreted;
  const std::vector<std::string>& coords = eq.coordinate_names;
  const auto n = static_cast<Eigen::Index>(coords.size());

  rt::SimulationProblem linear;  // the scenario's inputs and initial state, as for a linear run
  set_scenario_inputs(linear, sc, compile_inputs(sc, *d.symbols), coords, nullptr);
  rt::NonlinearProblem p;
  p.inputs = linear.inputs;
  p.breakpoints = linear.breakpoints;
  p.x0 = linear.x0;
  p.t0 = linear.t0;
  p.t1 = linear.t1;

  rt::NonlinearOptions o;
  const CaseIntegration ci = case_integration(req, sc, c);
  if (ci.method == "exponential")
    throw ModelError(c.method || !req.method.empty() ? c.loc : sc.loc,
                     fmt::format("case '{}': the exponential method integrates linear models; a large-motion model runs with "
                                 "rkg, rk4, dopri5 or cvode",
                                 c.name),
                     req.method.empty() ? exit_model_error : exit_usage);
  if (!rt::parse_method(ci.method, o.method)) internal_bug("method '" + ci.method + "' not parsed");
  o.h = ci.h;
  o.output_interval = o.h * sc.output_every;
  o.rtol = ci.rtol;
  o.atol = ci.atol;
  const bool fixed = o.method == rt::Method::rkg || o.method == rt::Method::rk4;
  const double per_sample = static_cast<double>(2 * n + model.n_inputs() + model.n_outputs() + static_cast<int>(sc.outputs.size()) + 1);
  require_run_fits(sc, c, std::ceil(sc.duration / o.output_interval) + 1, per_sample);
  if (fixed) require_run_fits(sc, c, std::ceil(sc.duration / o.h) + 1, static_cast<double>(2 * n + 1));

  CaseRun run;
  run.name = c.name;
  run.nonlinear = false;  // no switching functions: no events or loss files
  run.method = fixed ? fmt::format("{} at h = {} s (large motion)", rt::method_name(o.method), o.h)
                     : fmt::format("{} at rtol = {:g}, atol = {:g} (large motion)", rt::method_name(o.method), o.rtol, o.atol);
  if (emitted) run.method += ", emitted solver";
  rt::NonlinearResult r = rt::simulate_nonlinear(model, p, o);
  if (r.status != rt::NonlinearStatus::ok)
    throw ModelError({sc.file, c.loc.line, c.loc.column}, fmt::format("case '{}': {}", c.name, r.message), exit_run_failed);

  // Columns: coordinates, their rates ("<q>_dot") and the model's outputs by name.
  std::vector<int> out_index;  // 0..2n-1: state; < 0: -(1 + model output)
  for (const auto& name : sc.outputs) {
    int index = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (coords[static_cast<size_t>(i)] == name) index = static_cast<int>(i);
      if (coords[static_cast<size_t>(i)] + "_dot" == name) index = static_cast<int>(n + i);
    }
    if (index < 0) {
      int k = 0;
      while (k < model.n_outputs() && model.output_name(k) != name) ++k;
      if (k == model.n_outputs())
        throw ModelError(sc.loc, fmt::format("output '{}' is neither a coordinate, a rate (<coordinate>_dot) nor an output of the model "
                                             "(body positions <body>.x, spring lengths and tensions, energy.kinetic|potential|total, "
                                             "joint reactions <joint>.FX ...)", name));
      index = -1 - k;
    }
    out_index.push_back(index);
    run.columns.push_back(name);
  }
  std::vector<double> outs(static_cast<size_t>(model.n_outputs()));
  for (const auto& smp : r.samples) {
    std::vector<double> row{smp.t};
    model.outputs(smp.t, smp.x.data(), smp.u.data(), outs.data());
    for (int idx : out_index) row.push_back(idx >= 0 ? smp.x[idx] : outs[static_cast<size_t>(-1 - idx)]);
    run.rows.push_back(std::move(row));
  }
  run.coordinates = coords;
  for (const auto& st : r.steps) {
    std::vector<double> row{st.t};
    for (Eigen::Index i = 0; i < n; ++i) row.push_back(st.x[i]);
    run.trace.push_back(std::move(row));
  }
  run.result.steps = r.accepted_steps;
  run.result.t_stop = r.t_stop;
  return run;
}

}  // namespace eomc
