// The scene of eomc view: bodies, elements and kinematics of a derivation as numbers, with modes and runs.
#include "view/view_scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "analysis/scenario.hpp"
#include "derive/solve.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"

namespace eomc {

namespace {

constexpr unsigned scope_all = scope_parameters | scope_coordinates | scope_road_inputs | scope_load_inputs;

double number(const GiNaC::ex& e, const GiNaC::exmap& values) {
  GiNaC::ex v = e.subs(values).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) internal_bug("view: a body's geometry did not evaluate to a number");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

Eigen::Vector3d vector_of(const Vec3& v, const GiNaC::exmap& values) {
  return {number(v[0], values), number(v[1], values), number(v[2], values)};
}

// Size from mass and inertia: the uniform ellipsoid (I_x = m (b^2 + c^2) / 5) or box
// (I_x = m (b^2 + c^2) / 3 in half edges) with these moments; an axis that comes out flat or
// imaginary gets a fifth of the largest, a body without inertia a sphere of its mass at the
// density of the heaviest body (set by the caller, which knows them all).
Eigen::Vector3d size_from_inertia(double m, const Eigen::Vector3d& I, bool box) {
  if (!(m > 0)) return Eigen::Vector3d::Zero();
  const double k = box ? 3.0 : 5.0;
  Eigen::Vector3d s;
  for (int i = 0; i < 3; ++i) {
    const double sq = k / (2 * m) * (I[(i + 1) % 3] + I[(i + 2) % 3] - I[i]);
    s[i] = sq > 0 ? std::sqrt(sq) : 0;
  }
  const double largest = s.maxCoeff();
  if (largest <= 0) return Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) s[i] = std::max(s[i], largest / 5);
  return s;
}

// The coordinates an expression of the model uses, by index.
std::vector<size_t> coordinates_in(const Derivation& d, const ExprText& e) {
  GiNaC::ex x = d.symbols->parse(e, scope_all, "a drawn element");
  std::vector<size_t> out;
  for (size_t i = 0; i < d.symbols->n_coordinates(); ++i)
    if (x.has(d.symbols->x(i))) out.push_back(i);
  return out;
}

// The body a coordinate moves most particularly: among the bodies it moves, the one whose
// motion involves the fewest coordinates (body1 for z1, not everything riding on it).
std::string body_of_coordinate(const SceneCase& c, size_t q) {
  std::string best;
  long fewest = 0;
  for (const SceneBody& b : c.bodies) {
    if (b.T.col(static_cast<Eigen::Index>(q)).norm() == 0 && b.R.col(static_cast<Eigen::Index>(q)).norm() == 0) continue;
    long used = 0;
    for (Eigen::Index j = 0; j < b.T.cols(); ++j) used += (b.T.col(j).norm() != 0 || b.R.col(j).norm() != 0);
    if (best.empty() || used < fewest) best = b.name, fewest = used;
  }
  return best;
}

// Ends of an element that names no points: the bodies its coordinates move (at G), the first
// two distinct ones; one body alone is tied to the ground (placed by lay_out).
std::array<SceneEnd, 2> ends_from_coordinates(const SceneCase& c, const std::vector<size_t>& qs) {
  std::vector<std::string> bodies;
  for (size_t q : qs) {
    std::string b = body_of_coordinate(c, q);
    if (!b.empty() && std::find(bodies.begin(), bodies.end(), b) == bodies.end()) bodies.push_back(b);
  }
  std::array<SceneEnd, 2> e;
  if (!bodies.empty()) e[1].body = bodies[0];
  if (bodies.size() > 1) e[0].body = bodies[0], e[1].body = bodies[1];
  return e;
}

SceneEnd end_at(const Derivation& d, const PointRef& p, const GiNaC::exmap& values) {
  SceneEnd e;
  if (p.is_ground()) return e;
  e.body = p.body;
  e.r = vector_of(d.kinematics->position(p), values);
  return e;
}

std::vector<std::pair<std::string, double>> dominant(const std::vector<std::string>& names, const Eigen::VectorXd& v) {
  std::vector<size_t> idx(static_cast<size_t>(v.size()));
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) {
    return std::fabs(v[static_cast<Eigen::Index>(a)]) > std::fabs(v[static_cast<Eigen::Index>(b)]);
  });
  std::vector<std::pair<std::string, double>> out;
  for (size_t k = 0; k < std::min<size_t>(3, idx.size()); ++k) out.push_back({names[idx[k]], v[static_cast<Eigen::Index>(idx[k])]});
  return out;
}

