// The model IR: plain data loaded from a model file, with source locations; no GiNaC.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace eomc {

struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

// An expression exactly as the model file wrote it, with where it was written.
// `column` points at the first character of the expression text itself.
struct ExprText {
  std::string text;
  SourceLoc loc;
};
using Vec3Text = std::array<ExprText, 3>;

struct Parameter {
  std::string name;
  std::string exact_value;  // shortest decimal text of the value, read as an exact rational
  std::string unit, description, tex;
  SourceLoc loc;
};

struct DerivedParameter {
  std::string name;
  ExprText expr;
  std::string unit, description, tex;
  SourceLoc loc;
  std::optional<ExprText> when;  // kept only when this condition holds (conditions.hpp)
};

struct Coordinate {
  std::string name, description, unit, tex;
  bool massless = false;  // condensed statically (shuttle, tram issues)
  SourceLoc loc;
  std::optional<ExprText> when;  // kept only when this condition holds (conditions.hpp)
};

enum class InputKind {
  road,  // a prescribed displacement (ground profile); its rate is an input too
  load,  // a prescribed force or moment
};

struct Input {
  std::string name, description, unit, tex;
  InputKind kind = InputKind::road;
  SourceLoc loc;
};

// A named point fixed on a body; position relative to the body's centre of gravity,
// in the global axes at equilibrium.
struct Point {
  std::string name;
  Vec3Text position;
  SourceLoc loc;
};

struct Body {
  std::string name, description;
  ExprText mass;
  Vec3Text inertia;                          // moments about axes through G parallel to X, Y, Z
  std::optional<Vec3Text> inertia_products;  // [Ixy, Iyz, Izx] = [∫xy dm, ∫yz dm, ∫zx dm]
  Vec3Text translation;                      // displacement of G, linear in the coordinates
  Vec3Text rotation;                         // small rotations about X, Y, Z, linear in the coordinates
  std::vector<Point> points;
  // Reference position of G in the global axes (optional): with it, eomc checks that the two
  // points of a connection coincide at equilibrium and knows the rigid motions of the model.
  std::optional<Vec3Text> position;
  // How `eomc view` draws the body: "ellipsoid" or "box" of the body's mass and inertia (empty:
  // an ellipsoid). Never in the equations.
  std::string shape;
  SourceLoc loc;
  std::optional<ExprText> when;  // kept only when this condition holds (conditions.hpp)
};

// "body.point", or "ground".
struct PointRef {
  std::string body;   // "ground" for the fixed frame
  std::string point;  // empty for ground
  SourceLoc loc;
  bool is_ground() const { return body == "ground"; }
  std::string str() const { return is_ground() ? body : body + "." + point; }
};

// A global axis with a sign: +X = {0, +1}, -Y = {1, -1}.
struct Axis {
  int index = 0;  // 0 X, 1 Y, 2 Z
  int sign = 1;
  std::string str() const { return std::string(sign < 0 ? "-" : "+") + "XYZ"[index]; }
};

// A nonlinear force law of a spring: its tension T (positive pulls the ends together) as a
// function of its elongation e, measured from the unstressed reference, and of e'. The spring's
// stiffness k and damping c are the law's linear terms:
//   contact             T = min(k e + c e', 0) while e < 0 (pushes, never pulls), else 0
//   gap                 no force while the clearance is open: T = k (e -+ clearance) + c e' beyond
//                       it, on the `side`s given (a bump stop)
//   progressive         T = k e + a2 e^2 + a3 e^3 + ... + c e' (coefficients a2, a3, ...)
//   asymmetric_damping  T = k e + c_bound e' for e' < 0 (compression), c_rebound e' for e' > 0
//   expression          T = the expression, of parameters, e and e_dot (smooth)
enum class LawKind { contact, gap, progressive, asymmetric_damping, expression };

struct ForceLaw {
  LawKind kind = LawKind::contact;
  SourceLoc loc;
  // +1: the spring's elongation as the model defines it (its deflection, or the points' motion
  // along `direction`) is positive in extension; -1 (`positive = "compression"`): in
  // compression (a tyre along a downward Z). The law is applied to the extension.
  int orientation = 1;
  std::optional<ExprText> clearance;         // gap
  bool compression_side = true, tension_side = true;  // gap: the sides with a stop
  std::vector<ExprText> coefficients;        // progressive: of e^2, e^3, ...
  std::optional<ExprText> bound, rebound;    // asymmetric_damping
  std::optional<ExprText> force;             // expression
};

