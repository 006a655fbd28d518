// Frequency response of a derivation: its numeric frequency model (named inputs and outputs) and H(j w) per case.
#include "analysis/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "analysis/scenario.hpp"
#include "derive/solve.hpp"
#include "eomc/modal_analysis.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"

namespace eomc {

namespace {

long index_of(const std::vector<std::string>& v, const std::string& s) {
  auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? -1 : it - v.begin();
}

}  // namespace

rt::FrequencyModel frequency_model(const Derivation& d, const std::vector<std::string>& inputs,
                                   const std::vector<std::string>& outputs, const std::string& where_inputs,
                                   const std::string& where_outputs) {
  const SolvedSystem& s = d.solved;
  const Eigen::Index n = static_cast<Eigen::Index>(s.n());
  const Eigen::Index ny = static_cast<Eigen::Index>(s.road_inputs.size());
  rt::FrequencyModel f = rt::zero_frequency_model(n, static_cast<Eigen::Index>(inputs.size()), static_cast<Eigen::Index>(outputs.size()));
  f.inputs = inputs;
  f.outputs = outputs;
  f.M = to_eigen(s.M);
  f.C = to_eigen(s.C);
  f.K = to_eigen(s.K);
  const Eigen::MatrixXd By = to_eigen(s.B_road), Bydot = to_eigen(s.B_road_rate), BF = to_eigen(s.B_load);
  if (inputs.empty()) throw usage_error(where_inputs, "no input named");
  if (outputs.empty()) throw usage_error(where_outputs, "no output named");
  for (size_t k = 0; k < inputs.size(); ++k) {
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    if (std::count(inputs.begin(), inputs.end(), inputs[k]) > 1)
      throw usage_error(where_inputs, fmt::format("input '{}' named twice", inputs[k]));
    if (long r = index_of(s.road_inputs, inputs[k]); r >= 0) {
      f.B0.col(c) = By.col(r);
      f.B1.col(c) = Bydot.col(r);
    } else if (long l = index_of(s.load_inputs, inputs[k]); l >= 0) {
      f.B0.col(c) = BF.col(l);
    } else if (long q = index_of(s.coordinates, inputs[k]); q >= 0) {
      f.B0(q, c) = 1;  // a unit generalized force on the coordinate (its equation's right-hand side)
    } else {
      throw ModelError({where_inputs, 0, 0},
                       fmt::format("'{}' is neither a road input, a load nor a dynamic coordinate of model '{}' (road: {}; loads: {})", inputs[k], d.model->name,
                                   s.road_inputs.empty() ? "none" : fmt::format("{}", fmt::join(s.road_inputs, ", ")),
                                   s.load_inputs.empty() ? "none" : fmt::format("{}", fmt::join(s.load_inputs, ", "))),
                       exit_usage);
    }
  }
  std::optional<SolvedInteractions> forces;
  Eigen::MatrixXd Z;
  for (size_t k = 0; k < outputs.size(); ++k) {
    const Eigen::Index row = static_cast<Eigen::Index>(k);
    std::string name = outputs[k];
    int primes = 0;
    while (!name.empty() && name.back() == '\'') name.pop_back(), ++primes;
    if (long c = index_of(s.coordinates, name); c >= 0 && primes <= 2) {
      (primes == 0 ? f.Ox : primes == 1 ? f.Ov : f.Oa)(row, c) = 1;
      continue;
    }
    if (primes > 0)
      throw usage_error(where_outputs, fmt::format("output '{}': '{}' is not a dynamic coordinate of model '{}' (' and '' mark a coordinate's velocity and "
                                   "acceleration)", outputs[k], name, d.model->name));
    if (long r = index_of(s.road_inputs, name); r >= 0) {
      if (long in = index_of(inputs, name); in >= 0) f.D0(row, in) = 1;
      continue;
    }
    if (index_of(s.condensed, name) >= 0)
      throw ModelError({where_outputs, 0, 0}, fmt::format("output '{}' is a massless coordinate (condensed): not an output yet", name),
                       exit_unsupported);
    const auto& inter = d.symbols->interactions();
    bool is_force = std::any_of(inter.begin(), inter.end(), [&](const auto& i) { return i.name == name; });
    if (!is_force)
      throw usage_error(where_outputs, fmt::format("output '{}' is neither a coordinate (x, x' or x''), a road input nor an interaction force of model '{}'",
                                   outputs[k], d.model->name));
    if (!d.newton.full_system)
      throw unsupported({where_outputs, 0, 0}, fmt::format("output '{}': interaction forces of a model with massless coordinates or bonds", name));
    for (const auto& in : inputs)
      if (index_of(s.coordinates, in) >= 0)
        throw unsupported({where_outputs, 0, 0},
                          fmt::format("output '{}' with the generalized force on '{}' as input (the interaction forces are solved for the "
                                      "model's own inputs)", name, in));
    if (!forces) {
      forces = solve_interactions(*d.symbols, d.newton.interactions, d.symbols->parameter_values());
      Z = to_eigen(forces->Z);
    }
    long zi = index_of(forces->unknowns, name);
    if (zi < 0 || zi >= static_cast<long>(forces->n_interactions)) internal_bug("interaction '" + name + "' not among the unknowns");
    // The row over w = [q; q'; y; y'; F] (SolvedSystem's columns).
    f.Ox.row(row) = Z.row(zi).segment(0, n);
    f.Ov.row(row) = Z.row(zi).segment(n, n);
    for (size_t in = 0; in < inputs.size(); ++in) {
      const Eigen::Index c = static_cast<Eigen::Index>(in);
      if (long r = index_of(s.road_inputs, inputs[in]); r >= 0) {
        f.D0(row, c) = Z(zi, 2 * n + r);
        f.D1(row, c) = Z(zi, 2 * n + ny + r);
      } else if (long l = index_of(s.load_inputs, inputs[in]); l >= 0) {
        f.D0(row, c) = Z(zi, 2 * n + 2 * ny + l);
      }
    }
  }
  return f;
}

std::vector<double> natural_frequencies_hz(const Derivation& d) {
  rt::ModalResult m = rt::modal_analysis(to_eigen(d.solved.M), to_eigen(d.solved.C), to_eigen(d.solved.K));
  std::vector<double> out;
  for (const auto& u : m.undamped)
    if (!u.zero_mode) out.push_back(u.frequency_hz);
  return out;
}

void require_spectra_fit(size_t frequencies, size_t rows, size_t cols) {
  const double values = static_cast<double>(frequencies) * static_cast<double>(rows) * static_cast<double>(cols);
  if (values > max_spectrum_values)
    throw usage_error("--points", fmt::format("{} frequencies x {} x {} responses are {:g} complex values; at most {:g} (fewer points, "
                                              "outputs or inputs)", frequencies, rows, cols, values, max_spectrum_values));
}

std::vector<double> checked_grid(double from, double to, int points, bool log) {
  if (!(from > 0) || !std::isfinite(from))
    throw usage_error("--from", fmt::format("the band must start above 0 Hz, got {}", from));
  if (!(to > 0) || !std::isfinite(to)) throw usage_error("--to", fmt::format("the band must end above 0 Hz, got {}", to));
  if (points < 2) throw usage_error("--points", fmt::format("a band needs at least 2 frequencies, got {}", points));
  if (points > max_frequency_points)
    throw usage_error("--points", fmt::format("{} frequencies; a band may have at most {}", points, max_frequency_points));
  if (!(to > from)) throw usage_error("--to", fmt::format("empty band: --from {} Hz is not below --to {} Hz", from, to));
  return rt::frequency_grid(from, to, points, log);
}

FrfRun run_frf(const FrfRequest& req, std::ostream& err) {
  std::vector<double> grid = checked_grid(req.from, req.to, req.points, req.log);
  FrfRun run{load_model(req.model_path), {}};
  const Model& base = run.model;
  const auto cases = parameter_cases(req.scenario_path, base, req.overrides);
  if (req.skip_check) err << "eomc: warning: --skip-check: the two routes were not compared\n";
  std::vector<FrfCase>& out = run.cases;
  for (const auto& [name, overrides] : cases) {
    Derivation d = derive_model(base, overrides);
    require_linear_system(d);
    if (!req.skip_check) require_identical_routes(d, 2);
    FrfCase c;
    c.name = name;
    c.coordinates = d.solved.n();
    c.model = frequency_model(d, req.inputs, req.outputs);
    require_spectra_fit(grid.size(), c.model.outputs.size(), c.model.inputs.size());
    c.natural_hz = natural_frequencies_hz(d);
    c.points = rt::frequency_response(c.model, grid);
    for (const auto& pt : c.points)
      if (pt.singular) {
        auto near = std::min_element(c.natural_hz.begin(), c.natural_hz.end(),
                                     [&](double a, double b) { return std::fabs(a - pt.frequency_hz) < std::fabs(b - pt.frequency_hz); });
        err << fmt::format("eomc frf: warning: {} Hz: the dynamic stiffness K - w^2 M + j w C is singular (reciprocal condition {:.1e}){}; "
                           "the point is left out of the files\n",
                           pt.frequency_hz, pt.rcond,
                           near == c.natural_hz.end() ? std::string() : fmt::format(", an undamped natural frequency is {} Hz", *near));
      }
    out.push_back(std::move(c));
  }
  return run;
}

}  // namespace eomc