// Evenly spaced indices of [0, n), at most `most`, the first and the last included.
std::vector<size_t> thinned(size_t n, size_t most) {
  std::vector<size_t> out;
  if (n == 0) return out;
  if (n <= most || most < 2) {
    for (size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (size_t k = 0; k < most; ++k) out.push_back(static_cast<size_t>(std::llround(static_cast<double>(k) * static_cast<double>(n - 1) / static_cast<double>(most - 1))));
  return out;
}

}  // namespace

SceneCase scene_geometry(const Derivation& d) {
  SceneCase c;
  c.coordinates = d.symbols->coordinate_names();
  for (const Coordinate& q : d.model->coordinates) c.coordinate_units.push_back(q.unit);
  const GiNaC::exmap values = d.symbols->parameter_values();
  const size_t n = d.symbols->n_coordinates();
  for (const Body& mb : d.model->bodies) {
    const Kinematics::BodyMotion& k = d.kinematics->body(mb.name);
    SceneBody b;
    b.name = mb.name;
    b.description = mb.description;
    b.mass = number(k.mass, values);
    if (!mb.shape.empty()) b.shape = mb.shape;
    const Eigen::Vector3d I{number(k.inertia(0, 0), values), number(k.inertia(1, 1), values), number(k.inertia(2, 2), values)};
    b.half_size = size_from_inertia(b.mass, I, b.shape == "box");
    if (mb.position) {
      for (int i = 0; i < 3; ++i) b.G[i] = number(d.symbols->parse((*mb.position)[static_cast<size_t>(i)], scope_parameters, "a body position"), values);
      b.positioned = true;
    }
    for (const auto& [name, r] : k.points) b.points.push_back({name, vector_of(r, values)});
    // The model's point order, not the map's.
    std::vector<std::pair<std::string, Eigen::Vector3d>> ordered;
    for (const Point& p : mb.points)
      for (const auto& q : b.points)
        if (q.first == p.name) ordered.push_back(q);
    if (ordered.size() == b.points.size()) b.points = std::move(ordered);
    b.T = Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(n));
    b.R = Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(n));
    for (size_t j = 0; j < n; ++j)
      for (int i = 0; i < 3; ++i) {
        b.T(i, static_cast<Eigen::Index>(j)) = number(k.translation[static_cast<size_t>(i)].diff(d.symbols->x(j)), values);
        b.R(i, static_cast<Eigen::Index>(j)) = number(k.rotation[static_cast<size_t>(i)].diff(d.symbols->x(j)), values);
      }
    c.bodies.push_back(std::move(b));
  }
  // Bodies without inertia (point masses): a sphere at the mean density of the others.
  double volume = 0, mass = 0;
  for (const SceneBody& b : c.bodies)
    if (b.half_size.maxCoeff() > 0) volume += b.half_size.prod(), mass += b.mass;
  for (SceneBody& b : c.bodies)
    if (b.half_size.maxCoeff() <= 0) {
      const double r = mass > 0 && b.mass > 0 ? std::cbrt(b.mass / mass * volume) : 0;
      b.half_size = Eigen::Vector3d::Constant(r > 0 ? r : 1);
    }

  for (const Element& me : d.model->elements) {
    SceneElement e;
    e.name = me.name;
    if (const auto* s = std::get_if<Spring>(&me.kind)) {
      const double k = number(d.symbols->parse(s->stiffness, scope_parameters, "a stiffness"), values);
      const double damping = s->damping ? number(d.symbols->parse(*s->damping, scope_parameters, "a damping"), values) : 0;
      e.kind = s->law && s->law->kind == LawKind::contact ? "contact" : k == 0 ? "damper" : damping != 0 ? "spring_damper" : "spring";
      e.axis = s->direction.index;
      e.sign = s->direction.sign;
      if (s->has_ends) {
        e.ends = {end_at(d, s->ends[0], values), end_at(d, s->ends[1], values)};
      } else if (s->deflection) {
        e.ends = ends_from_coordinates(c, coordinates_in(d, *s->deflection));
      }
      if (s->input) {
        for (SceneEnd& end : e.ends)
          if (end.body.empty()) end.input = *s->input;
      }
    } else if (const auto* b = std::get_if<Beam>(&me.kind)) {
      e.kind = "beam";
      e.axis = b->axis.index;
      e.sign = b->axis.sign;
      e.ends = {end_at(d, b->root, values), end_at(d, b->tip, values)};
    } else if (const auto* t = std::get_if<Torsion>(&me.kind)) {
      e.kind = "torsion";
      if (t->axis) e.axis = t->axis->index, e.sign = t->axis->sign;
      if (t->bodies) {
        e.ends[0].body = (*t->bodies)[0] == "ground" ? "" : (*t->bodies)[0];
        e.ends[1].body = (*t->bodies)[1] == "ground" ? "" : (*t->bodies)[1];
      } else if (t->twist) {
        e.ends = ends_from_coordinates(c, coordinates_in(d, *t->twist));
      }
    } else if (const auto* b2 = std::get_if<Beam2>(&me.kind)) {
      e.kind = "beam2";
      std::vector<size_t> qs = coordinates_in(d, b2->dofs[0]);
      for (size_t q : coordinates_in(d, b2->dofs[2])) qs.push_back(q);
      e.ends = ends_from_coordinates(c, qs);
    }
    if (e.ends[0].body.empty() && e.ends[1].body.empty()) continue;  // on massless nodes only: nothing to draw it on
    c.elements.push_back(std::move(e));
  }
  lay_out(c, d);
  return c;
}

