// Recursive Newton-Euler on the joint tree, symbolic in q, q' and q''.
#include "derive/multibody_newton_euler.hpp"

#include <fmt/format.h>

#include "derive/multibody_lagrange.hpp"

namespace eomc {

namespace {

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scaled(const Vec3& a, const GiNaC::ex& k) { return {a[0] * k, a[1] * k, a[2] * k}; }

struct Motion {  // of a body (G) or of a joint's moving frame
  Vec3 omega{0, 0, 0}, alpha{0, 0, 0};
  Vec3 v{0, 0, 0}, a{0, 0, 0};
};

// Where each joint motion acts: its global axis and, for a rotation, a point on that axis.
struct AxisAt {
  bool rotation;
  Vec3 u, point;
  size_t coordinate;
  size_t joint;
};

// A force (and a couple) on a body at a point, for projection on the joints' axes.
struct AppliedForce {
  int body;
  Vec3 point, force, moment;
};

}  // namespace

MultibodyNewtonEuler multibody_newton_euler(const MultibodyKinematics& kin, const TrigForms& trig) {
  const SymbolTable& sy = kin.symbols();
  const Model& m = sy.model();
  const size_t n = sy.n_coordinates();
  const size_t nb = kin.bodies().size();
  std::vector<Motion> body(nb);
  std::vector<AxisAt> axes;

  // Outward: velocities and accelerations of each body's G.
  for (size_t k = 0; k < kin.joints().size(); ++k) {
    const MultibodyJoint& j = kin.joints()[k];
    Motion parent;  // the ground: at rest
    Mat3 Rp = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3));
    Vec3 P = j.parent_point;
    if (j.parent >= 0) {
      const auto& pb = kin.bodies()[static_cast<size_t>(j.parent)];
      parent = body[static_cast<size_t>(j.parent)];
      Rp = pb.R;
      Vec3 rho = times(Rp, j.parent_point);  // G -> P
      P = add(pb.r, rho);
      // The parent's point P: v = v_G + w x rho, a = a_G + alpha x rho + w x (w x rho).
      parent.v = add(parent.v, cross(parent.omega, rho));
      parent.a = add(add(parent.a, cross(parent.alpha, rho)), cross(parent.omega, cross(parent.omega, rho)));
    }
    // The joint's moving frame starts as the parent's (or the ground's, for an absolute angle)
    // and turns with each rotation; the joint point O moves with each translation.
    Mat3 F = j.joint->absolute ? GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3)) : Rp;
    Vec3 w = j.joint->absolute ? Vec3{0, 0, 0} : parent.omega, al = j.joint->absolute ? Vec3{0, 0, 0} : parent.alpha;
    Vec3 O = P, vO = parent.v, aO = parent.a;
    for (const JointMotion& jm : j.motions) {
      const GiNaC::symbol &q = sy.x(jm.coordinate), &qd = sy.v(jm.coordinate), &qdd = sy.a(jm.coordinate);
      Vec3 u = times(F, jm.axis);
      axes.push_back({jm.rotation, u, O, jm.coordinate, k});
      if (jm.rotation) {
        // alpha += u q'' + w x u q' (u turns with the frame before this rotation), then w += u q'.
        al = add(al, add(scaled(u, qdd), scaled(cross(w, u), qd)));
        w = add(w, scaled(u, qd));
        F = F.mul(rotation_about(jm.axis, q));
      } else {
        // O += u q: v += u q' + (w x u) q, a += u q'' + 2 (w x u) q' + (alpha x u + w x (w x u)) q.
        Vec3 wu = cross(w, u);
        O = add(O, scaled(u, q));
        vO = add(vO, add(scaled(u, qd), scaled(wu, q)));
        aO = add(aO, add(add(scaled(u, qdd), scaled(wu, 2 * qd)), scaled(add(cross(al, u), cross(w, wu)), q)));
      }
    }
    const auto& cb = kin.bodies()[static_cast<size_t>(j.child)];
    Vec3 rho = sub(cb.r, O);  // O -> G of the child
    Motion& c = body[static_cast<size_t>(j.child)];
    c.omega = w;
    c.alpha = al;
    c.v = add(vO, cross(w, rho));
    c.a = add(add(aO, cross(al, rho)), cross(w, cross(w, rho)));
  }

  // Inertial forces: m a_G at G, and I alpha + w x I w about G with I in global axes.
  std::vector<AppliedForce> inertial;
  for (size_t b = 0; b < nb; ++b) {
    const auto& pose = kin.bodies()[b];
    Mat3 Ig = pose.R.mul(pose.inertia).mul(transposed(pose.R));
    Vec3 Iw = times(Ig, body[b].omega);
    Vec3 N = add(times(Ig, body[b].alpha), cross(body[b].omega, Iw));
    inertial.push_back({static_cast<int>(b), pose.r, scaled(body[b].a, pose.mass), N});
  }

  // Projection of forces on body `b`'s carrying joints' axes: for each motion of a joint whose
  // subtree holds the body, u . F (a translation) or u . ((r - O) x F + couple) (a rotation).
  std::vector<std::vector<bool>> carries(kin.joints().size(), std::vector<bool>(nb, false));
  for (size_t k = 0; k < kin.joints().size(); ++k)
    for (int b : kin.subtree(k)) carries[k][static_cast<size_t>(b)] = true;
  // An absolute angle further out decouples the bodies beyond it from this joint's rotations:
  // they ride on its joint point without turning, so the rotation acts on them through the
  // force that joint transmits, with the joint point as lever arm. pivot[k][b]: the point of the
  // first absolute joint between joint k and body b, if any.
  std::vector<int> parent_joint(nb, -1);
  for (size_t k = 0; k < kin.joints().size(); ++k) parent_joint[static_cast<size_t>(kin.joints()[k].child)] = static_cast<int>(k);
  std::vector<std::vector<int>> pivot(kin.joints().size(), std::vector<int>(nb, -1));
  for (size_t k = 0; k < kin.joints().size(); ++k)
    for (int b : kin.subtree(k)) {
      int jj = parent_joint[static_cast<size_t>(b)];
      while (jj >= 0 && static_cast<size_t>(jj) != k) {
        if (kin.joints()[static_cast<size_t>(jj)].joint->absolute) pivot[k][static_cast<size_t>(b)] = jj;
        int parent = kin.joints()[static_cast<size_t>(jj)].parent;
        jj = parent < 0 ? -1 : parent_joint[static_cast<size_t>(parent)];
      }
    }
  auto project = [&](const std::vector<AppliedForce>& forces) {
    GiNaC::matrix Q(static_cast<unsigned>(n), 1);
    for (const AxisAt& ax : axes) {
      GiNaC::ex sum = 0;
      for (const AppliedForce& f : forces) {
        if (f.body < 0 || !carries[ax.joint][static_cast<size_t>(f.body)]) continue;
        if (!ax.rotation) {
          sum += dot(ax.u, f.force);
        } else if (int pj = pivot[ax.joint][static_cast<size_t>(f.body)]; pj >= 0) {
          Vec3 at = kin.point_position(kin.joints()[static_cast<size_t>(pj)].joint->points[1]);
          sum += dot(ax.u, cross(sub(at, ax.point), f.force));
        } else {
          sum += dot(ax.u, add(cross(sub(f.point, ax.point), f.force), f.moment));
        }
      }
      Q(static_cast<unsigned>(ax.coordinate), 0) = Q(static_cast<unsigned>(ax.coordinate), 0) + sum;
    }
    return Q;
  };

  MultibodyNewtonEuler out;
  MultibodySystem& s = out.system;
  s.route = "Newton-Euler";
  // The subtree balances of the inertial forces, projected, are M q'' - velocity terms. Each
  // body's inertial force and moment are linear in q'': M's column j is the projection of their
  // coefficients of q''_j (the body's values at q' = 0, q'' = e_j), the velocity terms minus the
  // projection of their values at q'' = 0. Reading the coefficients per body, before projecting,
  // keeps each substitution small.
  GiNaC::exmap at_rest;  // q'' = 0
  for (size_t i = 0; i < n; ++i) at_rest[sy.a(i)] = 0;
  auto inertial_at = [&](const GiNaC::exmap& at) {
    std::vector<AppliedForce> f = inertial;
    for (auto& x : f)
      for (int c = 0; c < 3; ++c) {
        x.force[c] = trig.to_sc(x.force[c]).subs(at, GiNaC::subs_options::no_pattern);
        x.moment[c] = trig.to_sc(x.moment[c]).subs(at, GiNaC::subs_options::no_pattern);
      }
    return f;
  };
  s.M = GiNaC::matrix(static_cast<unsigned>(n), static_cast<unsigned>(n));
  for (size_t j = 0; j < n; ++j) {
    GiNaC::exmap unit;
    for (size_t k = 0; k < n; ++k) {
      unit[sy.a(k)] = k == j ? 1 : 0;
      unit[sy.v(k)] = 0;
    }
    GiNaC::matrix column = project(inertial_at(unit));
    for (unsigned i = 0; i < n; ++i) s.M(i, static_cast<unsigned>(j)) = column(i, 0);
  }
  s.velocity = project(inertial_at(at_rest)).mul_scalar(-1);

  const Vec3 g = gravity_vector(sy);
  std::vector<AppliedForce> weights;
  for (size_t b = 0; b < nb; ++b) weights.push_back({static_cast<int>(b), kin.bodies()[b].r, scaled(g, kin.bodies()[b].mass), {0, 0, 0}});
  s.gravity = project(weights);

  std::vector<AppliedForce> external = weights;  // for the reactions: weight, tensions, loads
  for (const Element& e : m.elements) {
    const Spring& sp = std::get<Spring>(e.kind);
    Vec3 ra = kin.point_position(sp.ends[0]), rb = kin.point_position(sp.ends[1]);
    Vec3 d = sub(rb, ra);
    // L dL/dq: the projection of +d at B and -d at A.
    int a = sp.ends[0].is_ground() ? -1 : kin.body_index(sp.ends[0].body);
    int b = sp.ends[1].is_ground() ? -1 : kin.body_index(sp.ends[1].body);
    s.elements.push_back({e.name, e.loc, project({{b, rb, d, {0, 0, 0}}, {a, ra, scaled(d, -1), {0, 0, 0}}})});
    // Its tension T pulls the ends together: -T d/L on B, +T d/L on A.
    out.tensions.emplace_back(e.name + "_tension");
    GiNaC::ex TL = out.tensions.back() / GiNaC::sqrt(dot(d, d));
    external.push_back({b, rb, scaled(d, -TL), {0, 0, 0}});
    external.push_back({a, ra, scaled(d, TL), {0, 0, 0}});
  }
  for (const Load& l : m.loads) {
    const auto [F, Mo] = load_vectors(sy, l);
    AppliedForce f{kin.body_index(l.point.body), kin.point_position(l.point), F, Mo};
    s.loads.push_back({l.name, l.loc, project({f})});
    external.push_back(f);
  }

  // Reactions: the joint's force and moment on its child balance the subtree's inertial forces
  // less its external ones: R = sum (m a - F_ext), M_O = sum ((r - O) x (m a - F_ext) + N - couples).
  for (size_t k = 0; k < kin.joints().size(); ++k) {
    const MultibodyJoint& j = kin.joints()[k];
    Vec3 O = kin.point_position(j.joint->points[1]);
    JointReaction r{j.joint->name, {0, 0, 0}, {0, 0, 0}};
    auto accumulate = [&](const AppliedForce& f, int sign) {
      if (f.body < 0 || !carries[k][static_cast<size_t>(f.body)]) return;
      r.force = add(r.force, scaled(f.force, sign));
      r.moment = add(r.moment, scaled(add(cross(sub(f.point, O), f.force), f.moment), sign));
    };
    for (const auto& f : inertial) accumulate(f, 1);
    for (const auto& f : external) accumulate(f, -1);
    out.reactions.push_back(r);
  }
  return out;
}

}  // namespace eomc
