// Body motions parsed once, shared by the derivation routes.
#include "derive/kinematics.hpp"

#include <fmt/format.h>

#include "derive/linear_form.hpp"
#include "model/model_error.hpp"

namespace eomc {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

GiNaC::ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 axis_vector(const Axis& a) {
  Vec3 v{0, 0, 0};
  v[a.index] = a.sign;
  return v;
}

namespace {

const char* axis_name(int i) { return i == 0 ? "X" : i == 1 ? "Y" : "Z"; }

// Value of a parameter expression at the model's parameter values, as a double.
double value_at_defaults(const GiNaC::ex& e, const GiNaC::exmap& values) {
  GiNaC::ex v = e.subs(values, GiNaC::subs_options::no_pattern).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    internal_bug("parameter expression did not evaluate: " + to_text(e));
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

}  // namespace

Kinematics::Kinematics(const SymbolTable& symbols) {
  const Model& m = symbols.model();
  GiNaC::exmap values = symbols.parameter_values();
  const SymbolIndex coordinates(symbols.coordinates());
  for (const Body& b : m.bodies) {
    BodyMotion bm;
    std::string who = fmt::format("body '{}'", b.name);
    bm.mass = symbols.parse(b.mass, scope_parameters, who + " mass");
    double mass = value_at_defaults(bm.mass, values);
    if (!(mass > 0))
      throw ModelError(b.mass.loc, fmt::format("{} has mass {} at the model's parameter values; a body's mass must be positive", who, mass));
    Vec3 J, P{0, 0, 0};
    for (int i = 0; i < 3; ++i) {
      J[i] = symbols.parse(b.inertia[i], scope_parameters, fmt::format("{} inertia about {}", who, axis_name(i)));
      double j = value_at_defaults(J[i], values);
      if (j < 0)
        throw ModelError(b.inertia[i].loc, fmt::format("{} has negative moment of inertia {} about {}", who, j, axis_name(i)));
      if (b.inertia_products)
        P[i] = symbols.parse((*b.inertia_products)[i], scope_parameters, fmt::format("{} product of inertia {}", who, i));
    }
    // Tensor: diagonal moments, off-diagonals minus the products [Ixy, Iyz, Izx].
    bm.inertia = GiNaC::matrix{{J[0], -P[0], -P[2]}, {-P[0], J[1], -P[1]}, {-P[2], -P[1], J[2]}};
    for (int i = 0; i < 3; ++i) {
      std::string wt = fmt::format("{} translation along {}", who, axis_name(i));
      bm.translation[i] = symbols.parse(b.translation[i], scope_parameters | scope_coordinates, wt);
      require_linear_form(bm.translation[i], coordinates, b.translation[i].loc, wt);
      std::string wr = fmt::format("{} rotation about {}", who, axis_name(i));
      bm.rotation[i] = symbols.parse(b.rotation[i], scope_parameters | scope_coordinates, wr);
      require_linear_form(bm.rotation[i], coordinates, b.rotation[i].loc, wr);
      for (size_t c = 0; c < m.coordinates.size(); ++c) {
        if (!m.coordinates[c].massless) continue;
        for (const auto* part : {&bm.translation[i], &bm.rotation[i]})
          if (part->has(symbols.x(c)))
            throw ModelError(part == &bm.translation[i] ? b.translation[i].loc : b.rotation[i].loc,
                             fmt::format("massless coordinate '{}' appears in the motion of {}: a massless coordinate carries no inertia",
                                         m.coordinates[c].name, who));
      }
    }
    for (const Point& p : b.points) {
      Vec3 r;
      for (int i = 0; i < 3; ++i)
        r[i] = symbols.parse(p.position[i], scope_parameters, fmt::format("position of point '{}.{}'", b.name, p.name));
      bm.points[p.name] = r;
    }
    bodies_[b.name] = std::move(bm);
  }
}

Vec3 Kinematics::position(const PointRef& p) const {
  if (p.is_ground()) return {0, 0, 0};
  return bodies_.at(p.body).points.at(p.point);
}

Vec3 Kinematics::displacement_at(const std::string& body, const Vec3& r) const {
  if (body == "ground") return {0, 0, 0};
  const BodyMotion& b = bodies_.at(body);
  Vec3 turn = cross(b.rotation, r);
  return {b.translation[0] + turn[0], b.translation[1] + turn[1], b.translation[2] + turn[2]};
}

Vec3 Kinematics::displacement(const PointRef& p) const {
  if (p.is_ground()) return {0, 0, 0};
  return displacement_at(p.body, position(p));
}

Kinematics::RelativeMotion Kinematics::section_tip_motion(const PointRef& root, const PointRef& tip, const Axis& axis,
                                                          const GiNaC::ex& length) const {
  Vec3 e = axis_vector(axis), r = position(root);
  Vec3 extended{r[0] + length * e[0], r[1] + length * e[1], r[2] + length * e[2]};
  Vec3 root_u = displacement_at(root.body, extended), tip_u = displacement(tip);
  Vec3 root_phi = rotation(root.body), tip_phi = rotation(tip.body);
  RelativeMotion m;
  for (int i = 0; i < 3; ++i) {
    m.displacement[i] = tip_u[i] - root_u[i];
    m.rotation[i] = tip_phi[i] - root_phi[i];
  }
  return m;
}

Vec3 Kinematics::rotation(const std::string& body) const {
  if (body == "ground") return {0, 0, 0};
  return bodies_.at(body).rotation;
}

}  // namespace eomc
