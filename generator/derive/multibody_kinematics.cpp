// Large-motion positions along the joint tree.
#include "derive/multibody_kinematics.hpp"

#include <cmath>

#include <fmt/format.h>

#include "derive/solve.hpp"
#include "model/model_error.hpp"

namespace eomc {

Vec3 times(const Mat3& R, const Vec3& v) {
  Vec3 out;
  for (unsigned i = 0; i < 3; ++i) out[i] = R(i, 0) * v[0] + R(i, 1) * v[1] + R(i, 2) * v[2];
  return out;
}

Mat3 times(const Mat3& A, const Mat3& B) { return A.mul(B); }

Mat3 transposed(const Mat3& A) { return A.transpose(); }

// R = I cos q + sin q [a]x + (1 - cos q) a a^T. For a global axis this is the familiar
// elementary rotation, with exact zeros.
Mat3 rotation_about(const Vec3& a, const GiNaC::ex& q) {
  GiNaC::ex c = GiNaC::cos(q), s = GiNaC::sin(q);
  Mat3 R(3, 3);
  const GiNaC::ex skew[3][3] = {{0, -a[2], a[1]}, {a[2], 0, -a[0]}, {-a[1], a[0], 0}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) R(i, j) = (i == j ? c : GiNaC::ex(0)) + s * skew[i][j] + (1 - c) * a[i] * a[j];
  return R;
}

namespace {

const Mat3 identity3() { return GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(3)); }

double numeric_value(const GiNaC::ex& e, const GiNaC::exmap& values) { return to_double(e.subs(values, GiNaC::subs_options::no_pattern)); }

}  // namespace

int MultibodyKinematics::body_index(const std::string& name) const {
  for (size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].name == name) return static_cast<int>(i);
  return -1;
}

Vec3 MultibodyKinematics::point_offset(const PointRef& p) const {
  if (p.is_ground()) {
    if (p.point.empty()) internal_bug("a bare ground point has no position of its own");
    return ground_points_.at(p.point);
  }
  return body_data_.position(p);
}

Vec3 MultibodyKinematics::point_position(const PointRef& p) const {
  if (p.is_ground()) return point_offset(p);
  const BodyPose& b = bodies_[static_cast<size_t>(body_index(p.body))];
  Vec3 o = times(b.R, body_data_.position(p));
  return {b.r[0] + o[0], b.r[1] + o[1], b.r[2] + o[2]};
}

