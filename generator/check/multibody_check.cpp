// Entry-by-entry comparison of the two large-motion routes.
#include "check/multibody_check.hpp"

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "check/route_check.hpp"
#include "derive/linear_form.hpp"
#include "model/model_error.hpp"

namespace eomc {

namespace {

// A random point: exact rationals for everything the routes' expressions depend on.
struct RandomPoint {
  GiNaC::exmap values;
};

RandomPoint random_point(const SymbolTable& sy, const TrigForms& trig, int index) {
  RandomPoint p;
  p.values = random_parameter_point(sy, index);
  std::mt19937 rng(20261223u + 104729u * static_cast<unsigned>(index));
  std::uniform_int_distribution<int> k(-(1 << 20), 1 << 20);
  auto rational = [&]() { return GiNaC::numeric(k(rng), 1 << 19); };  // in [-2, 2], denominators 2^19
  for (size_t i = 0; i < sy.n_coordinates(); ++i) {
    if (trig.is_angle()[i]) {
      GiNaC::numeric t = rational();
      p.values[trig.s(i)] = 2 * t / (1 + t * t);
      p.values[trig.c(i)] = (1 - t * t) / (1 + t * t);
    }
    p.values[sy.x(i)] = rational();
    p.values[sy.v(i)] = rational();
    p.values[sy.a(i)] = rational();
  }
  for (const auto& f : sy.loads()) p.values[f] = rational();
  return p;
}

// Exact value (level 2) or 40-digit float (level 3) of e at a point.
GiNaC::ex value_at(const TrigForms& trig, const GiNaC::ex& e, const RandomPoint& p) {
  return trig.to_sc(e).subs(p.values, GiNaC::subs_options::no_pattern);
}

bool exactly_rational(const GiNaC::ex& v) { return GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational(); }

}  // namespace

MultibodyCheckReport check_multibody_routes(const SymbolTable& sy, const TrigForms& trig, const MultibodySystem& a,
                                            const MultibodySystem& b, int points, size_t max_terms) {
  MultibodyCheckReport rep;
  rep.points = static_cast<size_t>(points);
  std::vector<RandomPoint> at;
  for (int i = 0; i < points; ++i) at.push_back(random_point(sy, trig, i));
  const auto names = sy.coordinate_names();

  auto compare = [&](const std::string& part, const std::string& row, const std::string& col, const GiNaC::ex& x, const GiNaC::ex& y,
                     const SourceLoc& loc) {
    ++rep.entries;
    GiNaC::ex canonical;
    if (trig.canonical(x - y, canonical, max_terms)) {
      if (canonical.is_zero() || canonical.normal().is_zero()) {
        ++rep.proved_at[1];
        return;
      }
      // Not zero as a polynomial: identical only through a derived parameter's definition.
      if (!trig.canonical(sy.without_derived(x - y), canonical, max_terms) || !(canonical.is_zero() || canonical.normal().is_zero())) {
        rep.differences.push_back({part, row, col, x, y, loc});
        return;
      }
      ++rep.proved_at[1];
      return;
    }
    bool radicals = false;
    for (const RandomPoint& p : at) {
      GiNaC::ex vx = value_at(trig, x, p), vy = value_at(trig, y, p);
      if (exactly_rational(vx) && exactly_rational(vy)) {
        if (!(vx - vy).is_zero()) {
          rep.differences.push_back({part, row, col, x, y, loc});
          return;
        }
        continue;
      }
      radicals = true;
      GiNaC::Digits = 40;
      GiNaC::ex fx = vx.evalf(), fy = vy.evalf();
      GiNaC::Digits = 17;
      if (!GiNaC::is_a<GiNaC::numeric>(fx) || !GiNaC::is_a<GiNaC::numeric>(fy))
        internal_bug("a route's entry did not evaluate at a random point: " + part);
      GiNaC::numeric nx = GiNaC::ex_to<GiNaC::numeric>(fx), ny = GiNaC::ex_to<GiNaC::numeric>(fy);
      GiNaC::numeric scale = GiNaC::abs(nx) > GiNaC::abs(ny) ? GiNaC::abs(nx) : GiNaC::abs(ny);
      if (scale < GiNaC::numeric(1, 1000000)) scale = GiNaC::numeric(1, 1000000);
      if (GiNaC::abs(nx - ny) > scale * GiNaC::numeric("1e-30")) {
        rep.differences.push_back({part, row, col, x, y, loc});
        return;
      }
    }
    ++rep.proved_at[radicals ? 3 : 2];
  };

  const unsigned n = static_cast<unsigned>(sy.n_coordinates());
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) compare("M", names[i], names[j], a.M(i, j), b.M(i, j), {});
  for (unsigned i = 0; i < n; ++i) compare("velocity terms", names[i], "", a.velocity(i, 0), b.velocity(i, 0), {});
  for (unsigned i = 0; i < n; ++i) compare("gravity", names[i], "", a.gravity(i, 0), b.gravity(i, 0), {});
  if (a.elements.size() != b.elements.size() || a.loads.size() != b.loads.size()) internal_bug("the routes list different elements or loads");
  for (size_t e = 0; e < a.elements.size(); ++e)
    for (unsigned i = 0; i < n; ++i)
      compare(fmt::format("element '{}'", a.elements[e].name), names[i], "", a.elements[e].column(i, 0), b.elements[e].column(i, 0), a.elements[e].loc);
  for (size_t l = 0; l < a.loads.size(); ++l)
    for (unsigned i = 0; i < n; ++i)
      compare(fmt::format("load '{}'", a.loads[l].name), names[i], "", a.loads[l].column(i, 0), b.loads[l].column(i, 0), a.loads[l].loc);

