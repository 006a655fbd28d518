// A simulate case of a large-motion model: M(q) q'' = f integrated from the scenario's initial
// coordinates and rates (absolute: the reference configuration is q = 0) by the runtime's
// nonlinear integrators, on the interpreted model built from the derived equations.
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "analysis/simulation.hpp"
#include "eomc/nonlinear_simulation.hpp"
#include "model/model_error.hpp"
#include "output/multibody_program.hpp"

namespace eomc {

namespace {

// An Euler sequence is singular where its middle angle is ±90° (three distinct axes, "ZYX") or
// 0 or 180° (a proper sequence, "ZXZ"): there M loses rank and the outer angles' rates are
// unbounded. This model adds each sequence's cos (or sin) of the middle angle as a switching
// function, located by the adaptive integrators, and refuses the right-hand side within 1e-9 of
// it, so that a run that reaches the singularity stops with the joint, the angle and the time.
class EulerSingularityGuard : public rt::NonlinearModel {
 public:
  struct Middle {
    std::string joint, sequence, coordinate;
    int index = 0;
    bool proper = false;
    double distance(const double* x) const { return proper ? std::sin(x[index]) : std::cos(x[index]); }
  };
  EulerSingularityGuard(const rt::NonlinearModel& m, std::vector<Middle> middles) : m_(m), middles_(std::move(middles)) {
    for (const auto& mi : middles_) names_.push_back(fmt::format("joint '{}' {} singularity", mi.joint, mi.sequence));
  }
  const char* model_name() const override { return m_.model_name(); }
  int n_states() const override { return m_.n_states(); }
  int n_inputs() const override { return m_.n_inputs(); }
  int n_outputs() const override { return m_.n_outputs(); }
  const char* state_name(int i) const override { return m_.state_name(i); }
  const char* input_name(int i) const override { return m_.input_name(i); }
  const char* output_name(int i) const override { return m_.output_name(i); }
  int rhs(double t, const double* x, const double* u, double* dx) const override {
    for (const auto& mi : middles_)
      if (std::fabs(mi.distance(x)) < 1e-9) {
        if (!reached_) reached_ = fmt::format("{} at t = {:.9g} s", describe(mi), t);
        return -1;
      }
    return m_.rhs(t, x, u, dx);
  }
  int jacobian(double t, const double* x, const double* u, double* J) const override { return m_.jacobian(t, x, u, J); }
  void outputs(double t, const double* x, const double* u, double* out) const override { m_.outputs(t, x, u, out); }
  int n_events() const override { return static_cast<int>(middles_.size()); }
  const char* event_name(int k) const override { return names_[static_cast<size_t>(k)].c_str(); }
  void events(double, const double* x, const double*, double* g) const override {
    for (size_t k = 0; k < middles_.size(); ++k) g[k] = middles_[k].distance(x);
  }
  static std::string describe(const Middle& mi) {
    return fmt::format("joint '{}': its Euler sequence {} reached its singularity ({} = {})", mi.joint, mi.sequence, mi.coordinate,
                       mi.proper ? "0 or 180°" : "±90°");
  }
  const std::vector<Middle>& middles() const { return middles_; }
  const std::optional<std::string>& reached() const { return reached_; }

 private:
  const rt::NonlinearModel& m_;
  std::vector<Middle> middles_;
  std::vector<std::string> names_;
  mutable std::optional<std::string> reached_;
};

std::vector<EulerSingularityGuard::Middle> euler_middles(const Model& model) {
  std::vector<EulerSingularityGuard::Middle> out;
  for (const Joint& j : model.joints) {
    if (j.rotation.empty()) continue;
    EulerSingularityGuard::Middle mi;
    mi.joint = j.name;
    mi.sequence = j.rotation;
    mi.proper = j.rotation[0] == j.rotation[2];
    mi.coordinate = j.coordinates[j.kind == JointKind::free ? 4 : 1];
    for (size_t i = 0; i < model.coordinates.size(); ++i)
      if (model.coordinates[i].name == mi.coordinate) mi.index = static_cast<int>(i);
    out.push_back(mi);
  }
  return out;
}

}  // namespace

CaseRun run_multibody_case(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c, const Derivation& d,
                           const rt::NonlinearModel* emitted) {
  const MultibodyEquations& eq = d.multibody->equations;
  std::unique_ptr<rt::MultibodyModel> interpreted;
  if (!emitted) interpreted = std::make_unique<rt::MultibodyModel>(std::make_shared<rt::MultibodyProgram>(multibody_program(eq)));
  const EulerSingularityGuard model(emitted ? *emitted : *interpreted, euler_middles(*d.model));
  const std::vector<std::string>& coords = eq.coordinate_names;
  const auto n = static_cast<Eigen::Index>(coords.size());

  NonlinearCaseSetup setup = nonlinear_case_setup(req, sc, c, *d.symbols, coords, nullptr, Eigen::VectorXd(), model,
                                                   "a large-motion model runs with rkg, rk4, dopri5 or cvode", "large motion");
  const rt::NonlinearProblem& p = setup.problem;
  const rt::NonlinearOptions& o = setup.options;

  CaseRun run;
  run.name = c.name;
  run.nonlinear = false;  // no switching functions: no events or loss files
  run.method = setup.method;
  if (emitted) run.method += ", emitted solver";
  rt::NonlinearResult r = rt::simulate_nonlinear(model, p, o);
  const SourceLoc at{sc.file, c.loc.line, c.loc.column};
  for (const auto& e : r.events)  // a located crossing of a singularity
    throw ModelError(at, fmt::format("case '{}': {} at t = {:.9g} s{}", c.name, EulerSingularityGuard::describe(model.middles()[static_cast<size_t>(e.event)]),
                                     e.t, e.located ? "" : " (the step that crossed it)"),
                     exit_run_failed);
  if (model.reached()) throw ModelError(at, fmt::format("case '{}': {}", c.name, *model.reached()), exit_run_failed);
  if (r.status != rt::NonlinearStatus::ok) throw ModelError(at, fmt::format("case '{}': {}", c.name, r.message), exit_run_failed);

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
