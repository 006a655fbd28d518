// Sweeps of the modal analysis: one derivation per topology, every point evaluated exactly.
#include "analysis/sweep.hpp"

#include <algorithm>
#include <climits>
#include <optional>
#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "analysis/modes.hpp"
#include "analysis/ranks.hpp"
#include "analysis/topology_cache.hpp"
#include "derive/pipeline.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"

namespace eomc {

GiNaC::numeric SweepAxis::value(int k) const {
  if (points == 1) return from;
  return from + (to - from) * GiNaC::numeric(k) / GiNaC::numeric(points - 1);
}

SweepAxis parse_sweep_axis(const std::string& text) {
  auto bad = [&](const std::string& why) {
    return usage_error("--sweep", fmt::format("expected NAME=FROM:TO:N, got '{}' ({})", text, why));
  };
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw bad("no NAME=");
  SweepAxis a;
  a.name = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  auto c1 = rest.find(':'), c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
  if (c2 == std::string::npos || rest.find(':', c2 + 1) != std::string::npos) throw bad("three fields separated by ':'");
  auto number = [&](const std::string& s, const char* what) {
    if (s.empty() || s.find_first_not_of("0123456789.eE+-") != std::string::npos) throw bad(fmt::format("{} is not a number", what));
    try {
      return exact_rational(s);
    } catch (...) {
      throw bad(fmt::format("{} is not a number", what));
    }
  };
  a.from = number(rest.substr(0, c1), "FROM");
  a.to = number(rest.substr(c1 + 1, c2 - c1 - 1), "TO");
  std::string n = rest.substr(c2 + 1);
  if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos || n.size() > 6) throw bad("N is not a whole number");
  a.points = std::stoi(n);
  if (a.points < 1) throw bad("N must be at least 1");
  if (a.points == 1 && a.from != a.to) throw bad("one point needs FROM = TO");
  return a;
}

namespace {

std::string describe(const std::vector<SweepAxis>& axes, int k) {
  std::string s;
  for (const auto& a : axes) s += fmt::format("{}{}={:g}", s.empty() ? "" : " ", a.name, a.value(k).to_double());
  return s;
}

}  // namespace

SweepResult run_sweep(const SweepRequest& req, std::ostream& err) {
  if (req.axes.empty()) throw usage_error("--sweep", "no parameter to sweep");
  if (req.modes < 1) throw usage_error("--sweep-modes", "at least one frequency per point");
  const int n = req.axes.front().points;
  SweepResult result;
  result.model = load_model(req.model_path);
  const Model& base = result.model;
  for (const auto& a : req.axes) {
    if (a.points != n)
      throw usage_error("--sweep", fmt::format("swept parameters advance together: '{}' has {} points, '{}' has {}", a.name, a.points,
                                               req.axes.front().name, n));
    bool plain = std::any_of(base.parameters.begin(), base.parameters.end(), [&](const Parameter& p) { return p.name == a.name; });
    if (!plain) throw usage_error("--sweep", fmt::format("cannot sweep '{}': it is not a parameter with a value in {}", a.name, base.file));
  }
  if (req.skip_check) err << "eomc: warning: --skip-check: the two routes were not compared\n";

  const Ranks& ranks = Ranks::world();
  result.points.resize(static_cast<size_t>(n));
  TopologyCache cache(base, !req.skip_check);
  std::optional<ModelError> failure;
  int failed_at = INT_MAX;
  for (int k = 0; k < n && !failure; ++k) {
    if (!ranks.mine(k)) continue;
    auto start = std::chrono::steady_clock::now();
    std::map<std::string, GiNaC::numeric> overrides = req.overrides;
    SweepPoint& pt = result.points[static_cast<size_t>(k)];
    bool ep_derived = false;
    for (const auto& a : req.axes) overrides[a.name] = a.value(k);
    try {
      // Derived and checked once per topology (its `when` conditions), evaluated exactly here.
      EvaluatedPoint ep = cache.evaluate(overrides);
      ep_derived = ep.derived_here;
      ModesReport r = analyse_modes(*ep.derivation, ep.solved, ep.values, req.zero_tolerance);
      for (const auto& m : r.modes.undamped)
        if (!m.zero_mode && m.frequency_hz >= req.min_hz && static_cast<int>(pt.frequencies.size()) < req.modes)
          pt.frequencies.push_back(m.frequency_hz);
    } catch (const ModelError& e) {
      failure.emplace(e.where(), fmt::format("at sweep point {}/{} ({}): {}", k + 1, n, describe(req.axes, k), e.what()), e.exit_code());
      failed_at = k;
      break;
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.seconds += seconds;
    err << fmt::format("[{}/{}] {} ({:.2f} s{})\n", k + 1, n, describe(req.axes, k), seconds,
                       ep_derived ? ", topology derived" : "") << std::flush;
  }
  // The lowest failing point over all ranks stops the sweep: its owner reports it, the other
  // ranks exit with its code.
  const int lowest = ranks.lowest(failed_at);
  if (lowest != INT_MAX) {
    const int owner = lowest % ranks.size();
    const int code = ranks.broadcast(failure && failed_at == lowest ? failure->exit_code() : 0, owner);
    if (failure && failed_at == lowest) throw *failure;
    throw ExitQuietly{code};
  }
  // Rank 0 gathers the frequencies ([count, f1..fK] per point) in point order.
  std::vector<std::vector<double>> rows(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(req.modes) + 1, 0.0));
  for (int k = 0; k < n; ++k) {
    if (!ranks.mine(k)) continue;
    const auto& f = result.points[static_cast<size_t>(k)].frequencies;
    rows[static_cast<size_t>(k)][0] = static_cast<double>(f.size());
    std::copy(f.begin(), f.end(), rows[static_cast<size_t>(k)].begin() + 1);
  }
  ranks.gather_rows(rows);
  result.topologies = cache.topologies();
  if (!ranks.root()) return result;
  for (int k = 0; k < n; ++k) {
    SweepPoint& pt = result.points[static_cast<size_t>(k)];
    for (const auto& a : req.axes) pt.values.push_back(a.value(k).to_double());
    const auto& row = rows[static_cast<size_t>(k)];
    pt.frequencies.assign(row.begin() + 1, row.begin() + 1 + static_cast<long>(row[0]));
  }
  return result;
}

}  // namespace eomc