void add_modes(SceneCase& c, const Derivation& d, const ModesReport& r) {
  c.has_modes = true;
  const std::vector<std::string> all = d.symbols->coordinate_names();
  std::vector<Eigen::Index> where;
  for (const std::string& name : r.coordinates) {
    auto it = std::find(all.begin(), all.end(), name);
    if (it == all.end()) internal_bug("view: a mode's coordinate is not the model's");
    where.push_back(it - all.begin());
  }
  for (const rt::UndampedMode& m : r.modes.undamped) {
    SceneMode s;
    s.frequency_hz = m.frequency_hz;
    s.eigenvalue = m.eigenvalue;
    s.zero_mode = m.zero_mode;
    s.shape = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(all.size()));
    for (size_t i = 0; i < where.size(); ++i) s.shape[where[i]] = m.shape[static_cast<Eigen::Index>(i)];
    s.dominant = dominant(r.coordinates, m.shape);
    c.modes.push_back(std::move(s));
  }
  for (const rt::DampedMode& m : r.modes.damped)
    c.damped.push_back({m.eigenvalue.real(), m.eigenvalue.imag(), m.natural_hz, m.damped_hz, m.damping_ratio, m.zero_mode});
}

void add_run(SceneCase& c, const Derivation& d, const Scenario& sc, const CaseRun& run, size_t max_frames, size_t max_rows) {
  c.has_run = true;
  SceneRun& s = c.run;
  s.method = run.method;
  s.columns = run.columns;
  s.plot = sc.plot;
  const std::vector<std::string> all = d.symbols->coordinate_names();
  auto index_in = [](const std::vector<std::string>& v, const std::string& name) {
    auto it = std::find(v.begin(), v.end(), name);
    return it == v.end() ? -1 : static_cast<int>(it - v.begin());
  };
  // Frames: the every-step trace when the run kept one, else the output rows (their coordinates).
  const bool trace = !run.trace.empty();
  const auto& src = trace ? run.trace : run.rows;
  const std::vector<std::string>& names = trace ? run.coordinates : run.columns;
  std::vector<int> column_of(all.size());
  for (size_t i = 0; i < all.size(); ++i) column_of[i] = index_in(names, all[i]);
  const std::vector<size_t> frames = thinned(src.size(), max_frames);
  s.q = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(frames.size()), static_cast<Eigen::Index>(all.size()));
  for (size_t f = 0; f < frames.size(); ++f) {
    const auto& row = src[frames[f]];
    s.t.push_back(row[0]);
    for (size_t i = 0; i < all.size(); ++i)
      if (column_of[i] >= 0) s.q(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(i)) = row[static_cast<size_t>(column_of[i]) + 1];
  }
  for (size_t k : thinned(run.rows.size(), max_rows)) s.rows.push_back(run.rows[k]);
  // The road inputs at the frames, as the run saw them (zero outside their intervals).
  const CompiledInputs inputs = compile_inputs(sc, *d.symbols);
  const auto& roads = d.symbols->road_names();
  for (const ScenarioInput& in : sc.inputs) {
    const int col = index_in(roads, in.name);
    if (col < 0) continue;
    const rt::ExpressionProgram& p = inputs.programs[static_cast<size_t>(col)];
    std::vector<double> v;
    for (double t : s.t) v.push_back(p.code.empty() ? 0.0 : p(t));  // the program keeps its [from, to] window
    s.inputs[in.name] = std::move(v);
  }
  for (const rt::ContactEvent& e : run.events) {
    const std::string name = e.event >= 0 && static_cast<size_t>(e.event) < run.event_names.size() ? run.event_names[static_cast<size_t>(e.event)] : "event";
    s.events.push_back({e.t_estimate != 0 ? e.t_estimate : e.t, fmt::format("{} {}", name, e.rising ? "touches down" : "lifts off")});
  }
  for (const rt::LossInterval& l : run.loss_intervals) {
    const std::string name = l.event >= 0 && static_cast<size_t>(l.event) < run.event_names.size() ? run.event_names[static_cast<size_t>(l.event)] : "contact";
    s.loss.push_back({name, l.t_begin, l.t_end});
  }
}

