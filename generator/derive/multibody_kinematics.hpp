// Large-motion positions: each body's orientation R (body axes to global) and the position of its
// G, exact functions of the joint coordinates (sin and cos of the angles), built along the joint
// tree from the ground out. Both routes start from these positions: the Lagrange route
// differentiates them, the Newton-Euler route carries velocities and accelerations along the
// same joints by the transport theorem.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "derive/kinematics.hpp"
#include "model/model_ir.hpp"
#include "model/symbols.hpp"

namespace eomc {

using Mat3 = GiNaC::matrix;

Mat3 rotation_about(const Vec3& unit_axis, const GiNaC::ex& angle);  // Rodrigues' formula
Vec3 times(const Mat3& R, const Vec3& v);
Mat3 times(const Mat3& A, const Mat3& B);
Mat3 transposed(const Mat3& A);

// One elementary motion of a joint: a translation along, or a rotation about, `axis` (a unit
// vector in the frame the joint's earlier motions leave), by coordinate `coordinate`.
struct JointMotion {
  bool rotation = false;
  Vec3 axis;
  size_t coordinate = 0;
};

struct MultibodyJoint {
  const Joint* joint = nullptr;
  int parent = -1, child = 0;  // body indices (-1: the ground)
  Vec3 parent_point;           // on the parent, from its G in its axes (ground: global position)
  Vec3 child_point;            // on the child, from its G in its axes
  std::vector<JointMotion> motions;
};

class MultibodyKinematics {
 public:
  // Parses the joints and checks the reference configuration (every joint's two points coincide
  // when all coordinates are zero) at the model's parameter values.
  MultibodyKinematics(const SymbolTable& symbols, const Kinematics& bodies);

  struct BodyPose {
    std::string name;
    GiNaC::ex mass;
    Mat3 inertia;  // about G in body axes (the global axes at reference)
    Mat3 R;        // body axes -> global
    Vec3 r;        // G, global
  };
  const std::vector<BodyPose>& bodies() const { return bodies_; }
  // Joints from the ground out: a joint's parent comes before it.
  const std::vector<MultibodyJoint>& joints() const { return joints_; }
  int body_index(const std::string& name) const;  // -1 for ground
  // Global position of a named point ("ground", "ground.E" or "body.point"); `other_end` is the
  // point that a bare "ground" coincides with at reference.
  Vec3 point_position(const PointRef& p) const;
  Vec3 point_offset(const PointRef& p) const;  // from its body's G in body axes (ground: global position)
  // The bodies carried by joint j: its child and every body out from it.
  const std::vector<int>& subtree(size_t j) const { return subtree_[j]; }
  const SymbolTable& symbols() const { return symbols_; }
  // sin and cos of every coordinate that is an angle (moves a rotation).
  const std::vector<bool>& is_angle() const { return is_angle_; }

 private:
  const SymbolTable& symbols_;
  const Kinematics& body_data_;
  std::vector<BodyPose> bodies_;
  std::vector<MultibodyJoint> joints_;
  std::vector<std::vector<int>> subtree_;
  std::vector<bool> is_angle_;
  std::map<std::string, Vec3> ground_points_;
};

}  // namespace eomc
