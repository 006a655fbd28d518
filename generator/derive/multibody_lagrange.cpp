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

LoadVectors load_vectors(const SymbolTable& symbols, const Load& l) {
  const std::string who = fmt::format("load '{}'", l.name);
  LoadVectors out{{0, 0, 0}, {0, 0, 0}};
  for (int i = 0; i < 3; ++i) out.force[i] = symbols.parse(l.force[i], scope_parameters | scope_load_inputs, who + " force");
  if (l.moment)
    for (int i = 0; i < 3; ++i) out.moment[i] = symbols.parse((*l.moment)[i], scope_parameters | scope_load_inputs, who + " moment");
  return out;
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
  // Everything in s, c form, differentiated by the chain rule (TrigForms::diff_q).
  auto sc = [&](const Vec3& v) { return Vec3{trig.to_sc(v[0]), trig.to_sc(v[1]), trig.to_sc(v[2])}; };
  auto sc_matrix = [&](const Mat3& R) {
    Mat3 out3(3, 3);
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) out3(i, j) = trig.to_sc(R(i, j));
    return out3;
  };
  auto diff_matrix = [&](const Mat3& R, size_t j) {
    Mat3 D(3, 3);
    for (unsigned a = 0; a < 3; ++a)
      for (unsigned b = 0; b < 3; ++b) D(a, b) = trig.diff_q(R(a, b), j);
    return D;
  };
  auto canonical = [&](const GiNaC::ex& e) {
    GiNaC::ex c;
    return trig.canonical(e, c, 2000) ? c : e;
  };

  const Vec3 g = gravity_vector(sy);
  GiNaC::ex T = 0, Vg = 0;
  for (const auto& b : kin.bodies()) {
    const Vec3 r = sc(b.r);
    const Mat3 R = sc_matrix(b.R);
    Vec3 v{0, 0, 0}, w{0, 0, 0};
    for (size_t j = 0; j < n; ++j) {
      for (int i = 0; i < 3; ++i) v[i] += trig.diff_q(r[i], j) * sy.v(j);
      if (!b.R.has(sy.x(j))) continue;
      Vec3 wj = vee(transposed(R).mul(diff_matrix(R, j)));  // body axes
      for (int i = 0; i < 3; ++i) w[i] += canonical(wj[i]) * sy.v(j);
    }
    Vec3 Iw = times(b.inertia, w);
    T += b.mass * dot(v, v) / 2 + dot(w, Iw) / 2;
    Vg -= b.mass * dot(g, r);
  }
  std::vector<GiNaC::ex> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = T.diff(sy.v(i));
  // dT/dq' is linear and homogeneous in q': M_ij = d(dT/dq'_i)/dq'_j is its value at q' = e_j
  // (one substitution, which prunes every term without q'_j, instead of a derivative).
  std::vector<GiNaC::exmap> unit(n);
  for (size_t j = 0; j < n; ++j)
    for (size_t k = 0; k < n; ++k) unit[j][sy.v(k)] = k == j ? 1 : 0;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) out.M(i, j) = p[i].subs(unit[j], GiNaC::subs_options::no_pattern);
    // dT/dq_i - (d/dt dT/dq'_i without its q'' terms) = dT/dq_i - sum_j d(dT/dq'_i)/dq_j q'_j.
    out.velocity(i, 0) = trig.diff_q(T, i) - trig.rate_along_motion(p[i]);
    out.gravity(i, 0) = -trig.diff_q(Vg, i);
  }

  GiNaC::ex Vs = 0;
  for (const Element& e : m.elements) {
    const Spring& s = std::get<Spring>(e.kind);
    Vec3 a = sc(kin.point_position(s.ends[0])), b = sc(kin.point_position(s.ends[1]));
    Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    GiNaC::ex half_L2 = dot(d, d) / 2;
    LineElementColumn col{e.name, e.loc, GiNaC::matrix(static_cast<unsigned>(n), 1)};
    for (size_t i = 0; i < n; ++i) col.column(i, 0) = trig.diff_q(half_L2, i);
    out.elements.push_back(std::move(col));
    GiNaC::ex L = GiNaC::sqrt(2 * half_L2);
    Vs += spring_stiffness(sy, e, s) * GiNaC::pow(L - free_length(kin, e, s), 2) / 2;
  }

  for (const Load& l : m.loads) {
    const auto [F, Mo] = load_vectors(sy, l);
    Vec3 r = sc(kin.point_position(l.point));
    const auto& body = kin.bodies()[static_cast<size_t>(kin.body_index(l.point.body))];
    const Mat3 R = sc_matrix(body.R);
    LoadColumn col{l.name, l.loc, GiNaC::matrix(static_cast<unsigned>(n), 1)};
    for (size_t i = 0; i < n; ++i) {
      GiNaC::ex Q = F[0] * trig.diff_q(r[0], i) + F[1] * trig.diff_q(r[1], i) + F[2] * trig.diff_q(r[2], i);
      if (l.moment && body.R.has(sy.x(i))) {
        Vec3 wi = vee(diff_matrix(R, i).mul(transposed(R)));  // global axes
        for (int k = 0; k < 3; ++k) Q += Mo[k] * canonical(wi[k]);
      }
      col.column(i, 0) = Q;
    }
    out.loads.push_back(std::move(col));
  }
  if (energy) *energy = {trig.from_sc(T), trig.from_sc(Vg + Vs)};
  return out;
}

}  // namespace eomc