  // The solved accelerations at random states (doubles, the model's parameter values): what a
  // run integrates, with every element given the same tension at both routes (its column's norm).
  const GiNaC::exmap values = sy.parameter_values();
  for (int p = 0; p < points; ++p) {
    GiNaC::exmap state;  // in floats: this comparison is in double, and exact rationals grow
    for (auto [k, v] : values) state[k] = v.evalf();
    for (auto [k, v] : at[static_cast<size_t>(p)].values)
      if (!values.count(k)) state[k] = v.evalf();
    auto solve = [&](const MultibodySystem& s) {
      Eigen::MatrixXd M(n, n);
      Eigen::VectorXd f(n);
      auto num = [&](const GiNaC::ex& e) {
        GiNaC::ex v = trig.to_sc(e).subs(state, GiNaC::subs_options::no_pattern).evalf();
        return GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : NAN;
      };
      for (unsigned i = 0; i < n; ++i) {
        for (unsigned j = 0; j < n; ++j) M(i, j) = num(s.M(i, j));
        GiNaC::ex fi = s.velocity(i, 0) + s.gravity(i, 0);
        for (const auto& e : s.elements) fi -= e.column(i, 0);  // tension L per unit length: -T dL/dq with T = L
        for (const auto& l : s.loads) fi += l.column(i, 0);
        f(i) = num(fi);
      }
      return Eigen::VectorXd(M.fullPivLu().solve(f));  // not LDL^T: a wrong route's M may be unsymmetric
    };
    Eigen::VectorXd qa = solve(a), qb = solve(b);
    double scale = std::max(qa.cwiseAbs().maxCoeff(), 1e-300);
    double d = (qa - qb).cwiseAbs().maxCoeff() / scale;
    if (!std::isfinite(d)) d = INFINITY;
    rep.max_acceleration_difference = std::max(rep.max_acceleration_difference, d);
    ++rep.states;
  }
  return rep;
}

std::string format_multibody_report(const Model& model, const MultibodyCheckReport& r) {
  std::string out;
  if (r.identical()) {
    out += fmt::format("{}: the Lagrange and Newton-Euler routes are identical: {} entries of M(q) and f (velocity terms, gravity, "
                       "elements, loads)\n", model.name, r.entries);
  } else {
    out += fmt::format("{}: the routes DIFFER in {} of {} entries:\n", model.name, r.differences.size(), r.entries);
    for (const auto& d : r.differences) {
      out += fmt::format("  {} row {}{}{}:\n    Lagrange:     {}\n    Newton-Euler: {}\n", d.part, d.row, d.column.empty() ? "" : ", column ", d.column,
                         to_text(d.lagrange), to_text(d.newton));
      if (!d.loc.file.empty()) out += fmt::format("    {}:{}:{}: {}\n", d.loc.file, d.loc.line, d.loc.column, d.part);
    }
  }
  out += fmt::format("  level 1 (identical canonical forms in s, c with s^2 + c^2 = 1): {} entries\n", r.proved_at[1]);
  out += fmt::format("  level 2 (exact at {} random rational points, angles on the unit circle): {} entries\n", r.points, r.proved_at[2]);
  if (r.proved_at[3]) out += fmt::format("  level 3 (radicals: agreement to 1e-30 in 40-digit floats, not identity): {} entries\n", r.proved_at[3]);
  out += fmt::format("  solved accelerations at {} random states agree to {:.1e} (relative)\n", r.states, r.max_acceleration_difference);
  return out;
}

}  // namespace eomc