const char* law_kind_name(LawKind k);

// Linear spring-damper along a global axis. Elongation = u(second end) - u(first end) along the
// axis, minus the road input that moves a ground end.
struct Spring {
  std::array<PointRef, 2> ends;  // both "ground" when has_ends is false
  bool has_ends = false;         // false: acts on its explicit deflection only
  Axis direction;
  ExprText stiffness;
  std::optional<ExprText> damping;
  std::optional<std::string> input;  // road input moving the ground end
  SourceLoc input_loc;
  std::optional<ExprText> deflection;  // explicit elongation before the input (else from points)
  std::optional<ForceLaw> law;         // nonlinear: the force law instead of Hooke's
  // Large motion: the spring acts along the line between its ends; its tension is
  // k (L - length) + c L' (length: the free length, default the reference distance).
  std::optional<ExprText> free_length;
  // A contact element whose lift-off switches this spring off (a tyre's lateral springs carry
  // nothing while its vertical one has left the ground).
  std::optional<std::string> switched_by;
  SourceLoc switched_by_loc;
  bool nonlinear() const { return law.has_value() || switched_by.has_value(); }
};

// The cross-section of a beam section, for its stresses only (the stiffness stays EI and JG):
// a tube by outer diameter and wall, or I, J and the outer fibre distance c (and the area, for
// the axial stress). Expressions of parameters, in the model's units.
struct BeamSection {
  bool tube = false;
  std::optional<ExprText> outer_diameter, wall;  // tube
  std::optional<ExprText> I, J, c, area;         // general (area optional)
  std::optional<std::string> assumed;            // why the data are assumed, when they are
  SourceLoc loc;
};

// Massless cantilever section clamped to `root`'s body, carrying `tip`'s body at its free end.
// Bending in the two planes that contain the axis (Appendix B energy), torsion about the axis,
// axially rigid.
struct Beam {
  PointRef root, tip;
  Axis axis;  // from root to tip
  ExprText length, EI;
  std::optional<ExprText> JG;
  std::optional<Vec3Text> tip_displacement;  // tip relative to the root's rigid extension
  std::optional<Vec3Text> tip_rotation;      // tip rotation relative to the root
  std::optional<BeamSection> section;        // cross-section for stresses (never in the matrices)
};

// Torsion section (JG/L) or torsional spring (stiffness) on a relative rotation: the rotation of
// bodies[1] relative to bodies[0] about `axis`, or an explicit `twist` (or both, then the
// Lagrange route uses the twist and the Newton-Euler route the bodies).
struct Torsion {
  std::optional<ExprText> stiffness;
  std::optional<ExprText> JG, length;
  std::optional<ExprText> damping;
  std::optional<ExprText> twist;  // relative rotation, linear in the coordinates
  std::optional<std::array<std::string, 2>> bodies;
  std::optional<Axis> axis;
};

// Two-node beam on explicit end degrees of freedom [x_i, phi_i, x_j, phi_j] (lateral
// deflections and rotations, with the shuttle report's convention dx/ds = -phi), with the
// shear correction of its Appendix A: beta = shear parameter, N = 1 + 4 beta, A = 1 + beta,
// B = 1 - 2 beta; K = EI/(L^3 N) [[12, -6L, -12, -6L], [-6L, 4AL^2, 6L, 2BL^2],
// [-12, 6L, 12, 6L], [-6L, 2BL^2, 6L, 4AL^2]]. beta = 0 is the Euler-Bernoulli beam.
struct Beam2 {
  std::array<ExprText, 4> dofs;
  ExprText length, EI;
  std::optional<ExprText> shear;  // beta
};

struct Element {
  std::string name;
  std::variant<Spring, Beam, Torsion, Beam2> kind;
  SourceLoc loc;
  // Why a stiffness or damping of this element may be negative (a destabilizing aerodynamic or
  // geometric stiffness): silences the negative-stiffness warning (check/sanity_checks.hpp).
  std::optional<std::string> negative;
  std::optional<ExprText> when;  // kept only when this condition holds (conditions.hpp)
};

enum class Dof { x, y, z, rx, ry, rz };

