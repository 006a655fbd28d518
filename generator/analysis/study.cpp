// Studies over parameter points: derive and check once per topology, compile the model to a
// program, then evaluate and integrate every point numerically on all cores.
#include "analysis/study.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>

#include <Eigen/Sparse>
#include <fmt/format.h>

#include "analysis/ranks.hpp"
#include "analysis/topology_cache.hpp"
#include "eomc/modal_analysis.hpp"
#include "eomc/model_program.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"
#include "output/model_program.hpp"

namespace eomc {

namespace {

ModelError usage(const char* option, const std::string& text, const std::string& why) {
  return usage_error(option, fmt::format("'{}': {}", text, why));
}

double number_of(const std::string& s, const char* option, const std::string& text) {
  if (s.empty() || s.find_first_not_of("0123456789.eE+-") != std::string::npos) throw usage(option, text, fmt::format("'{}' is not a number", s));
  try {
    size_t used = 0;
    double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw usage(option, text, fmt::format("'{}' is not a number", s));
    return v;
  } catch (const std::logic_error&) {
    throw usage(option, text, fmt::format("'{}' is not a number", s));
  }
}

// Everything a point of one topology needs, built once (GiNaC, one thread), then read-only.
struct TopologyPlan {
  std::shared_ptr<const rt::ModelProgram> program;
  CompiledInputs inputs;
  std::shared_ptr<const rt::RoadSynthesis> road;  // the scenario's [road], synthesized once
  std::vector<int> parameter_slots;  // index in program->parameters of each studied parameter
  std::vector<std::pair<int, int>> statistic_sources;  // (coordinate index, -1) or (-1, output index)
};

struct StudyPoint {
  std::vector<double> values;                     // the studied parameters
  std::map<std::string, GiNaC::numeric> overrides;  // the same, exact, with the case's and --set's
  std::string topology;
};

std::string describe(const std::vector<std::string>& names, const std::vector<double>& values) {
  std::string s;
  for (size_t j = 0; j < names.size(); ++j) s += fmt::format("{}{}={}", j ? " " : "", names[j], values[j]);
  return s;
}

// Sparse x' = A x + B u: the models' state matrices are mostly structural zeros.
rt::LtiRhs sparse_rhs(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  auto a = std::make_shared<Eigen::SparseMatrix<double>>(A.sparseView());
  auto b = std::make_shared<Eigen::SparseMatrix<double>>(B.sparseView());
  return [a, b](double, const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) {
    dx = *a * x + *b * u;
    return 0;
  };
}

std::vector<double> point_statistics(const StudyRequest& req, const TopologyPlan& plan, const rt::InterpretedModel& model,
                                     const rt::SimulationResult& run) {
  std::vector<double> out;
  const Eigen::MatrixXd& Z = model.output_matrix();
  for (size_t s = 0; s < req.statistics.size(); ++s) {
    const StudyStatistic& st = req.statistics[s];
    if (st.kind == StudyStatistic::Kind::first_frequency) {
      rt::ModalResult modes = rt::modal_analysis(model.M(), model.C(), model.K(), 1e-10);
      double f = std::nan("");
      for (const auto& m : modes.undamped)
        if (!m.zero_mode) {
          f = m.frequency_hz;
          break;
        }
      out.push_back(f);
      continue;
    }
    auto [coordinate, force] = plan.statistic_sources[s];
    double peak = 0, square = 0;
    for (const auto& smp : run.samples) {
      double v;
      if (coordinate >= 0) {
        v = smp.x[coordinate];
      } else {
        Eigen::VectorXd w(smp.x.size() + smp.u.size());
        w << smp.x, smp.u;
        v = Z.row(force).dot(w);
      }
      peak = std::max(peak, std::abs(v));
      square += v * v;
    }
    out.push_back(st.kind == StudyStatistic::Kind::peak ? peak : std::sqrt(square / static_cast<double>(std::max<size_t>(run.samples.size(), 1))));
  }
  return out;
}

}  // namespace

ParameterDraw parse_draw(const std::string& text) {
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw usage("--draw", text, "expected NAME=uniform:LOW:HIGH, NAME=normal:MEAN:SD or NAME=lognormal:MU:SIGMA");
  ParameterDraw d;
  d.name = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  auto c1 = rest.find(':'), c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
  if (c2 == std::string::npos || rest.find(':', c2 + 1) != std::string::npos) throw usage("--draw", text, "expected DISTRIBUTION:A:B");
  std::string kind = rest.substr(0, c1);
  d.distribution.a = number_of(rest.substr(c1 + 1, c2 - c1 - 1), "--draw", text);
  d.distribution.b = number_of(rest.substr(c2 + 1), "--draw", text);
  if (kind == "uniform") {
    d.distribution.kind = rt::Distribution::Kind::uniform;
    if (!(d.distribution.a < d.distribution.b)) throw usage("--draw", text, "uniform needs LOW < HIGH");
  } else if (kind == "normal" || kind == "lognormal") {
    d.distribution.kind = kind == "normal" ? rt::Distribution::Kind::normal : rt::Distribution::Kind::lognormal;
    if (!(d.distribution.b > 0)) throw usage("--draw", text, "the standard deviation must be positive");
  } else {
    throw usage("--draw", text, fmt::format("unknown distribution '{}' (uniform, normal, lognormal)", kind));
  }
  return d;
}

StudyStatistic parse_statistic(const std::string& text) {
  StudyStatistic s;
  s.label = text;
  if (text == "f1") {
    s.kind = StudyStatistic::Kind::first_frequency;
    return s;
  }
  auto colon = text.find(':');
  std::string kind = colon == std::string::npos ? text : text.substr(0, colon);
  if (colon == std::string::npos || colon + 1 == text.size() || (kind != "peak" && kind != "rms"))
    throw usage("--stat", text, "expected peak:OUTPUT, rms:OUTPUT or f1");
  s.kind = kind == "peak" ? StudyStatistic::Kind::peak : StudyStatistic::Kind::rms;
  s.output = text.substr(colon + 1);
  return s;
}

StudyResult run_study(const StudyRequest& req, std::ostream& err) {
  const SimulateRequest& sim = req.simulate;
  Model base = load_model(sim.model_path);
  Scenario sc = load_scenario(sim.scenario_path, base);
  const ScenarioCase* c = &sc.cases.front();
  if (!sim.only_case.empty()) {
    auto it = std::find_if(sc.cases.begin(), sc.cases.end(), [&](const ScenarioCase& x) { return x.name == sim.only_case; });
    if (it == sc.cases.end()) throw ModelError({sc.file, 0, 0}, fmt::format("no case named '{}'", sim.only_case), exit_usage);
    c = &*it;
  }
  if (req.threads < 0 || req.threads > max_study_threads)
    throw usage_error("--threads", fmt::format("{} threads; a study runs on 0 (every core) to {}", req.threads, max_study_threads));
  StudyResult result;
  result.case_name = c->name;

  // The points: drawn (seeded per point) or on a grid.
  std::vector<StudyPoint> points;
  const std::map<std::string, GiNaC::numeric> fixed = case_overrides(sim, *c);
  if (!req.draws.empty() == !req.sweep.empty()) throw usage_error("--samples", "a study draws parameters (--draw with --samples) or sweeps them (--sweep), not both");
  if (!req.draws.empty()) {
    if (req.samples < 1) throw usage_error("--samples", "a Monte Carlo study needs --samples N with N >= 1");
    if (req.samples > max_study_points)
      throw usage_error("--samples", fmt::format("{} samples; a study may have at most {}", req.samples, max_study_points));
    for (const auto& d : req.draws) result.parameter_names.push_back(d.name);
    for (int k = 0; k < req.samples; ++k) {
      rt::SampleStream stream(req.seed, static_cast<std::uint64_t>(k));
      StudyPoint p;
      for (const auto& d : req.draws) {
        p.values.push_back(stream.draw(d.distribution));
        if (!std::isfinite(p.values.back()))  // a lognormal's exp overflows for mu + k sigma past ~709
          throw usage_error("--draw", fmt::format("sample {}: the draw of '{}' is not finite ({}): its distribution reaches past the "
                                                  "largest double", k + 1, d.name, p.values.back()));
      }
      points.push_back(std::move(p));
    }
  } else {
    for (const auto& a : req.sweep) {
      if (a.points != req.sweep.front().points)
        throw usage_error("--sweep", fmt::format("swept parameters advance together: '{}' has {} points, '{}' has {}", a.name, a.points,
                                                        req.sweep.front().name, req.sweep.front().points));
      result.parameter_names.push_back(a.name);
    }
    for (int k = 0; k < req.sweep.front().points; ++k) {
      StudyPoint p;
      for (const auto& a : req.sweep) p.values.push_back(a.value(k).to_double());
      points.push_back(std::move(p));
    }
  }
  for (const auto& name : result.parameter_names) {
    bool plain = std::any_of(base.parameters.begin(), base.parameters.end(), [&](const Parameter& p) { return p.name == name; });
    if (!plain) throw usage_error("--draw", fmt::format("cannot vary '{}': it is not a parameter with a value in {}", name, base.file));
  }
  for (const auto& s : req.statistics) result.statistic_labels.push_back(s.label);
  if (req.statistics.empty()) throw usage_error("--stat", "a study needs at least one --stat (peak:OUTPUT, rms:OUTPUT or f1)");

  // One derivation, check and program per topology (the `when` conditions at each point).
  TopologyCache cache(base, !sim.skip_check);
  bool conditional = std::any_of(base.derived.begin(), base.derived.end(), [](const auto& d) { return d.when.has_value(); }) ||
                     std::any_of(base.coordinates.begin(), base.coordinates.end(), [](const auto& d) { return d.when.has_value(); }) ||
                     std::any_of(base.bodies.begin(), base.bodies.end(), [](const auto& d) { return d.when.has_value(); }) ||
                     std::any_of(base.elements.begin(), base.elements.end(), [](const auto& d) { return d.when.has_value(); });
  std::map<std::string, TopologyPlan> plans;
  for (size_t k = 0; k < points.size(); ++k) {
    StudyPoint& p = points[k];
    p.overrides = fixed;
    for (size_t j = 0; j < p.values.size(); ++j) p.overrides[result.parameter_names[j]] = exact_rational(fmt::format("{}", p.values[j]));
    p.topology = conditional ? cache.topology_key(p.overrides) : std::string();
    if (plans.count(p.topology)) continue;
    try {
      EvaluatedPoint ep = cache.evaluate(p.overrides);
      const Derivation& d = *ep.derivation;
      TopologyPlan plan;
      plan.program = std::make_shared<rt::ModelProgram>(compile_model_program(d));
      plan.inputs = compile_inputs(sc, *d.symbols);
      if (sc.road) plan.road = std::make_shared<rt::RoadSynthesis>(synthesize_scenario_road(sc, d));
      for (const auto& name : result.parameter_names)
        plan.parameter_slots.push_back(static_cast<int>(std::find(plan.program->parameters.begin(), plan.program->parameters.end(), name) -
                                                        plan.program->parameters.begin()));
      for (const auto& st : req.statistics) {
        if (st.kind == StudyStatistic::Kind::first_frequency) {
          plan.statistic_sources.push_back({-1, -1});
          continue;
        }
        const auto& coords = plan.program->coordinate_names;
        const auto& forces = plan.program->output_names;
        auto ci = std::find(coords.begin(), coords.end(), st.output);
        auto fi = std::find(forces.begin(), forces.end(), st.output);
        if (ci != coords.end()) plan.statistic_sources.push_back({static_cast<int>(ci - coords.begin()), -1});
        else if (fi != forces.end()) plan.statistic_sources.push_back({-1, static_cast<int>(fi - forces.begin())});
        else throw usage_error("--stat", fmt::format("'{}' is neither a coordinate nor an interaction force of {}", st.output, base.file));
      }
      plans.emplace(p.topology, std::move(plan));
    } catch (const ModelError& e) {
      throw ModelError(e.where(), fmt::format("at study point {}/{} ({}): {}", k + 1, points.size(), describe(result.parameter_names, p.values), e.what()),
                       e.exit_code());
    }
  }
  result.topologies = plans.size();

  // Every point of this rank (point k on rank k mod size) on every core; each point's result
  // lands at its own index. The lowest failing point stops the study.
  const Ranks& ranks = Ranks::world();
  std::vector<int> mine;
  for (int k = 0; k < static_cast<int>(points.size()); ++k)
    if (ranks.mine(k)) mine.push_back(k);
  const size_t width = req.statistics.size();
  result.parameters.resize(points.size());
  result.statistics.assign(points.size(), std::vector<double>(width, 0.0));
  std::mutex failure_mutex;
  std::optional<ModelError> failure;
  int failed_at = INT_MAX;
  auto start = std::chrono::steady_clock::now();
  rt::parallel_for(static_cast<int>(mine.size()), req.threads, [&](int i) {
    const int k = mine[static_cast<size_t>(i)];
    const StudyPoint& p = points[static_cast<size_t>(k)];
    const TopologyPlan& plan = plans.at(p.topology);
    try {
      auto fail = [&](const std::string& why, int code) {
        return ModelError({sc.file, c->loc.line, c->loc.column},
                          fmt::format("at study point {}/{} ({}): {}", k + 1, points.size(), describe(result.parameter_names, p.values), why), code);
      };
      std::vector<double> values = plan.program->defaults;
      for (size_t j = 0; j < p.values.size(); ++j) values[static_cast<size_t>(plan.parameter_slots[j])] = p.values[j];
      rt::InterpretedModel model(plan.program, values);
      if (!model.valid()) throw fail("the mass matrix is not positive definite, or a matrix entry is not finite, at these values", exit_run_failed);
      rt::SimulationProblem problem;
      problem.A = model.A();
      problem.B = model.B();
      problem.rhs = sparse_rhs(problem.A, problem.B);
      set_scenario_inputs(problem, sc, plan.inputs, plan.program->coordinate_names, plan.road);
      rt::SimulationOptions o = scenario_options(sim, sc, *c);
      o.output_every = 1;  // statistics over every step
      rt::SimulationResult run = rt::simulate(problem, o);
      if (run.status != rt::StepStatus::ok) throw fail(run.message, exit_run_failed);
      result.statistics[static_cast<size_t>(k)] = point_statistics(req, plan, model, run);
    } catch (const ModelError& e) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (k < failed_at) {
        failed_at = k;
        failure.emplace(e);
      }
    }
  });
  const int lowest = ranks.lowest(failed_at);
  if (lowest != INT_MAX) {
    const int code = ranks.broadcast(failure && failed_at == lowest ? failure->exit_code() : 0, lowest % ranks.size());
    if (failure && failed_at == lowest) throw *failure;
    throw ExitQuietly{code};  // another rank reports the point
  }
  ranks.gather_rows(result.statistics);
  for (size_t k = 0; k < points.size(); ++k) result.parameters[k] = points[k].values;
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  err << fmt::format("eomc: {} points of case '{}' in {:.2f} s ({} topolog{} derived)\n", points.size(), c->name, seconds, plans.size(),
                     plans.size() == 1 ? "y" : "ies");
  for (size_t s = 0; s < req.statistics.size(); ++s) {
    std::vector<double> column;
    for (const auto& row : result.statistics) column.push_back(row[s]);
    result.summaries.push_back(rt::summarize(column));
  }
  return result;
}

}  // namespace eomc
