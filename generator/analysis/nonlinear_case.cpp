// A simulate case of a model with force laws: the runtime's nonlinear integrators (events
// located, or stepped across and said so) on the interpreted model from its static equilibrium.
#include <fmt/format.h>

#include "analysis/section_stresses.hpp"
#include "analysis/simulation.hpp"
#include "analysis/statics.hpp"
#include "eomc/force_law_model.hpp"
#include "eomc/nonlinear_simulation.hpp"
#include "model/model_error.hpp"

namespace eomc {

NonlinearCaseSetup nonlinear_case_setup(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c, const SymbolTable& symbols,
                                        const std::vector<std::string>& coordinates, std::shared_ptr<const rt::RoadSynthesis> road,
                                        const Eigen::VectorXd& x_offset, const rt::NonlinearModel& model,
                                        const std::string& exponential_refusal, const char* kind) {
  NonlinearCaseSetup s;
  // The scenario's inputs and initial state, as for a linear run.
  rt::SimulationProblem linear;
  set_scenario_inputs(linear, sc, compile_inputs(sc, symbols), coordinates, road);
  rt::NonlinearProblem& p = s.problem;
  p.inputs = linear.inputs;
  p.breakpoints = linear.breakpoints;
  p.x0 = x_offset.size() ? Eigen::VectorXd(x_offset + linear.x0) : linear.x0;
  p.t0 = linear.t0;
  p.t1 = linear.t1;

  rt::NonlinearOptions& o = s.options;
  const CaseIntegration ci = case_integration(req, sc, c);
  if (ci.method == "exponential")
    throw ModelError(c.method || !req.method.empty() ? c.loc : sc.loc,
                     fmt::format("case '{}': the exponential method integrates linear models; {}", c.name, exponential_refusal),
                     req.method.empty() ? exit_model_error : exit_usage);
  if (!rt::parse_method(ci.method, o.method)) internal_bug("method '" + ci.method + "' not parsed");
  o.h = ci.h;
  o.output_interval = o.h * sc.output_every;
  o.rtol = ci.rtol;
  o.atol = ci.atol;

  const bool fixed = o.method == rt::Method::rkg || o.method == rt::Method::rk4;
  // The samples (state, inputs, outputs) and the every-step trace the runtime keeps, bounded
  // before the run allocates them.
  const double per_sample =
      static_cast<double>(model.n_states() + model.n_inputs() + model.n_outputs() + static_cast<int>(sc.outputs.size()) + 1);
  require_run_fits(sc, c, std::ceil(sc.duration / o.output_interval) + 1, per_sample);
  if (fixed) require_run_fits(sc, c, std::ceil(sc.duration / o.h) + 1, static_cast<double>(model.n_states() + 1));
  s.method = fixed ? fmt::format("{} at h = {} s ({})", rt::method_name(o.method), o.h, kind)
                   : fmt::format("{} at rtol = {:g}, atol = {:g} ({})", rt::method_name(o.method), o.rtol, o.atol, kind);
  return s;
}

CaseRun run_nonlinear_case(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c, const Derivation& d,
                           std::shared_ptr<const rt::RoadSynthesis> road, const rt::NonlinearModel* compiled) {
  const Equilibrium eq = equilibrium_of(d);
  const Eigen::VectorXd& xs = eq.x;
  const rt::NonlinearModel& model = compiled ? *compiled : *eq.model;
  const int nz = eq.model->linear_part().n_outputs();
  const std::vector<std::string>& coords = d.solved.coordinates;
  const auto n = static_cast<Eigen::Index>(coords.size());

  NonlinearCaseSetup setup = nonlinear_case_setup(
      req, sc, c, *d.symbols, coords, road, xs, model,
      "a model with force laws runs with rkg, rk4, dopri5 or cvode (BDF, for stiff runs), or give the case linearized = true", "nonlinear");
  const rt::NonlinearProblem& p = setup.problem;
  const rt::NonlinearOptions& o = setup.options;

  CaseRun run;
  run.name = c.name;
  run.nonlinear = true;
  run.method = setup.method;
  if (compiled) run.method += ", emitted solver";
  rt::NonlinearResult r = rt::simulate_nonlinear(model, p, o);
  if (r.status != rt::NonlinearStatus::ok)
    throw ModelError({sc.file, c.loc.line, c.loc.column}, fmt::format("case '{}': {}", c.name, r.message), exit_run_failed);

  // Columns: coordinates (deviations), interaction forces (totals), then each contact's state.
  std::vector<int> out_index;  // >= 0: coordinate; < 0: -(1 + model output)
  for (const auto& name : sc.outputs) {
    auto it = std::find(coords.begin(), coords.end(), name);
    if (it != coords.end()) {
      out_index.push_back(static_cast<int>(it - coords.begin()));
    } else {
      int k = 0;
      while (k < model.n_outputs() && model.output_name(k) != name) ++k;
      if (k == model.n_outputs())
        throw ModelError(sc.loc, fmt::format("output '{}' is neither a coordinate nor an interaction force of the model", name));
      out_index.push_back(-1 - k);
    }
    run.columns.push_back(name);
  }
  std::vector<int> contacts;  // switching functions of contact laws
  for (int k = 0; k < model.n_events(); ++k) {
    std::string e = model.event_name(k);
    run.event_names.push_back(e);
    if (e.ends_with(" contact")) {
      contacts.push_back(k);
      run.columns.push_back(e.substr(0, e.size() - 8) + ".in_contact");
    }
  }
  // Section stresses from the section loads in total (the model's outputs).
  std::optional<StressOutputs> stresses;
  if (req.stresses || sc.stresses) {
    const SourceLoc asked_at = sc.stresses ? sc.stresses_loc : SourceLoc{"--stresses", 0, 0};
    std::vector<std::string> names;
    for (int k = 0; k < nz; ++k) names.push_back(model.output_name(k));
    stresses = stress_outputs(d, interactions_as_values(names), asked_at);
    for (auto& col : stresses->columns()) run.columns.push_back(std::move(col));
  }
  std::vector<double> outs(static_cast<size_t>(model.n_outputs())), g(static_cast<size_t>(model.n_events()));
  for (const auto& smp : r.samples) {
    std::vector<double> row{smp.t};
    model.outputs(smp.t, smp.x.data(), smp.u.data(), outs.data());
    model.events(smp.t, smp.x.data(), smp.u.data(), g.data());
    for (int idx : out_index) row.push_back(idx >= 0 ? smp.x[idx] - xs[idx] : outs[static_cast<size_t>(-1 - idx)]);
    for (int k : contacts) row.push_back(g[static_cast<size_t>(k)] >= 0 ? 1.0 : 0.0);
    if (stresses) stresses->append(Eigen::Map<const Eigen::VectorXd>(outs.data(), nz), row);
    run.rows.push_back(std::move(row));
  }
  if (stresses) {
    run.stress_unit = stresses->unit;
    run.peak_stresses = peak_stresses(*stresses, run.columns, run.rows);
  }
  run.coordinates = coords;
  for (const auto& st : r.steps) {
    std::vector<double> row{st.t};
    for (Eigen::Index i = 0; i < n; ++i) row.push_back(st.x[i] - xs[i]);
    run.trace.push_back(std::move(row));
  }
  run.events = r.events;
  run.loss_intervals = r.loss_intervals;
  run.result.steps = r.accepted_steps;
  run.result.t_stop = r.t_stop;
  return run;
}

}  // namespace eomc
