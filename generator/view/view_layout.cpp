// Where eomc view draws each body: the model's positions, then what the links between bodies imply.
//
// Few models give every body a `position` (the tractor and the shuttle give none): the equations
// need only lever arms relative to each G. The layout places the first body (or those with a
// position) and then, from bodies already placed, the ones a link implies, most exact first:
// a connection (its two points coincide), a beam section (the tip point is `length` along the
// axis from the root point), a two-node beam (its length across its lateral and rotation axes),
// a spring between points (a short drawn length along its axis), and last an element written on
// coordinates only (the neighbour beside the body). A body no link reaches starts a new group
// beside the others. Deterministic: model order throughout.
#include <algorithm>
#include <cmath>
#include <map>

#include "derive/solve.hpp"
#include "model/model_error.hpp"
#include "view/view_scene.hpp"

namespace eomc {

namespace {

struct Link {
  int rank;            // 0 connection, 1 beam section, 2 two-node beam, 3 spring on points, 4 on coordinates
  size_t a, b;         // bodies
  Eigen::Vector3d ab;  // G_b - G_a when implied exactly; for rank 4 the direction from a to b
};

Eigen::Vector3d unit(int axis) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[axis] = 1;
  return e;
}

// The global axis most along v.
int dominant_axis(const Eigen::Vector3d& v) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(v[i]) > std::fabs(v[k])) k = i;
  return k;
}

// An axis across both `a` and `b` (the first of X, Y, Z not along either).
Eigen::Vector3d across(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d e = unit(i);
    if (std::fabs(e.dot(a.normalized())) < 0.9 && (b.norm() == 0 || std::fabs(e.dot(b.normalized())) < 0.9)) return e;
  }
  return unit(0);
}

double number(const Derivation& d, const ExprText& e, const GiNaC::exmap& values) {
  GiNaC::ex v = d.symbols->parse(e, scope_parameters, "a length").subs(values).evalf();
  return GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : 0;
}

}  // namespace

