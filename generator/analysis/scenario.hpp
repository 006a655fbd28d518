// Scenario files: inputs as functions of time, initial conditions, method, outputs, cases.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "eomc/expression_program.hpp"
#include "eomc/simulation.hpp"
#include "model/model_ir.hpp"
#include "model/symbols.hpp"

namespace eomc {

struct ScenarioInput {
  std::string name;  // a model input
  ExprText expr;     // function of t
  double from = -1e300, to = 1e300;
  SourceLoc loc;
};

struct ScenarioCase {
  std::string name;
  std::map<std::string, std::string> parameters;  // exact decimal overrides
  std::optional<std::string> method;
  std::optional<double> step;
  std::optional<bool> linearized;
  SourceLoc loc;
};

// A random road under the model (eomc psd's road file, synthesized in time: road_synthesis.hpp).
struct ScenarioRoad {
  std::string file;  // the road file, relative to the scenario file's directory when not absolute
  double speed = 0;  // model length unit per second
  std::uint64_t seed = 1;
  int harmonics = 1000;
  double from = 0.5, to = 30;  // Hz
  SourceLoc loc;
};

struct Scenario {
  std::string file, title;
  double duration = 1, step = 1e-3;
  std::string method = "rkg";
  int output_every = 1;
  double rtol = 1e-9, atol = 1e-12;
  std::vector<std::string> outputs;  // coordinates and interaction forces to write
  std::vector<std::string> plot;     // coordinates to plot, one panel each
  bool stresses = false;             // beam section stresses as outputs (section_stresses.hpp)
  SourceLoc stresses_loc;
  std::map<std::string, std::string> initial;  // "x10" or "x10_dot" -> exact decimal
  std::vector<ScenarioInput> inputs;
  std::vector<ScenarioCase> cases;   // at least one ("nominal" when the file gives none)
  std::optional<ScenarioRoad> road;
  // A model with force laws runs nonlinear (its laws in the RHS, from the static equilibrium)
  // unless the scenario or a case says linearized = true: the model about its equilibrium.
  bool linearized = false;
  SourceLoc loc;
};

// At most this many steps (duration / step) in a scenario or one of its cases, or with --step.
inline constexpr double max_scenario_steps = rt::max_run_steps;
// The adaptive methods' tolerances (dopri5, cvode): rtol in [1e-14, 0.1] (below, the error
// control asks for less than double precision resolves), atol in (0, 1e-3] model units (the
// runtime's own bound for a state that starts at rest, rt::simulate).
inline constexpr double min_rtol = 1e-14, max_rtol = 0.1, max_atol = 1e-3;
// A [road] may have at most this many harmonics, and harmonics x steps at most this many
// evaluations (the synthesis sums every harmonic at every input evaluation).
inline constexpr long long max_road_harmonics = 100000;
inline constexpr double max_road_evaluations = 1e9;

// Reads and validates a scenario against a model: input, coordinate, output and parameter
// names must exist. Throws ModelError with file:line:col.
Scenario load_scenario(const std::string& path, const Model& model);
// Same, from text already in memory (tests, fuzzing); `path` names it in diagnostics.
Scenario load_scenario_from_string(const std::string& text, const std::string& path, const Model& model);

// The scenario's inputs compiled for the runtime, in the model's input column order
// [y..., y_dot..., F...]: each road input's rate is its expression differentiated in t.
struct CompiledInputs {
  std::vector<rt::ExpressionProgram> programs;  // one per column; empty program means zero
  std::vector<double> breakpoints;               // interval ends
  std::vector<std::string> derivative_texts;     // "y33_dot = ..." for the record
};
CompiledInputs compile_inputs(const Scenario& scenario, const SymbolTable& symbols);

// A case's parameters: its own, then `overrides` (a command's --set) on top.
std::map<std::string, GiNaC::numeric> case_parameters(const ScenarioCase& c, const std::map<std::string, GiNaC::numeric>& overrides);
// Every case of the scenario at `path` with its parameters, or one unnamed case of `overrides`
// alone when there is no scenario (modes, frf).
std::vector<std::pair<std::string, std::map<std::string, GiNaC::numeric>>> parameter_cases(
    const std::string& path, const Model& model, const std::map<std::string, GiNaC::numeric>& overrides);

// A GiNaC function of t as a runtime program (throws ModelError at `loc` if it uses anything
// else than t, numbers and the known functions).
rt::ExpressionProgram compile_program(const GiNaC::ex& e, const GiNaC::symbol& t, const SourceLoc& loc);

}  // namespace eomc
