// Exact comparison of the two routes, with a report that points at the model items behind a
// difference.
#include "check/route_check.hpp"

#include <map>
#include <random>
#include <set>

#include <fmt/format.h>

#include "derive/linear_form.hpp"
#include "derive/solve.hpp"
#include "model/model_error.hpp"

namespace eomc {

namespace {

using GiNaC::ex;

struct MatrixRef {
  const char* name;
  const GiNaC::matrix LinearSystem::*m;
  bool input_columns_road;  // columns are road inputs
  bool input_columns_load;
};

const MatrixRef kMatrices[] = {
    {"M", &LinearSystem::M, false, false},        {"C", &LinearSystem::C, false, false},
    {"K", &LinearSystem::K, false, false},        {"B_y", &LinearSystem::B_road, true, false},
    {"B_ydot", &LinearSystem::B_road_rate, true, false}, {"B_F", &LinearSystem::B_load, false, true},
};

// Equal as rational functions of the parameters, derived parameters by their definitions.
bool same(const SymbolTable& s, const ex& a, const ex& b) {
  if (a.is_equal(b)) return true;  // most entries of a large model: both zero
  ex d = a - b;
  return d.is_zero() || d.normal().is_zero() || s.without_derived(d).normal().is_zero();
}

std::string column_name(const LinearSystem& s, const MatrixRef& m, unsigned j) {
  if (m.input_columns_road) return s.road_inputs[j] + (std::string(m.name) == "B_ydot" ? "_dot" : "");
  if (m.input_columns_load) return s.load_inputs[j];
  return s.coordinates[j];
}

const char* axis_letter(int i) { return i == 0 ? "X" : i == 1 ? "Y" : "Z"; }

// Explicit deflections compared with the motion of the points they name.
std::map<std::string, std::vector<std::string>> geometry_mismatches(const SymbolTable& sym, const Kinematics& kin) {
  std::map<std::string, std::vector<std::string>> out;
  const Model& m = sym.model();
  const unsigned motion = scope_parameters | scope_coordinates;
  for (const Element& e : m.elements) {
    if (auto s = std::get_if<Spring>(&e.kind)) {
      if (!s->deflection || !s->has_ends) continue;
      Vec3 d = axis_vector(s->direction);
      ex geo = dot(kin.displacement(s->ends[1]), d) - dot(kin.displacement(s->ends[0]), d);
      ex diff = sym.without_derived(sym.parse(*s->deflection, motion, "deflection") - geo).expand();
      if (!diff.is_zero())
        out[e.name].push_back(fmt::format(
            "element '{}' (line {}): its deflection '{}' differs from the motion of its points {} -> {} by {}", e.name,
            s->deflection->loc.line, s->deflection->text, s->ends[0].str(), s->ends[1].str(), to_text(diff)));
    } else if (auto b = std::get_if<Beam>(&e.kind)) {
      const Kinematics::RelativeMotion geo =
          kin.section_tip_motion(b->root, b->tip, b->axis, sym.parse(b->length, scope_parameters, "length"));
      for (int i = 0; i < 3; ++i) {
        if (b->tip_displacement) {
          const ExprText& t = (*b->tip_displacement)[i];
          ex diff = sym.without_derived(sym.parse(t, motion, "tip displacement") - geo.displacement[i]).expand();
          if (!diff.is_zero())
            out[e.name].push_back(fmt::format("element '{}' (line {}): its tip displacement along {} '{}' differs from the motion of "
                                              "{} relative to {} extended by its length by {}",
                                              e.name, t.loc.line, axis_letter(i), t.text, b->tip.str(), b->root.str(), to_text(diff)));
        }
        if (b->tip_rotation) {
          const ExprText& t = (*b->tip_rotation)[i];
          ex diff = sym.without_derived(sym.parse(t, motion, "tip rotation") - geo.rotation[i]).expand();
          if (!diff.is_zero())
            out[e.name].push_back(fmt::format("element '{}' (line {}): its tip rotation about {} '{}' differs from the rotation of "
                                              "body '{}' relative to body '{}' by {}",
                                              e.name, t.loc.line, axis_letter(i), t.text, b->tip.body, b->root.body, to_text(diff)));
        }
      }
    } else if (auto t = std::get_if<Torsion>(&e.kind)) {
      if (!t->twist || !t->bodies) continue;
      Vec3 axis = axis_vector(*t->axis);
      ex geo = dot(kin.rotation((*t->bodies)[1]), axis) - dot(kin.rotation((*t->bodies)[0]), axis);
      ex diff = sym.without_derived(sym.parse(*t->twist, motion, "twist") - geo).expand();
      if (!diff.is_zero())
        out[e.name].push_back(fmt::format("element '{}' (line {}): its twist '{}' differs from the relative rotation of its bodies by {}",
                                          e.name, t->twist->loc.line, t->twist->text, to_text(diff)));
    }
  }
  for (const Load& l : m.loads) {
    if (!l.displacement) continue;
    Vec3 u = kin.displacement(l.point);
    for (int i = 0; i < 3; ++i) {
      const ExprText& t = (*l.displacement)[i];
      ex diff = sym.without_derived(sym.parse(t, motion, "load displacement") - u[i]).expand();
      if (!diff.is_zero())
        out[l.name].push_back(fmt::format("load '{}' (line {}): its displacement along {} '{}' differs from the motion of point {} by {}",
                                          l.name, t.loc.line, axis_letter(i), t.text, l.point.str(), to_text(diff)));
    }
  }
  return out;
}

}  // namespace

GiNaC::exmap random_parameter_point(const SymbolTable& symbols, int index) {
  std::mt19937 rng(20261212u + 7919u * static_cast<unsigned>(index));
  std::uniform_int_distribution<int> k(-16, 16);
  std::map<std::string, GiNaC::numeric> overrides;
  GiNaC::exmap defaults = symbols.parameter_values();
  for (const auto& p : symbols.model().parameters) {
    GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(defaults.at(symbols.named(p.name)));
    int r = k(rng);
    overrides[p.name] = v.is_zero() ? GiNaC::numeric(r, 64) : v * GiNaC::numeric(64 + r, 64);
  }
  return symbols.parameter_values(overrides);
}

CheckReport check_routes(const SymbolTable& symbols, const Kinematics& kin, const Energies& energies,
                         const LinearSystem& lagrange, const NewtonEulerResult& newton, int points) {
  CheckReport rep;
  rep.coordinates = symbols.n_coordinates();
  rep.interactions = newton.interactions.n_interactions;
  rep.working_reactions = newton.working_reactions;
  auto geometry = geometry_mismatches(symbols, kin);
  for (const auto& [name, lines] : geometry)
    for (const auto& l : lines) rep.geometry.push_back(l);

  // Per-part Lagrange systems, computed only when an entry differs.
  std::optional<std::vector<std::pair<std::string, LinearSystem>>> lagrange_parts;
  auto parts_of_lagrange = [&]() -> const std::vector<std::pair<std::string, LinearSystem>>& {
    if (!lagrange_parts) {
      lagrange_parts.emplace();
      for (const auto& p : energies.parts)
        lagrange_parts->push_back({p.kind + " '" + p.name + "'", lagrange_equations(symbols, p.T, p.V, p.F, p.Q)});
    }
    return *lagrange_parts;
  };
  std::optional<std::vector<LinearSystem>> newton_parts;
  auto parts_of_newton = [&]() -> const std::vector<LinearSystem>& {
    if (!newton_parts) {
      newton_parts.emplace();
      for (const auto& p : newton.parts) newton_parts->push_back(p.contribution());
    }
    return *newton_parts;
  };

  for (const MatrixRef& mr : kMatrices) {
    const GiNaC::matrix& L = lagrange.*(mr.m);
    const GiNaC::matrix& N = newton.system.*(mr.m);
    ++rep.matrices_compared;
    for (unsigned i = 0; i < L.rows(); ++i)
      for (unsigned j = 0; j < L.cols(); ++j) {
        ++rep.entries_compared;
        if (same(symbols, L(i, j), N(i, j))) continue;
        EntryDifference d{mr.name, lagrange.coordinates[i], column_name(lagrange, mr, j), L(i, j), N(i, j), {}};
        std::map<std::string, std::pair<ex, ex>> by_part;
        for (const auto& [name, sys] : parts_of_lagrange()) by_part[name].first = (sys.*(mr.m))(i, j);
        for (size_t k = 0; k < newton.parts.size(); ++k)
          by_part[newton.parts[k].kind + " '" + newton.parts[k].name + "'"].second = (parts_of_newton()[k].*(mr.m))(i, j);
        for (const auto& [name, lv] : by_part) {
          if (same(symbols, lv.first, lv.second)) continue;
          std::string culprit = fmt::format("{}: Lagrange {}, Newton-Euler {}", name, to_text(lv.first.normal()), to_text(lv.second.normal()));
          std::string bare = name.substr(name.find('\'') + 1);
          bare.pop_back();
          if (geometry.count(bare))
            for (const auto& g : geometry.at(bare)) culprit += "\n        " + g;
          d.culprits.push_back(culprit);
        }
        rep.differences.push_back(std::move(d));
      }
  }

  // The model items behind the differences, and the body they share if there is one.
  {
    const Model& m = symbols.model();
    std::set<std::string> items;
    std::map<std::string, int> body_count;
    int n_items = 0;
    // The points (and so the bodies) an element or load attaches to.
    auto points_of = [&](const std::string& name) {
      std::set<std::string> p;
      for (const Element& e : m.elements) {
        if (e.name != name) continue;
        if (auto s = std::get_if<Spring>(&e.kind)) for (const auto& q : s->ends) p.insert(q.str());
        if (auto be = std::get_if<Beam>(&e.kind)) p.insert(be->root.str()), p.insert(be->tip.str());
        if (auto t = std::get_if<Torsion>(&e.kind); t && t->bodies) p.insert((*t->bodies)[0] + "."), p.insert((*t->bodies)[1] + ".");
      }
      for (const Load& l : m.loads)
        if (l.name == name) p.insert(l.point.str());
      p.erase("ground");
      return p;
    };
    std::map<std::string, int> point_count;
    for (const auto& [name, lines] : geometry) {
      for (const auto& l : lines) items.insert(l);
      ++n_items;
      std::set<std::string> bodies;
      for (const auto& p : points_of(name)) {
        ++point_count[p];
        bodies.insert(p.substr(0, p.find('.')));
      }
      for (const auto& b : bodies) ++body_count[b];
    }
    for (const auto& w : rep.working_reactions) {
      std::string item = fmt::format("'{}' (line {}): the body motions violate it in {} by {}", w.owner, w.loc.line, w.direction,
                                     to_text(w.relative_motion));
      if (!items.insert(item).second) continue;
      ++n_items;
      for (const Connection& c : m.connections)
        if (c.name == w.owner) {
          std::set<std::string> b{c.points[0].body, c.points[1].body};
          for (const auto& x : b) ++body_count[x];
        }
    }
    for (const auto& i : items) rep.culprits.push_back(i);
    bool hinted = false;
    if (rep.working_reactions.empty())
      for (const auto& [p, count] : point_count)
        if (count == n_items && n_items > 0 && p.back() != '.') {
          rep.culprits.push_back(fmt::format("every item above uses point '{}': check its position", p));
          hinted = true;
        }
    if (!hinted)
      for (const auto& [b, count] : body_count)
        if (count == n_items && n_items > 1) {
          const Body* body = m.find_body(b);
          rep.culprits.push_back(fmt::format("every item above involves body '{}': check its translation and rotation (line {})", b,
                                             body ? body->loc.line : 0));
        }
  }

  // G at random rational points: M^-1 [...] against Gauss-Jordan of the interaction system.
  rep.full_system = newton.full_system;
  for (int p = 0; p < points; ++p) {
    GiNaC::exmap values = random_parameter_point(symbols, p);
    SolvedSystem gl = solve_accelerations(lagrange, symbols.model(), values);
    // The whole interaction system by Gauss-Jordan where it exists; else the projected system.
    const GiNaC::matrix gn = newton.full_system ? solve_interaction_accelerations(symbols, newton.interactions, values)
                                                : solve_accelerations(newton.system, symbols.model(), values).G;
    ++rep.points;
    for (unsigned i = 0; i < gl.G.rows(); ++i)
      for (unsigned j = 0; j < gl.G.cols(); ++j) {
        ++rep.g_entries_compared;
        if (!gl.G(i, j).is_equal(gn(i, j)) && !(gl.G(i, j) - gn(i, j)).is_zero() && rep.g_mismatches.size() < 20)
          rep.g_mismatches.push_back(fmt::format("point {}: G({}'', column {}): Lagrange {}, Newton-Euler {}", p + 1,
                                                 gl.coordinates[i], j + 1, to_double(gl.G(i, j)), to_double(gn(i, j))));
      }
  }
  return rep;
}

std::string format_check_report(const Model& model, const CheckReport& r) {
  std::string out = fmt::format("eomc check {}: {} coordinates, {} interaction forces and moments\n", model.file, r.coordinates, r.interactions);
  out += fmt::format("  symbolic: {} entries of M, C, K, B_y, B_ydot, B_F compared as rational functions of the parameters\n", r.entries_compared);
  out += fmt::format("  numeric:  G compared exactly at {} random rational parameter points ({} entries){}\n", r.points, r.g_entries_compared,
                     r.full_system ? "" : "; the Newton-Euler G is the projected system's (massless coordinates, springs without points or bonds: no interaction-force system)");
  if (r.identical()) {
    out += "  result:   identical: the Lagrange and Newton-Euler routes give the same equations of motion\n";
    if (!r.geometry.empty()) internal_bug("geometry mismatch without a difference");
    return out;
  }
  out += fmt::format("  result:   the routes DIFFER ({} matrix entries, {} working reactions, {} G entries)\n", r.differences.size(),
                     r.working_reactions.size(), r.g_mismatches.size());
  if (!r.culprits.empty()) {
    out += "  culprits:\n";
    for (const auto& c : r.culprits) out += "    " + c + "\n";
  }
  for (const auto& w : r.working_reactions)
    out += fmt::format("\n{}:{}: '{}' constrains {} but the body motions let it move by {}: its reaction would do work\n", model.file,
                       w.loc.line, w.owner, w.direction, to_text(w.relative_motion));
  for (const auto& d : r.differences) {
    out += fmt::format("\n{}({}, {}): equation of {}, term in {}\n", d.matrix, d.row, d.column, d.row, d.column);
    out += fmt::format("    Lagrange:     {}\n    Newton-Euler: {}\n    difference:   {}\n", to_text(d.lagrange.normal()),
                       to_text(d.newton.normal()), to_text((d.lagrange - d.newton).normal()));
    for (const auto& c : d.culprits) out += "    from " + c + "\n";
  }
  if (!r.g_mismatches.empty()) {
    out += "\nsolved accelerations at random points:\n";
    for (const auto& g : r.g_mismatches) out += "    " + g + "\n";
  }
  return out;
}

}  // namespace eomc