void lay_out(SceneCase& c, const Derivation& d) {
  const GiNaC::exmap values = d.symbols->parameter_values();
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < c.bodies.size(); ++i) index[c.bodies[i].name] = i;
  auto body_index = [&](const std::string& name) { return index.count(name) ? static_cast<long>(index.at(name)) : -1L; };
  auto point_of = [&](size_t b, const std::string& name) {
    for (const auto& [n, r] : c.bodies[b].points)
      if (n == name) return r;
    return Eigen::Vector3d(Eigen::Vector3d::Zero());
  };
  auto size_of = [&](size_t b) { return c.bodies[b].half_size.maxCoeff(); };

  // Drawn up: against gravity, else +Z or -Z: away from the ground along the Z ground springs
  // (the tractor's tyres below their wheels' G in its Z-down axes), else +Z.
  Eigen::Vector3d down = Eigen::Vector3d::Zero();
  if (d.model->gravity) {
    for (int i = 0; i < 3; ++i) down[i] = number(d, (*d.model->gravity)[static_cast<size_t>(i)], values);
  } else {
    for (const SceneElement& e : c.elements)
      for (int k = 0; k < 2; ++k)
        if (e.ends[k].body.empty() && !e.ends[1 - k].body.empty() && e.axis == 2) {  // Z only: a lateral anchor says nothing
          const double along = e.ends[1 - k].r[e.axis];
          if (along != 0) down += (along > 0 ? 1.0 : -1.0) * unit(e.axis);
        }
  }
  c.up = down.norm() > 0 ? Eigen::Vector3d(-unit(dominant_axis(down)) * (down[dominant_axis(down)] > 0 ? 1 : -1)) : Eigen::Vector3d::UnitZ();

  std::vector<Link> links;
  for (const Connection& cn : d.model->connections) {
    const long a = body_index(cn.points[0].body), b = body_index(cn.points[1].body);
    if (a < 0 || b < 0) continue;
    links.push_back({0, size_t(a), size_t(b), point_of(size_t(a), cn.points[0].point) - point_of(size_t(b), cn.points[1].point)});
  }
  for (const Element& me : d.model->elements) {
    const SceneElement* se = nullptr;
    for (const SceneElement& e : c.elements)
      if (e.name == me.name) se = &e;
    if (!se) continue;
    const long a = body_index(se->ends[0].body), b = body_index(se->ends[1].body);
    if (a < 0 || b < 0 || a == b) continue;
    if (const auto* beam = std::get_if<Beam>(&me.kind)) {
      const double L = number(d, beam->length, values);
      links.push_back({1, size_t(a), size_t(b), se->ends[0].r + L * beam->axis.sign * unit(beam->axis.index) - se->ends[1].r});
    } else if (const auto* b2 = std::get_if<Beam2>(&me.kind)) {
      // Along the beam: across the lateral motion of its first node and its rotation axis.
      const SceneBody& A = c.bodies[size_t(a)];
      Eigen::Vector3d lateral = Eigen::Vector3d::Zero(), turn = Eigen::Vector3d::Zero();
      const GiNaC::ex x0 = d.symbols->parse(b2->dofs[0], scope_parameters | scope_coordinates, "a beam dof");
      const GiNaC::ex x1 = d.symbols->parse(b2->dofs[1], scope_parameters | scope_coordinates, "a beam dof");
      for (size_t q = 0; q < c.coordinates.size(); ++q) {
        if (x0.has(d.symbols->x(q))) lateral += A.T.col(static_cast<Eigen::Index>(q)).cwiseAbs();
        if (x1.has(d.symbols->x(q))) turn += A.R.col(static_cast<Eigen::Index>(q)).cwiseAbs();
      }
      Eigen::Vector3d along = lateral.norm() > 0 && turn.norm() > 0 ? Eigen::Vector3d(lateral.cross(turn)) : Eigen::Vector3d(c.up);
      if (along.norm() == 0) along = c.up;
      along = unit(dominant_axis(along)) * (along[dominant_axis(along)] < 0 ? -1.0 : 1.0);
      if (along.dot(c.up) < 0) along = -along;  // a stack of beams rises
      links.push_back({2, size_t(a), size_t(b), number(d, b2->length, values) * along});
    } else if (se->kind != "torsion" && std::get_if<Spring>(&me.kind) && std::get<Spring>(me.kind).has_ends) {
      const double l = 0.5 * std::max(size_of(size_t(a)), size_of(size_t(b)));
      links.push_back({3, size_t(a), size_t(b), se->ends[0].r + l * se->sign * unit(std::max(se->axis, 0)) - se->ends[1].r});
    } else {
      // Written on coordinates only: along the motion its coordinates give the two bodies (a
      // spring on z2 - z1 stacks body2 above body1 along Z), else across up and its axis.
      Eigen::Vector3d motion = Eigen::Vector3d::Zero();
      const Spring* spring = std::get_if<Spring>(&me.kind);
      if (spring && spring->deflection) {
        const GiNaC::ex x = d.symbols->parse(*spring->deflection, scope_parameters | scope_coordinates | scope_road_inputs, "a deflection");
        for (size_t q = 0; q < c.coordinates.size(); ++q)
          if (x.has(d.symbols->x(q)))
            motion += c.bodies[size_t(a)].T.col(static_cast<Eigen::Index>(q)).cwiseAbs() + c.bodies[size_t(b)].T.col(static_cast<Eigen::Index>(q)).cwiseAbs();
      }
      Eigen::Vector3d dir = motion.norm() > 0 ? unit(dominant_axis(motion)) : across(c.up, se->axis >= 0 ? unit(se->axis) : Eigen::Vector3d::Zero());
      if (std::fabs(dir.dot(c.up)) > 0.5) dir = c.up;
      links.push_back({4, size_t(a), size_t(b), dir});
    }
  }

  // An element tied to one body and otherwise to massless nodes (the shuttle's lateral slosh
  // springs on a shell node): its body goes beside the bodies the node's other elements move.
  {
    auto moves = [&](size_t b, size_t q) {
      return c.bodies[b].T.col(static_cast<Eigen::Index>(q)).norm() != 0 || c.bodies[b].R.col(static_cast<Eigen::Index>(q)).norm() != 0;
    };
    std::map<size_t, std::vector<size_t>> node_bodies;  // massless node -> bodies of the elements on it
    struct Lone {
      size_t body;
      std::vector<size_t> nodes;
      Eigen::Vector3d motion;
    };
    std::vector<Lone> lone;
    const unsigned scope = scope_parameters | scope_coordinates | scope_road_inputs | scope_load_inputs;
    for (const Element& me : d.model->elements) {
      std::vector<const ExprText*> texts;
      if (const auto* s = std::get_if<Spring>(&me.kind); s && s->deflection) texts.push_back(&*s->deflection);
      if (const auto* t = std::get_if<Torsion>(&me.kind); t && t->twist) texts.push_back(&*t->twist);
      if (const auto* b2 = std::get_if<Beam2>(&me.kind))
        for (const ExprText& x : b2->dofs) texts.push_back(&x);
      std::vector<size_t> bodies, nodes;
      Eigen::Vector3d motion = Eigen::Vector3d::Zero();
      for (const ExprText* text : texts) {
        const GiNaC::ex x = d.symbols->parse(*text, scope, "an element's coordinates");
        for (size_t q = 0; q < c.coordinates.size(); ++q) {
          if (!x.has(d.symbols->x(q))) continue;
          bool any = false;
          for (size_t b = 0; b < c.bodies.size(); ++b)
            if (moves(b, q)) {
              any = true;
              if (std::find(bodies.begin(), bodies.end(), b) == bodies.end()) bodies.push_back(b);
              motion += c.bodies[b].T.col(static_cast<Eigen::Index>(q)).cwiseAbs();
            }
          if (!any) nodes.push_back(q);
        }
      }
      for (size_t q : nodes)
        for (size_t b : bodies)
          if (std::find(node_bodies[q].begin(), node_bodies[q].end(), b) == node_bodies[q].end()) node_bodies[q].push_back(b);
      if (bodies.size() == 1 && !nodes.empty()) lone.push_back({bodies[0], nodes, motion});
    }
    for (const Lone& l : lone)
      for (size_t q : l.nodes)
        for (size_t b : node_bodies[q]) {
          if (b == l.body) continue;
          Eigen::Vector3d dir = l.motion.norm() > 0 ? unit(dominant_axis(l.motion)) : across(c.up, Eigen::Vector3d::Zero());
          if (std::fabs(dir.dot(c.up)) > 0.5) dir = c.up;
          links.push_back({4, b, l.body, dir});
        }
  }

  std::vector<bool> placed(c.bodies.size());
  for (size_t i = 0; i < c.bodies.size(); ++i) placed[i] = c.bodies[i].positioned;
  auto place_from_links = [&] {
    for (int rank = 0; rank <= 4; ++rank) {
      for (bool grew = true; grew;) {
        grew = false;
        for (const Link& l : links) {
          if (l.rank > rank || placed[l.a] == placed[l.b]) continue;
          const size_t from = placed[l.a] ? l.a : l.b, to = placed[l.a] ? l.b : l.a;
          // Rank 4 holds a direction: the bodies a little more than their sizes apart along it.
          const Eigen::Vector3d step = l.rank == 4 ? Eigen::Vector3d(1.2 * (size_of(l.a) + size_of(l.b)) * l.ab) : l.ab;
          c.bodies[to].G = c.bodies[from].G + (to == l.b ? step : Eigen::Vector3d(-step));
          placed[to] = true;
          grew = true;
        }
        if (grew) rank = 0;  // exact links first again from the newly placed bodies
      }
    }
  };
  // Groups: each starts beside the bounding box of what is placed.
  for (;;) {
    place_from_links();
    auto first = std::find(placed.begin(), placed.end(), false);
    if (first == placed.end()) break;
    const size_t i = static_cast<size_t>(first - placed.begin());
    double right = 0;
    bool any = false;
    const Eigen::Vector3d side = across(c.up, Eigen::Vector3d::Zero());
    for (size_t k = 0; k < c.bodies.size(); ++k)
      if (placed[k]) {
        const double edge = c.bodies[k].G.dot(side) + size_of(k);
        right = any ? std::max(right, edge) : edge;
        any = true;
      }
    c.bodies[i].G = any ? Eigen::Vector3d((right + 1.5 * size_of(i)) * side) : Eigen::Vector3d::Zero();
    placed[i] = true;
  }

  // Ground ends: beyond the body's end along the element's axis, away from G.
  for (SceneElement& e : c.elements)
    for (int k = 0; k < 2; ++k) {
      if (!e.ends[k].body.empty() || e.ends[1 - k].body.empty()) continue;
      const size_t b = index.at(e.ends[1 - k].body);
      const Eigen::Vector3d axis = e.axis >= 0 ? unit(e.axis) : Eigen::Vector3d(-c.up);
      const double along = e.ends[1 - k].r.dot(axis);
      const double s = along != 0 ? (along > 0 ? 1.0 : -1.0) : (axis.dot(c.up) > 0.5 ? -1.0 : 1.0);
      e.ends[k].r = c.bodies[b].G + e.ends[1 - k].r + 0.35 * size_of(b) * s * axis;
    }

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const SceneBody& b : c.bodies) lo = lo.cwiseMin(b.G - b.half_size), hi = hi.cwiseMax(b.G + b.half_size);
  for (const SceneElement& e : c.elements)
    for (const SceneEnd& end : e.ends)
      if (end.body.empty()) lo = lo.cwiseMin(end.r), hi = hi.cwiseMax(end.r);
  c.scale = c.bodies.empty() ? 1 : std::max((hi - lo).maxCoeff(), 1e-9);
}

}  // namespace eomc
