// Lagrange's equation on the exact positions. T is formed once and differentiated: M = d2T/dq'dq',
// and the velocity terms dT/dq - (d2T/dq'dq) q'. Body angular velocities come from the
// orientation, omega = vee(R^T dR/dt), each column reduced by s^2 + c^2 = 1.
#include "derive/multibody_lagrange.hpp"

#include <fmt/format.h>

#include "model/model_error.hpp"

namespace eomc {

Vec3 gravity_vector(const SymbolTable& symbols) {
  const Model& m = symbols.model();
  if (!m.gravity) return {0, 0, 0};
  Vec3 g;
  for (int i = 0; i < 3; ++i) g[i] = symbols.parse((*m.gravity)[i], scope_parameters, "[model] gravity");
  return g;
}

GiNaC::ex spring_stiffness(const SymbolTable& symbols, const Element& e, const Spring& s) {
  return symbols.parse(s.stiffness, scope_parameters, fmt::format("element '{}' stiffness", e.name));
}

GiNaC::ex spring_damping(const SymbolTable& symbols, const Element& e, const Spring& s) {
  return s.damping ? symbols.parse(*s.damping, scope_parameters, fmt::format("element '{}' damping", e.name)) : GiNaC::ex(0);
}

GiNaC::ex free_length(const MultibodyKinematics& kin, const Element& e, const Spring& s) {
  if (s.free_length) return kin.symbols().parse(*s.free_length, scope_parameters, fmt::format("element '{}' length", e.name));
  GiNaC::exmap zero;
  for (const auto& q : kin.symbols().coordinates()) zero[q] = 0;
  Vec3 a = kin.point_position(s.ends[0]), b = kin.point_position(s.ends[1]);
  GiNaC::ex d2 = 0;
  for (int i = 0; i < 3; ++i) d2 += GiNaC::pow((b[i] - a[i]).subs(zero), 2);
  return GiNaC::sqrt(d2.expand());
}

namespace {

// The axial vector of the skew part of a 3x3 matrix W ([w]x = W for a skew W).
Vec3 vee(const Mat3& W) { return {(W(2, 1) - W(1, 2)) / 2, (W(0, 2) - W(2, 0)) / 2, (W(1, 0) - W(0, 1)) / 2}; }

Mat3 diff_matrix(const Mat3& R, const GiNaC::symbol& q) {
  Mat3 D(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) D(i, j) = R(i, j).diff(q);
  return D;
}

}  // namespace

MultibodySystem multibody_lagrange(const MultibodyKinematics& kin, const TrigForms& trig, MultibodyEnergy* energy) {
  const SymbolTable& sy = kin.symbols();
  const Model& m = sy.model();
  const size_t n = sy.n_coordinates();
  MultibodySystem out;
  out.route = "Lagrange";
  out.M = GiNaC::matrix(static_cast<unsigned>(n), static_cast<unsigned>(n));
  out.velocity = GiNaC::matrix(static_cast<unsigned>(n), 1);
  out.gravity = GiNaC::matrix(static_cast<unsigned>(n), 1);

  const Vec3 g = gravity_vector(sy);
  GiNaC::ex T = 0, Vg = 0;
  for (const auto& b : kin.bodies()) {
    Vec3 v{0, 0, 0}, w{0, 0, 0};
    for (size_t j = 0; j < n; ++j) {
      const GiNaC::symbol& q = sy.x(j);
      for (int i = 0; i < 3; ++i) v[i] += b.r[i].diff(q) * sy.v(j);
      if (!b.R.has(q)) continue;
      Vec3 wj = vee(transposed(b.R).mul(diff_matrix(b.R, q)));  // body axes
      for (int i = 0; i < 3; ++i) w[i] += trig.reduced(wj[i]) * sy.v(j);
    }
    Vec3 Iw = times(b.inertia, w);
    T += b.mass * dot(v, v) / 2 + dot(w, Iw) / 2;
    Vg -= b.mass * dot(g, b.r);
  }
  std::vector<GiNaC::ex> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = T.diff(sy.v(i));
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) out.M(i, j) = p[i].diff(sy.v(j));
    GiNaC::ex vel = T.diff(sy.x(i));
    for (size_t j = 0; j < n; ++j) vel -= p[i].diff(sy.x(j)) * sy.v(j);
    out.velocity(i, 0) = vel;
    out.gravity(i, 0) = -Vg.diff(sy.x(i));
  }

  GiNaC::ex Vs = 0;
  for (const Element& e : m.elements) {
    const Spring& s = std::get<Spring>(e.kind);
    Vec3 a = kin.point_position(s.ends[0]), b = kin.point_position(s.ends[1]);
    Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    GiNaC::ex half_L2 = dot(d, d) / 2;
    LineElementColumn col{e.name, e.loc, GiNaC::matrix(static_cast<unsigned>(n), 1)};
    for (size_t i = 0; i < n; ++i) col.column(i, 0) = half_L2.diff(sy.x(i));
    out.elements.push_back(std::move(col));
    GiNaC::ex L = GiNaC::sqrt(2 * half_L2);
    Vs += spring_stiffness(sy, e, s) * GiNaC::pow(L - free_length(kin, e, s), 2) / 2;
  }

  for (const Load& l : m.loads) {
    std::string who = fmt::format("load '{}'", l.name);
    Vec3 F, Mo{0, 0, 0};
    for (int i = 0; i < 3; ++i) F[i] = sy.parse(l.force[i], scope_parameters | scope_load_inputs, who + " force");
    if (l.moment)
      for (int i = 0; i < 3; ++i) Mo[i] = sy.parse((*l.moment)[i], scope_parameters | scope_load_inputs, who + " moment");
    Vec3 r = kin.point_position(l.point);
    const auto& body = kin.bodies()[static_cast<size_t>(kin.body_index(l.point.body))];
    LoadColumn col{l.name, l.loc, GiNaC::matrix(static_cast<unsigned>(n), 1)};
    for (size_t i = 0; i < n; ++i) {
      const GiNaC::symbol& q = sy.x(i);
      GiNaC::ex Q = F[0] * r[0].diff(q) + F[1] * r[1].diff(q) + F[2] * r[2].diff(q);
      if (l.moment && body.R.has(q)) {
        Vec3 wi = vee(diff_matrix(body.R, q).mul(transposed(body.R)));  // global axes
        for (int k = 0; k < 3; ++k) Q += Mo[k] * trig.reduced(wi[k]);
      }
      col.column(i, 0) = Q;
    }
    out.loads.push_back(std::move(col));
  }
  if (energy) *energy = {T, Vg + Vs};
  return out;
}

}  // namespace eomc