MultibodyKinematics::MultibodyKinematics(const SymbolTable& symbols, const Kinematics& bodies) : symbols_(symbols), body_data_(bodies) {
  const Model& m = symbols.model();
  const GiNaC::exmap values = symbols.parameter_values();
  for (const Point& p : m.ground_points) {
    Vec3 r;
    for (int i = 0; i < 3; ++i)
      r[i] = symbols.parse(p.position[i], scope_parameters, fmt::format("position of ground point '{}'", p.name));
    ground_points_[p.name] = r;
  }
  std::vector<Vec3> reference(m.bodies.size());  // G at reference
  for (const Body& b : m.bodies) {
    BodyPose pose;
    pose.name = b.name;
    pose.mass = bodies.body(b.name).mass;
    pose.inertia = bodies.body(b.name).inertia;
    for (int i = 0; i < 3; ++i)
      reference[bodies_.size()][i] = symbols.parse((*b.position)[i], scope_parameters, fmt::format("body '{}' position", b.name));
    bodies_.push_back(std::move(pose));
  }
  is_angle_.assign(symbols.n_coordinates(), false);
  std::map<std::string, size_t> coordinate_index;
  for (size_t i = 0; i < m.coordinates.size(); ++i) coordinate_index[m.coordinates[i].name] = i;

  // Order the joints from the ground out (the reader checked that they form a tree).
  std::vector<bool> placed(m.bodies.size(), false), done(m.joints.size(), false);
  while (joints_.size() < m.joints.size()) {
    for (size_t k = 0; k < m.joints.size(); ++k) {
      const Joint& j = m.joints[k];
      int parent = j.points[0].is_ground() ? -1 : body_index(j.points[0].body);
      if (done[k] || (parent >= 0 && !placed[static_cast<size_t>(parent)])) continue;
      MultibodyJoint mj;
      mj.joint = &j;
      mj.parent = parent;
      mj.child = body_index(j.points[1].body);
      mj.child_point = bodies.position(j.points[1]);
      const Vec3& gc = reference[static_cast<size_t>(mj.child)];
      Vec3 child_ref{gc[0] + mj.child_point[0], gc[1] + mj.child_point[1], gc[2] + mj.child_point[2]};
      if (parent < 0) {
        mj.parent_point = j.points[0].point.empty() ? child_ref : ground_points_.at(j.points[0].point);
      } else {
        mj.parent_point = bodies.position(j.points[0]);
      }
      // The reference configuration: the two points coincide.
      Vec3 parent_ref = mj.parent_point;
      if (parent >= 0)
        for (int i = 0; i < 3; ++i) parent_ref[i] += reference[static_cast<size_t>(parent)][i];
      for (int i = 0; i < 3; ++i) {
        double gap = numeric_value(parent_ref[i] - child_ref[i], values);
        double size = std::max({1.0, std::fabs(numeric_value(child_ref[i], values))});
        if (std::fabs(gap) > 1e-9 * size)
          throw ModelError(j.loc, fmt::format("joint '{}': its points {} and {} are {} apart along {} in the reference configuration "
                                              "(all coordinates zero); a joint's two points must coincide there",
                                              j.name, j.points[0].str(), j.points[1].str(), gap, "XYZ"[i]));
      }
      for (size_t a = 0; a < j.axes.size(); ++a) {
        JointMotion jm;
        jm.coordinate = coordinate_index.at(j.coordinates[a]);
        std::string what = fmt::format("joint '{}' axis", j.name);
        Vec3 v;
        for (int i = 0; i < 3; ++i) v[i] = symbols.parse(j.axes[a][i], scope_parameters, what);
        GiNaC::ex norm2 = dot(v, v);
        double n2 = numeric_value(norm2, values);
        if (!(n2 > 1e-24)) throw ModelError(j.axes[a][0].loc, fmt::format("joint '{}': its axis is the zero vector", j.name));
        if (!(GiNaC::is_a<GiNaC::numeric>(norm2) && GiNaC::ex_to<GiNaC::numeric>(norm2).is_equal(1)))
          for (int i = 0; i < 3; ++i) v[i] = v[i] / GiNaC::sqrt(norm2);  // a unit vector, exactly
        jm.axis = v;
        switch (j.kind) {
          case JointKind::revolute:
          case JointKind::universal:
          case JointKind::spherical: jm.rotation = true; break;
          case JointKind::prismatic: jm.rotation = false; break;
          case JointKind::cylindrical: jm.rotation = a == 1; break;
          case JointKind::planar: jm.rotation = a == 2; break;
          case JointKind::free: jm.rotation = a >= 3; break;
          case JointKind::fixed: break;
        }
        if (m.plane_normal) {  // planar: rotations about the normal, translations in the plane
          Vec3 nrm = axis_vector(*m.plane_normal);
          bool ok = jm.rotation ? std::fabs(std::fabs(numeric_value(dot(v, nrm), values)) - 1) < 1e-12
                                : std::fabs(numeric_value(dot(v, nrm), values)) < 1e-12;
          if (!ok)
            throw ModelError(j.axes[a][0].loc, fmt::format("joint '{}': in a planar model a {} is {} the plane's normal", j.name,
                                                          jm.rotation ? "rotation" : "translation", jm.rotation ? "about" : "perpendicular to"));
        }
        if (jm.rotation) is_angle_[jm.coordinate] = true;
        mj.motions.push_back(jm);
      }
      joints_.push_back(std::move(mj));
      placed[static_cast<size_t>(joints_.back().child)] = true;
      done[k] = true;
    }
  }

  // Positions: R_child = R_frame (the parent's, or the ground's for an absolute angle, times the
  // joint's rotations); G_child = P + d - R_child c, with d the joint's translations.
  for (const MultibodyJoint& j : joints_) {
    Mat3 Rp = j.parent < 0 ? identity3() : bodies_[static_cast<size_t>(j.parent)].R;
    Vec3 P = j.parent_point;
    if (j.parent >= 0) {
      Vec3 o = times(Rp, j.parent_point);
      const Vec3& rp = bodies_[static_cast<size_t>(j.parent)].r;
      P = {rp[0] + o[0], rp[1] + o[1], rp[2] + o[2]};
    }
    Mat3 F = j.joint->absolute ? identity3() : Rp;
    Vec3 O = P;
    for (const JointMotion& jm : j.motions) {
      const GiNaC::symbol& q = symbols.x(jm.coordinate);
      if (jm.rotation) {
        F = times(F, rotation_about(jm.axis, q));
      } else {
        Vec3 u = times(F, jm.axis);
        for (int i = 0; i < 3; ++i) O[i] += u[i] * q;
      }
    }
    BodyPose& c = bodies_[static_cast<size_t>(j.child)];
    c.R = F;
    Vec3 rc = times(F, j.child_point);
    c.r = {O[0] - rc[0], O[1] - rc[1], O[2] - rc[2]};
  }

  subtree_.resize(joints_.size());
  for (size_t k = 0; k < joints_.size(); ++k) {
    std::vector<bool> in(bodies_.size(), false);
    in[static_cast<size_t>(joints_[k].child)] = true;
    for (const MultibodyJoint& j : joints_)  // parents come first: one pass marks the subtree
      if (j.parent >= 0 && in[static_cast<size_t>(j.parent)]) in[static_cast<size_t>(j.child)] = true;
    for (size_t b = 0; b < bodies_.size(); ++b)
      if (in[b]) subtree_[k].push_back(static_cast<int>(b));
  }
}

}  // namespace eomc