// Two bodies joined at a point; the joint allows the listed relative motions and transmits a
// reaction in every other direction (used by the Newton-Euler route).
struct Connection {
  std::string name;
  std::array<PointRef, 2> points;  // the same material point, named on each body
  std::vector<Dof> allows;
  SourceLoc loc;
};

// A force applied at a point, components linear in the load inputs.
struct Load {
  std::string name;
  PointRef point;
  Vec3Text force;
  std::optional<Vec3Text> moment;        // a couple on the point's body, linear in the load inputs
  std::optional<Vec3Text> displacement;  // explicit point displacement for the virtual work
  SourceLoc loc;
};

// A linear bond equation among the geometric coordinates, "expr = 0" or "lhs = rhs".
struct BondEquation {
  std::string name;
  ExprText lhs, rhs;  // rhs is "0" when the equation has no '='
  SourceLoc loc;
};

// Geometric coordinates with bonds (the tram paper's x = W x_q): when a model has a [bonds]
// table, its coordinates are geometric, every connection is a point-coincidence bond on the
// relative motions it constrains, and `equations` add linear bonds. eomc eliminates the
// dependent coordinates; `generalized` names the independent ones in their order (empty: eomc
// chooses).
struct Bonds {
  std::vector<std::string> generalized;
  std::vector<SourceLoc> generalized_locs;
  std::vector<BondEquation> equations;
  SourceLoc loc;
};

// Large motion (`[model] motion = "large"`): a joint between a parent point and a child point
// that coincide in the reference configuration (all coordinates zero). Each kind is a sequence of
// elementary motions in the parent's axes, in the order of its coordinates: translations first,
// then rotations about the joint point (each later axis carried by the earlier rotations).
enum class JointKind { revolute, prismatic, cylindrical, universal, spherical, planar, free, fixed };
const char* joint_kind_name(JointKind k);

struct Joint {
  std::string name;
  JointKind kind = JointKind::revolute;
  std::array<PointRef, 2> points;  // parent ("ground", "ground.E" or "body.point"), child
  // Axes in the parent's axes: revolute, prismatic, cylindrical one; universal two; spherical
  // and free the three of their Euler sequence; planar the plane's two axes and its normal.
  std::vector<Vec3Text> axes;
  std::vector<std::string> coordinates;  // one per elementary motion, in order
  std::vector<SourceLoc> coordinate_locs;
  std::string rotation;  // spherical, free: the Euler sequence ("ZYX": about Z, then Y', then X'')
  // Planar chains: the rotation is measured from the ground axes, not from the parent's.
  bool absolute = false;
  SourceLoc loc;
};

struct Model {
  std::string file;
  std::string source_text;  // the bytes the model was read from (hashed into emitted code)
  std::string name, title, units;
  std::string length_unit;  // [model] length_unit: m, cm, mm, ft or in; empty when not given
  std::vector<Parameter> parameters;
  std::vector<DerivedParameter> derived;
  std::vector<Coordinate> coordinates;
  std::vector<Input> inputs;
  std::vector<Body> bodies;
  std::vector<Element> elements;
  std::vector<Connection> connections;
  std::vector<Load> loads;
  std::optional<Bonds> bonds;
  // Large motion: bodies move by their joints' coordinates (finite rotations), M(q) q'' = f.
  bool large_motion = false;
  std::optional<Axis> plane_normal;   // [model] plane = "XY": planar, rotations about +Z
  std::vector<Point> ground_points;   // [ground] points: fixed points a joint or spring may name
  std::vector<Joint> joints;
  // [model] gravity: the acceleration of gravity in the model's axes and units. With it the
  // coordinates are measured from the unstressed reference and eomc finds the static equilibrium.
  std::optional<Vec3Text> gravity;
  // [model] extends: the model file this one adds to (its items keep their own locations).
  std::string extends;
  // Set on the model rewritten in the generalized coordinates: its connections carry the bonds'
  // reactions, which may be statically indeterminate (two ball joints on one hinge line).
  bool reduced_from_bonds = false;

  // Items a false `when` condition removed (conditions.hpp), so that a use of one of their
  // names can say why it is missing.
  struct Dropped {
    std::string kind, name;  // "coordinate", "derived parameter", "body", "element"
    ExprText condition;
  };
  std::vector<Dropped> dropped;

  const Body* find_body(const std::string& n) const;
  const Point* find_point(const PointRef& ref) const;
};

}  // namespace eomc