Scene build_scene(const ViewRequest& req, std::ostream& err) {
  Scene scene;
  Model model = load_model(req.model_path);
  // The scene moves bodies by small-motion kinematics: a large-motion model would stand still.
  if (model.large_motion)
    throw unsupported({model.file, 1, 1}, fmt::format("eomc view of a large-motion model ('{}': its bodies move by finite rotations)", model.name));
  scene.model_file = model.file;
  scene.name = model.name;
  scene.title = model.title;
  scene.units = model.units;
  const bool modes = req.scenario_path.empty() || req.modes;
  // The modes, per case, by run_modes (checked by both routes unless skipped).
  std::vector<ModesReport> reports;
  if (modes) {
    ModesRequest mr{req.model_path, req.scenario_path, req.overrides, req.zero_tolerance, req.skip_check};
    reports = run_modes(mr, err).cases;
  }
  std::vector<CaseRun> runs;
  Scenario scenario;
  if (!req.scenario_path.empty()) {
    scenario = load_scenario(req.scenario_path, model);
    SimulateRequest sr;
    sr.model_path = req.model_path;
    sr.scenario_path = req.scenario_path;
    sr.overrides = req.overrides;
    sr.skip_check = req.skip_check || modes;  // run_modes has checked these cases
    std::ostringstream quiet;                 // run_modes printed the same warnings
    runs = run_scenario(sr, model, scenario, modes ? quiet : err);
  }
  const auto cases = parameter_cases(req.scenario_path, model, req.overrides);
  for (size_t k = 0; k < cases.size(); ++k) {
    Derivation d = derive_model(model, cases[k].second);
    SceneCase c = scene_geometry(d);
    c.name = cases[k].first;
    if (k < reports.size()) add_modes(c, d, reports[k]);
    for (const CaseRun& r : runs)
      if (r.name == c.name) add_run(c, d, scenario, r);
    scene.cases.push_back(std::move(c));
  }
  return scene;
}

}  // namespace eomc
