// Simulation of a scenario's cases: a model and a scenario to time histories per case (linear,
// or nonlinear from the static equilibrium for a model with force laws), on the runtime's
// integrators. Writes nothing: commands/simulate_command writes the CSV and SVG files.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "analysis/scenario.hpp"
#include "analysis/section_stresses.hpp"
#include "derive/pipeline.hpp"
#include "eomc/nonlinear_simulation.hpp"
#include "eomc/road_synthesis.hpp"
#include "eomc/nonlinear_model.hpp"
#include "eomc/simulation.hpp"
#include "model/model_ir.hpp"

namespace eomc {

struct SimulateRequest {
  std::string model_path, scenario_path;
  std::map<std::string, GiNaC::numeric> overrides;  // on top of each case's parameters
  std::string method;                                // overrides the scenario's and the cases'
  std::optional<double> step;                        // overrides the cases' and the scenario's (checked: finite, > 0)
  std::optional<double> rtol, atol;                  // adaptive tolerances, override the scenario's (checked)
  std::string only_case;                             // run just this case when not empty
  bool compile = false;                              // integrate the emitted code compiled on the fly
  bool skip_check = false;
  bool progress = false;                             // print progress to `err`
  bool stresses = false;                             // add the beam section stresses (also [scenario] stresses)
};

// One case's run, for tests and the command.
struct CaseRun {
  std::string name, method;
  rt::SimulationResult result;
  std::vector<std::string> columns;        // output names
  std::vector<std::vector<double>> rows;   // t then the outputs, per sample
  // The coordinates at every integration step (what the plots draw; nonlinear runs and the
  // fixed-step methods), as deviations from the static equilibrium.
  std::vector<std::string> coordinates;            // of the trace
  std::vector<std::vector<double>> trace;          // t then every coordinate, per step
  // A nonlinear run (a model with force laws): the switching functions' events and each
  // contact's loss intervals.
  bool nonlinear = false;
  std::vector<std::string> event_names;
  std::vector<rt::ContactEvent> events;
  std::vector<rt::LossInterval> loss_intervals;
  // With stresses: each section's peak von Mises over the rows, and the stresses' unit.
  std::vector<PeakStress> peak_stresses;
  StressUnit stress_unit;
};

// Runs every case of the scenario. Throws ModelError for bad input or a failed run (the
// message carries the stability diagnosis); writes nothing itself.
std::vector<CaseRun> run_scenario(const SimulateRequest& req, std::ostream& err);
// Same, for a model and scenario already loaded.
std::vector<CaseRun> run_scenario(const SimulateRequest& req, const Model& model, const Scenario& scenario, std::ostream& err);

// The steps a run shares with a study: the scenario's inputs, initial state and duration on a
// problem over `coordinates`; the method and step (request over case over scenario); the
// parameters of a case (its own, then the request's --set).
// `road`: the scenario's [road] synthesized (or null), added to the inputs.
void set_scenario_inputs(rt::SimulationProblem& p, const Scenario& sc, const CompiledInputs& inputs,
                         const std::vector<std::string>& coordinates, std::shared_ptr<const rt::RoadSynthesis> road);
rt::SimulationOptions scenario_options(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c);
// The method name, step and tolerances of a case (request over case over scenario), each
// checked: a bad value from the request is a usage error at its option (--method, --step),
// one from the scenario is located at the case or the scenario.
struct CaseIntegration {
  std::string method;
  double h = 0, rtol = 0, atol = 0;
};
CaseIntegration case_integration(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c);
// At most this many values (samples x columns, and steps x coordinates for the plots' every-step
// trace) are kept of one run: about 400 MB of doubles.
inline constexpr double max_run_values = 5e7;
// Throws (located at the case) when `samples` x `values_per_sample` exceeds max_run_values.
void require_run_fits(const Scenario& sc, const ScenarioCase& c, double samples, double values_per_sample);
std::map<std::string, GiNaC::numeric> case_overrides(const SimulateRequest& req, const ScenarioCase& c);
// The scenario's [road] synthesized for a derivation: the road file's PSD and wheels, the wheel
// inputs' columns in the model's input order [y..., y_dot..., F...].
rt::RoadSynthesis synthesize_scenario_road(const Scenario& scenario, const Derivation& d);

// What a nonlinear case (force laws, large motion) integrates: the scenario's inputs and initial
// state over `coordinates` (plus `x_offset`, the equilibrium, when it is not empty), the
// integrator's options (request over case over scenario; the exponential method refused with
// "...linear models; <exponential_refusal>"), the run's samples bounded for `model`, and the
// method as the report states it ("dopri5 at rtol = 1e-09, atol = 1e-12 (<kind>)").
struct NonlinearCaseSetup {
  rt::NonlinearProblem problem;
  rt::NonlinearOptions options;
  std::string method;
};
NonlinearCaseSetup nonlinear_case_setup(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c, const SymbolTable& symbols,
                                        const std::vector<std::string>& coordinates, std::shared_ptr<const rt::RoadSynthesis> road,
                                        const Eigen::VectorXd& x_offset, const rt::NonlinearModel& model,
                                        const std::string& exponential_refusal, const char* kind);

// One case of a model with force laws, integrated nonlinear from its static equilibrium
// (analysis/nonlinear_case.cpp): coordinates as deviations from that equilibrium, interaction
// forces in total (static and dynamic), and a column "<contact>.in_contact" per contact.
// `compiled`: the emitted solver (simulate --compile) at the case's parameters, else null (the
// interpreted model).
CaseRun run_nonlinear_case(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c, const Derivation& d,
                           std::shared_ptr<const rt::RoadSynthesis> road, const rt::NonlinearModel* compiled = nullptr);

// One case of a large-motion model (analysis/multibody_case.cpp): coordinates and rates absolute
// (from the reference configuration), the model's outputs (positions, energies, spring forces,
// joint reactions) by name.
// `emitted`: the compiled solver (simulate --compile), else null (the interpreted model).
CaseRun run_multibody_case(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c, const Derivation& d,
                           const rt::NonlinearModel* emitted = nullptr);

}  // namespace eomc
