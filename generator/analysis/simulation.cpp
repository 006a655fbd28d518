// Simulation of a scenario: derive and check per case, integrate linear cases on the runtime (the
// nonlinear ones in nonlinear_case.cpp), collect the output rows.
#include "analysis/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "check/sanity_checks.hpp"
#include "analysis/compile_model.hpp"
#include "analysis/road_file.hpp"
#include "analysis/scenario.hpp"
#include "analysis/statics.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "eomc/state_space.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"

namespace eomc {

void set_scenario_inputs(rt::SimulationProblem& p, const Scenario& sc, const CompiledInputs& inputs,
                         const std::vector<std::string>& coordinates, std::shared_ptr<const rt::RoadSynthesis> road) {
  const Eigen::Index n = static_cast<Eigen::Index>(coordinates.size());
  p.inputs = [progs = inputs.programs, road](double t, Eigen::VectorXd& u) {
    for (size_t k = 0; k < progs.size(); ++k) u[static_cast<Eigen::Index>(k)] = progs[k](t);
    if (road) road->add_inputs(t, u);
  };
  p.breakpoints = inputs.breakpoints;
  for (size_t k = 0; k < inputs.programs.size(); ++k)
    if (!inputs.programs[k].code.empty()) p.active_inputs.push_back(static_cast<int>(k));
  if (road)
    for (const auto& w : road->wheels) p.active_inputs.insert(p.active_inputs.end(), {w.y_column, w.ydot_column});
  std::sort(p.active_inputs.begin(), p.active_inputs.end());
  p.active_inputs.erase(std::unique(p.active_inputs.begin(), p.active_inputs.end()), p.active_inputs.end());
  if (p.active_inputs.empty()) p.active_inputs.push_back(0);  // keep the driver's input size
  p.x0 = Eigen::VectorXd::Zero(2 * n);
  for (const auto& [name, value] : sc.initial) {
    bool rate = name.ends_with("_dot");
    std::string base_name = rate ? name.substr(0, name.size() - 4) : name;
    auto it = std::find(coordinates.begin(), coordinates.end(), base_name);
    p.x0[(it - coordinates.begin()) + (rate ? n : 0)] = to_double(exact_rational(value));
  }
  p.t0 = 0;
  p.t1 = sc.duration;
}

void require_run_fits(const Scenario& sc, const ScenarioCase& c, double samples, double values_per_sample) {
  if (samples * values_per_sample > max_run_values)
    throw ModelError({sc.file, c.loc.line, c.loc.column},
                     fmt::format("case '{}': {:g} samples of {:g} values each would keep {:g} values; a run keeps at most {:g} (about "
                                 "{:.0f} MB): raise [scenario] output_every or lengthen the step",
                                 c.name, samples, values_per_sample, samples * values_per_sample, max_run_values, max_run_values * 8 / 1e6));
}

CaseIntegration case_integration(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c) {
  CaseIntegration ci;
  ci.method = !req.method.empty() ? req.method : c.method ? *c.method : sc.method;
  if (rt::Method parsed; !rt::parse_method(ci.method, parsed)) {
    const std::string why = fmt::format("unknown method '{}' (rkg, rk4, dopri5, cvode, exponential)", ci.method);
    if (!req.method.empty()) throw usage_error("--method", why);
    throw ModelError(c.method ? c.loc : sc.loc, why);
  }
  if (req.step) {
    const double h = *req.step;
    if (!std::isfinite(h) || !(h > 0) || h > sc.duration)
      throw usage_error("--step", fmt::format("the step must be positive, finite and not longer than the duration {:g} s, got {}", sc.duration, h));
    if (sc.duration / h > max_scenario_steps)
      throw usage_error("--step", fmt::format("duration / step is {:g} steps; a run may have at most {:g}", sc.duration / h, max_scenario_steps));
  }
  ci.h = req.step ? *req.step : c.step ? *c.step : sc.step;
  if (req.rtol && !(*req.rtol >= min_rtol && *req.rtol <= max_rtol))
    throw usage_error("--rtol", fmt::format("rtol must lie in [{:g}, {:g}], got {}", min_rtol, max_rtol, *req.rtol));
  if (req.atol && !(*req.atol > 0 && *req.atol <= max_atol))
    throw usage_error("--atol", fmt::format("atol must lie in (0, {:g}], got {}", max_atol, *req.atol));
  ci.rtol = req.rtol ? *req.rtol : sc.rtol;
  ci.atol = req.atol ? *req.atol : sc.atol;
  return ci;
}

rt::SimulationOptions scenario_options(const SimulateRequest& req, const Scenario& sc, const ScenarioCase& c) {
  rt::SimulationOptions o;
  const CaseIntegration ci = case_integration(req, sc, c);
  if (ci.method == "cvode")
    throw ModelError(c.method || !req.method.empty() ? c.loc : sc.loc,
                     fmt::format("case '{}': cvode integrates models with force laws or gravity; a linear case runs with rkg, rk4, "
                                 "dopri5 or exponential", c.name),
                     req.method.empty() ? exit_model_error : exit_usage);
  if (!rt::parse_method(ci.method, o.method)) internal_bug("method '" + ci.method + "' not parsed");
  o.h = ci.h;
  o.output_every = sc.output_every;
  o.rtol = ci.rtol;
  o.atol = ci.atol;
  return o;
}

std::map<std::string, GiNaC::numeric> case_overrides(const SimulateRequest& req, const ScenarioCase& c) {
  return case_parameters(c, req.overrides);
}

rt::RoadSynthesis synthesize_scenario_road(const Scenario& sc, const Derivation& d) {
  const ScenarioRoad& sr = *sc.road;
  RoadFile file = load_road(sr.file, *d.model, *d.symbols);
  rt::RoadExcitation ex;
  ex.psd = file.psd;
  ex.coherence = file.coherence;
  ex.speed = sr.speed;
  const auto& names = d.symbols->road_names();
  std::vector<std::pair<int, int>> columns;
  for (size_t k = 0; k < file.wheels.size(); ++k) {
    const RoadWheel& w = file.wheels[k];
    for (const auto& in : sc.inputs)
      if (in.name == w.input)
        throw ModelError(in.loc, fmt::format("input '{}' is also a wheel of the [road] ({}): give it one source", in.name, sr.file));
    const int col = static_cast<int>(std::find(names.begin(), names.end(), w.input) - names.begin());
    columns.push_back({col, static_cast<int>(names.size()) + col});
    ex.wheels.push_back({static_cast<int>(k), w.track, w.distance});
  }
  return rt::synthesize_road(ex, columns, sr.from, sr.to, sr.harmonics, sr.seed);
}

std::vector<CaseRun> run_scenario(const SimulateRequest& req, std::ostream& err) {
  Model base = load_model(req.model_path);
  return run_scenario(req, base, load_scenario(req.scenario_path, base), err);
}

std::vector<CaseRun> run_scenario(const SimulateRequest& req, const Model& base, const Scenario& sc, std::ostream& err) {
  std::vector<CaseRun> runs;
  std::shared_ptr<rt::GeneratedModel> compiled;
  std::map<std::string, double> compiled_values;  // what the compiled model holds now
  std::shared_ptr<rt::NonlinearModel> compiled_nonlinear;
  std::shared_ptr<rt::MultibodyModel> emitted_multibody;
  if (req.compile && base.large_motion) {
    Derivation defaults = derive_model(base);
    emitted_multibody = compile_and_load_multibody(defaults.multibody->equations, req.model_path, base.source_text, err);
  }
  if (req.compile && !base.large_motion) {
    Derivation defaults = derive_model(base);
    if (defaults.nonlinear && defaults.symbols->has_nonlinear_elements())
      compiled_nonlinear = compile_and_load_nonlinear(defaults, req.model_path, base.source_text, err);
    else
      compiled = compile_and_load(defaults, req.model_path, base.source_text, err);
    GiNaC::exmap values = defaults.symbols->parameter_values();
    for (const auto& p : base.parameters) compiled_values[p.name] = to_double(values.at(defaults.symbols->named(p.name)));
  }
  for (const ScenarioCase& c : sc.cases) {
    if (!req.only_case.empty() && c.name != req.only_case) continue;
    Derivation d = derive_model(base, case_overrides(req, c));
    if (d.multibody) {
      if (!req.skip_check) require_identical_routes(d, 2);
      if (emitted_multibody) {  // the emitted solver at this case's parameters
        GiNaC::exmap values = d.symbols->parameter_values();
        for (const auto& p : base.parameters) emitted_multibody->set_parameter(p.name, to_double(values.at(d.symbols->named(p.name))));
      }
      runs.push_back(run_multibody_case(req, sc, c, d, emitted_multibody.get()));
      continue;
    }
    std::ostringstream warnings;
    report_sanity_warnings(d, warnings);
    if (!warnings.str().empty()) err << fmt::format("eomc simulate [{}]:\n", c.name) << warnings.str();
    if (!req.skip_check) require_identical_routes(d, 2);
    const bool linearized = c.linearized.value_or(sc.linearized);
    if (d.nonlinear && d.symbols->has_nonlinear_elements() && !linearized) {
      if (req.compile && !compiled_nonlinear)
        throw unsupported(c.loc, fmt::format("case '{}': linearized = false with --compile on a model compiled linear", c.name));
      std::shared_ptr<const rt::RoadSynthesis> road;
      if (sc.road) road = std::make_shared<rt::RoadSynthesis>(synthesize_scenario_road(sc, d));
      if (compiled_nonlinear) {
        // The emitted solver at this case's parameters (each set updates its matrices and laws).
        auto* laws = dynamic_cast<rt::ForceLawModel*>(compiled_nonlinear.get());
        if (!laws) internal_bug("the emitted nonlinear solver is not a force-law model");
        GiNaC::exmap values = d.symbols->parameter_values();
        for (const auto& p : base.parameters) {
          double v = to_double(values.at(d.symbols->named(p.name)));
          if (compiled_values[p.name] == v) continue;
          laws->set_parameter(p.name, v);
          compiled_values[p.name] = v;
        }
      }
      runs.push_back(run_nonlinear_case(req, sc, c, d, road, compiled_nonlinear.get()));
      continue;
    }
    const SolvedSystem& s = d.solved;
    const Eigen::Index n = static_cast<Eigen::Index>(s.n());
    Eigen::MatrixXd G = to_eigen(s.G);
    const Eigen::Index m = G.cols() - 2 * n;
    rt::SimulationProblem p;
    rt::companion_form(G, p.A, p.B);
    if (compiled) {
      // The emitted solver: parameters set at run time (each set recomputes its constant
      // matrices, so only the ones that change), its own constant matrices and RHS.
      GiNaC::exmap values = d.symbols->parameter_values();
      for (const auto& p : base.parameters) {
        double v = to_double(values.at(d.symbols->named(p.name)));
        if (compiled_values[p.name] == v) continue;
        compiled->set_parameter(p.name, v);
        compiled_values[p.name] = v;
      }
      p.A = compiled->A();
      p.B = compiled->B();
      p.rhs = [compiled](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) {
        dx.resize(x.size());
        return compiled->rhs(t, x.data(), u.data(), dx.data());
      };
    }
    std::shared_ptr<const rt::RoadSynthesis> road;
    if (sc.road) road = std::make_shared<rt::RoadSynthesis>(synthesize_scenario_road(sc, d));
    set_scenario_inputs(p, sc, compile_inputs(sc, *d.symbols), s.coordinates, road);
    rt::SimulationOptions o = scenario_options(req, sc, c);
    if (req.progress)
      o.progress = [&err, name = c.name](double f) { err << fmt::format("\r  case {}: {:3.0f}%", name, 100 * f) << std::flush; };

    // Outputs: coordinates by index, interaction forces as rows of the Newton-Euler solution.
    CaseRun run;
    run.name = c.name;
    run.method = o.method == rt::Method::dopri5 ? fmt::format("dopri5 at rtol = {:g}, atol = {:g}", o.rtol, o.atol)
                                                : fmt::format("{} at h = {} s", rt::method_name(o.method), o.h);
    std::vector<std::pair<int, Eigen::RowVectorXd>> outs;  // state index, or -1 with a force row over [x; v; u]
    std::optional<SolvedInteractions> forces;
    for (const auto& name : sc.outputs) {
      auto it = std::find(s.coordinates.begin(), s.coordinates.end(), name);
      if (it != s.coordinates.end()) {
        outs.push_back({static_cast<int>(it - s.coordinates.begin()), {}});
      } else {
        if (!d.newton.full_system)
          throw unsupported(sc.loc, fmt::format("output '{}': interaction forces of a model with massless coordinates", name));
        if (!forces) forces = solve_interactions(*d.symbols, d.newton.interactions, d.symbols->parameter_values());
        auto f = std::find(forces->unknowns.begin(), forces->unknowns.begin() + static_cast<long>(forces->n_interactions), name);
        if (f == forces->unknowns.begin() + static_cast<long>(forces->n_interactions))
          throw ModelError(sc.loc, fmt::format("output '{}' is neither a coordinate nor an interaction force of the model", name));
        Eigen::MatrixXd Z = to_eigen(forces->Z);
        outs.push_back({-1, Z.row(f - forces->unknowns.begin())});
      }
      run.columns.push_back(name);
    }
    // A model under gravity reports its forces in total, as its nonlinear runs do: the static
    // forces (eomc statics) plus the dynamic ones about the equilibrium.
    std::vector<double> static_force(outs.size(), 0.0);
    std::vector<std::string> total_names;  // a model under gravity: its interactions in total
    Eigen::VectorXd z_static;
    if (d.nonlinear) {
      const Equilibrium eq = equilibrium_of(d);
      const rt::ForceLawModel& model = *eq.model;
      const std::vector<double>& z = eq.outputs;
      z_static.resize(model.linear_part().n_outputs());
      for (int j = 0; j < model.linear_part().n_outputs(); ++j) {
        z_static(j) = z[static_cast<size_t>(j)];
        total_names.push_back(model.output_name(j));
      }
      for (size_t k = 0; k < outs.size(); ++k)
        for (int j = 0; outs[k].first < 0 && j < model.n_outputs(); ++j)
          if (run.columns[k] == model.output_name(j)) static_force[k] = z[static_cast<size_t>(j)];
    }
    std::optional<StressOutputs> stresses;
    Eigen::MatrixXd Z_total;  // rows of the interactions over w, for stresses in total
    if (req.stresses || sc.stresses) {
      const SourceLoc asked_at = sc.stresses ? sc.stresses_loc : SourceLoc{"--stresses", 0, 0};
      if (!d.newton.full_system) throw unsupported(asked_at, "stresses of a model with massless coordinates");
      if (!forces) forces = solve_interactions(*d.symbols, d.newton.interactions, d.symbols->parameter_values());
      if (d.nonlinear) {
        stresses = stress_outputs(d, interactions_as_values(total_names), asked_at);
        Z_total = to_eigen(forces->Z).topRows(static_cast<Eigen::Index>(total_names.size()));
      } else {
        stresses = stress_outputs(d, *forces, asked_at);
      }
      for (auto& col : stresses->columns()) run.columns.push_back(std::move(col));
    }
    // What the run keeps, bounded before anything is allocated: its samples (state and inputs)
    // and rows, and for the plots every step of a fixed-step method (the CSV keeps every
    // output_every-th, the same steps: recording does not change the stepping) when that fits.
    const double steps = std::ceil(sc.duration / o.h);
    const double per_sample = static_cast<double>(2 * n + m + static_cast<Eigen::Index>(run.columns.size()) + 1);
    require_run_fits(sc, c, steps / o.output_every + 1, per_sample);
    const bool every_step = o.method != rt::Method::dopri5 && (steps + 1) * per_sample <= max_run_values;
    const int keep_every = o.output_every;
    if (every_step) o.output_every = 1;
    run.result = rt::simulate(p, o);
    if (req.progress) err << "\n";
    if (run.result.status != rt::StepStatus::ok)
      throw ModelError({sc.file, c.loc.line, c.loc.column}, fmt::format("case '{}': {}", c.name, run.result.message), exit_run_failed);
    if (every_step) run.coordinates = s.coordinates;
    for (size_t i = 0; i < run.result.samples.size(); ++i) {
      const auto& smp = run.result.samples[i];
      if (every_step) {
        std::vector<double> step{smp.t};
        step.insert(step.end(), smp.x.data(), smp.x.data() + n);
        run.trace.push_back(std::move(step));
        if (i % static_cast<size_t>(keep_every) != 0 && i + 1 != run.result.samples.size()) continue;
      }
      std::vector<double> row{smp.t};
      Eigen::VectorXd w(2 * n + m);
      w << smp.x, smp.u;
      for (size_t k = 0; k < outs.size(); ++k)
        row.push_back(outs[k].first >= 0 ? smp.x[outs[k].first] : static_force[k] + outs[k].second.dot(w));
      if (stresses) stresses->append(d.nonlinear ? Eigen::VectorXd(z_static + Z_total * w) : w, row);
      run.rows.push_back(std::move(row));
    }
    if (stresses) {
      run.stress_unit = stresses->unit;
      run.peak_stresses = peak_stresses(*stresses, run.columns, run.rows);
    }
    runs.push_back(std::move(run));
  }
  if (runs.empty()) throw ModelError({sc.file, 0, 0}, fmt::format("no case named '{}'", req.only_case), exit_usage);
  return runs;
}

}  // namespace eomc
