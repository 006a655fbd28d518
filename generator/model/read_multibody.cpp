// Large motion in the model file: [model] motion and plane, [ground] points and [[joints]].
// The bodies and joints must form a tree rooted at the ground: every body is the child of exactly
// one joint, and following parents from any body reaches the ground.
#include <map>
#include <set>

#include <fmt/format.h>

#include "model/model_builder.hpp"

namespace eomc {

const char* joint_kind_name(JointKind k) {
  switch (k) {
    case JointKind::revolute: return "revolute";
    case JointKind::prismatic: return "prismatic";
    case JointKind::cylindrical: return "cylindrical";
    case JointKind::universal: return "universal";
    case JointKind::spherical: return "spherical";
    case JointKind::planar: return "planar";
    case JointKind::free: return "free";
    case JointKind::fixed: return "fixed";
  }
  return "?";
}

namespace detail {

namespace {

const std::map<std::string, JointKind>& joint_kinds() {
  static const std::map<std::string, JointKind> kinds = {
      {"revolute", JointKind::revolute},   {"prismatic", JointKind::prismatic}, {"cylindrical", JointKind::cylindrical},
      {"universal", JointKind::universal}, {"spherical", JointKind::spherical}, {"planar", JointKind::planar},
      {"free", JointKind::free},           {"fixed", JointKind::fixed}};
  return kinds;
}

// The unit vector of a global axis as expression texts.
Vec3Text axis_text(const Axis& a, const SourceLoc& at) {
  Vec3Text v;
  for (int i = 0; i < 3; ++i) v[static_cast<size_t>(i)] = ExprText{i == a.index ? (a.sign < 0 ? "-1" : "1") : "0", at};
  return v;
}

}  // namespace

void ModelBuilder::read_motion(const toml::table& t) {
  if (const toml::node* mo = t.get("motion")) {
    std::string s = r_.string_of(*mo, "[model] motion");
    if (s == "large") m_.large_motion = true;
    else if (s != "small") r_.fail(r_.loc(*mo), fmt::format("[model] motion must be \"small\" or \"large\" (got '{}')", s));
  }
  if (const toml::node* pl = t.get("plane")) {
    if (!m_.large_motion) r_.fail(r_.loc(*pl), "[model] plane is for large-motion models (motion = \"large\")");
    std::string s = r_.string_of(*pl, "[model] plane");
    static const std::map<std::string, int> normals = {{"XY", 2}, {"YZ", 0}, {"ZX", 1}};
    auto it = normals.find(s);
    if (it == normals.end()) r_.fail(r_.loc(*pl), fmt::format("[model] plane must be XY, YZ or ZX (got '{}')", s));
    m_.plane_normal = Axis{it->second, 1};
  }
}

void ModelBuilder::read_ground() {
  const toml::node* n = doc_.get("ground");
  if (!n) return;
  if (!m_.large_motion) r_.fail(r_.loc(*n), "[ground] points are for large-motion models (motion = \"large\")");
  const auto& t = r_.table_of(*n, "[ground]");
  r_.only_keys(t, {"points"}, "[ground]");
  const toml::node* pts = t.get("points");
  if (!pts) return;
  for (auto [k, v] : r_.ordered(r_.table_of(*pts, "[ground] points"))) {
    Point p;
    p.name = k->str();
    p.loc = r_.loc(*k);
    if (!valid_name(p.name)) r_.fail(p.loc, fmt::format("invalid point name '{}'", p.name));
    for (const auto& q : m_.ground_points)
      if (q.name == p.name) r_.fail(p.loc, fmt::format("duplicate ground point '{}'", p.name));
    p.position = r_.vec3_of(*v, fmt::format("ground point '{}'", p.name));
    m_.ground_points.push_back(std::move(p));
  }
}

void ModelBuilder::check_ground_point(const PointRef& ref, const std::string& what) {
  if (ref.point.empty()) return;  // "ground": the ground point where the other end is at reference
  for (const auto& p : m_.ground_points)
    if (p.name == ref.point) return;
  r_.fail(ref.loc, fmt::format("{}: the ground has no point '{}' (name it in [ground] points)", what, ref.point));
}

void ModelBuilder::read_joints() {
  const toml::array* a = array_of_tables("joints");
  if (!m_.large_motion) {
    if (a) r_.fail(r_.loc(*doc_.get("joints")), "[[joints]] are for large-motion models ([model] motion = \"large\"); small-motion models use [[connections]]");
    return;
  }
  if (!m_.connections.empty())
    r_.fail(m_.connections.front().loc, "a large-motion model joins its bodies by [[joints]], not [[connections]]");
  if (doc_.get("bonds")) r_.fail(r_.loc(*doc_.get("bonds")), "[bonds] are for small-motion models");
  if (doc_.get("amend")) r_.fail(r_.loc(*doc_.get("amend")), "[[amend]] is for small-motion models");
  for (const auto& c : m_.coordinates) {
    if (c.massless) r_.fail(c.loc, fmt::format("coordinate '{}': 'massless' is for small-motion models", c.name));
    if (c.when) r_.fail(c.when->loc, fmt::format("coordinate '{}': 'when' conditions are for small-motion models", c.name));
  }
  // A condition could drop a body or spring that a joint names: large-motion topologies are fixed.
  for (const auto& b : m_.bodies)
    if (b.when) r_.fail(b.when->loc, fmt::format("body '{}': 'when' conditions are for small-motion models", b.name));
  for (const auto& e : m_.elements)
    if (e.when) r_.fail(e.when->loc, fmt::format("element '{}': 'when' conditions are for small-motion models", e.name));
  if (!a) r_.fail(file_loc(), "a large-motion model needs [[joints]] that connect its bodies to the ground");
  std::map<std::string, SourceLoc> used;  // coordinate -> where a joint names it
  for (const toml::node& n : *a) {
    const auto& t = *n.as_table();
    Joint j;
    j.loc = r_.loc(n);
    r_.only_keys(t, {"name", "kind", "points", "axis", "axes", "coordinates", "rotation", "angle"}, "a joint");
    j.name = r_.string_of(r_.need(t, "name", "a joint", j.loc), "joint name");
    j.loc = r_.loc(*t.get("name"));
    if (!valid_name(j.name) || reserved_name(j.name)) r_.fail(j.loc, fmt::format("invalid joint name '{}'", j.name));
    for (const auto& o : m_.joints)
      if (o.name == j.name) r_.fail(j.loc, fmt::format("duplicate joint name '{}'", j.name));
    for (const auto& e : m_.elements)
      if (e.name == j.name) r_.fail(j.loc, fmt::format("joint name '{}' is already an element name", j.name));
    std::string where = fmt::format("joint '{}'", j.name);

    const toml::node& kn = r_.need(t, "kind", where, j.loc);
    std::string kind = r_.string_of(kn, where + " kind");
    auto kit = joint_kinds().find(kind);
    if (kit == joint_kinds().end())
      r_.fail(r_.loc(kn), fmt::format("{}: unknown kind '{}' (revolute, prismatic, cylindrical, universal, spherical, planar, free, fixed)", where, kind));
    j.kind = kit->second;

    const toml::node& pts = r_.need(t, "points", where, j.loc);
    const toml::array* pa = pts.as_array();
    if (!pa || pa->size() != 2) r_.fail(r_.loc(pts), where + ": 'points' must name two points, [parent point, child point]");
    for (size_t i = 0; i < 2; ++i) {
      j.points[i] = r_.point_ref_of(*pa->get(i), where + " point");
      check_point(j.points[i], where);
    }
    if (j.points[1].is_ground()) r_.fail(j.points[1].loc, where + ": the child point (the second) must be on a body, not the ground");
    if (j.points[0].body == j.points[1].body) r_.fail(r_.loc(pts), where + ": joins a body to itself");

    // The elementary motions' axes, in the parent's axes (later ones carried by earlier rotations).
    auto axis_node = [&](const toml::node& an, const std::string& what) -> Vec3Text {
      if (an.is_string()) return axis_text(r_.axis_of(an, what), r_.loc(an));
      return r_.vec3_of(an, what);
    };
    auto one_axis = [&]() {
      if (t.get("axes")) r_.fail(r_.loc(*t.get("axes")), fmt::format("{}: a {} joint has one 'axis'", where, kind));
      j.axes.push_back(axis_node(r_.need(t, "axis", where, j.loc), where + " axis"));
    };
    auto no_axis = [&]() {
      for (const char* key : {"axis", "axes"})
        if (const toml::node* k = t.get(key)) r_.fail(r_.loc(*k), fmt::format("{}: a {} joint takes no '{}'", where, kind, key));
    };
    auto euler = [&]() {
      const toml::node* rn = t.get("rotation");
      std::string seq = rn ? r_.string_of(*rn, where + " rotation") : "quaternion";
      SourceLoc at = rn ? r_.loc(*rn) : j.loc;
      if (seq == "quaternion")
        r_.fail(at, fmt::format("{}: quaternion rotations are not supported yet; give an Euler sequence such as rotation = \"ZYX\" "
                                "(about Z, then the new Y, then the newest X; singular where the middle angle is ±90°)", where));
      bool ok = seq.size() == 3 && seq[0] != seq[1] && seq[1] != seq[2];
      for (char c : seq) ok = ok && (c == 'X' || c == 'Y' || c == 'Z');
      if (!ok) r_.fail(at, fmt::format("{}: rotation must be an Euler sequence of three of X, Y, Z with no axis twice in a row, such as \"ZYX\" or \"ZXZ\" (got '{}')", where, seq));
      j.rotation = seq;
      for (char c : seq) j.axes.push_back(axis_text(Axis{c - 'X', 1}, at));
    };
    if (t.get("rotation") && j.kind != JointKind::spherical && j.kind != JointKind::free)
      r_.fail(r_.loc(*t.get("rotation")), fmt::format("{}: 'rotation' is for spherical and free joints", where));
    size_t n_coordinates = 0;
    switch (j.kind) {
      case JointKind::revolute:
      case JointKind::prismatic: one_axis(), n_coordinates = 1; break;
      case JointKind::cylindrical: one_axis(), j.axes.push_back(j.axes[0]), n_coordinates = 2; break;
      case JointKind::universal: {
        if (t.get("axis")) r_.fail(r_.loc(*t.get("axis")), where + ": a universal joint has two 'axes' (the second in the axes the first rotation leaves)");
        const toml::node& an = r_.need(t, "axes", where, j.loc);
        const toml::array* aa = an.as_array();
        if (!aa || aa->size() != 2) r_.fail(r_.loc(an), where + ": 'axes' must be two axes");
        for (size_t i = 0; i < 2; ++i) j.axes.push_back(axis_node(*aa->get(i), fmt::format("{} axes[{}]", where, i)));
        n_coordinates = 2;
        break;
      }
      case JointKind::spherical: no_axis(), euler(), n_coordinates = 3; break;
      case JointKind::free:
        no_axis();
        for (int i = 0; i < 3; ++i) j.axes.push_back(axis_text(Axis{i, 1}, j.loc));
        euler();
        n_coordinates = 6;
        break;
      case JointKind::planar: {
        no_axis();
        if (!m_.plane_normal) r_.fail(r_.loc(kn), where + ": a planar joint needs [model] plane");
        int nz = m_.plane_normal->index;
        j.axes.push_back(axis_text(Axis{(nz + 1) % 3, 1}, j.loc));
        j.axes.push_back(axis_text(Axis{(nz + 2) % 3, 1}, j.loc));
        j.axes.push_back(axis_text(*m_.plane_normal, j.loc));
        n_coordinates = 3;
        break;
      }
      case JointKind::fixed: no_axis(), n_coordinates = 0; break;
    }

    if (const toml::node* an = t.get("angle")) {
      std::string s = r_.string_of(*an, where + " angle");
      if (s == "absolute") j.absolute = true;
      else if (s != "relative") r_.fail(r_.loc(*an), fmt::format("{}: angle must be \"absolute\" or \"relative\" (got '{}')", where, s));
      if (j.absolute && (!m_.plane_normal || (j.kind != JointKind::revolute && j.kind != JointKind::planar)))
        r_.fail(r_.loc(*an), where + ": an absolute angle is for revolute and planar joints of a planar model ([model] plane)");
    }

    const toml::node* cn = t.get("coordinates");
    if (n_coordinates == 0 && cn) r_.fail(r_.loc(*cn), where + ": a fixed joint has no coordinates");
    if (n_coordinates > 0) {
      const toml::node& c = r_.need(t, "coordinates", where, j.loc);
      const toml::array* ca = c.as_array();
      if (!ca || ca->size() != n_coordinates)
        r_.fail(r_.loc(c), fmt::format("{}: a {} joint has {} coordinate{}{}", where, kind, n_coordinates, n_coordinates == 1 ? "" : "s",
                                       j.kind == JointKind::free        ? " (3 translations, then the 3 Euler angles)"
                                       : j.kind == JointKind::cylindrical ? " (the translation, then the rotation)"
                                       : j.kind == JointKind::planar      ? " (2 translations in the plane, then the rotation)"
                                                                          : ""));
      for (const toml::node& cc : *ca) {
        std::string name = r_.string_of(cc, where + " coordinate");
        SourceLoc at = r_.loc(cc);
        at.column += 1;
        bool known = false;
        for (const auto& co : m_.coordinates) known = known || co.name == name;
        if (!known) r_.fail(at, fmt::format("{}: '{}' is not a coordinate (declare it in [coordinates])", where, name));
        auto [it, fresh] = used.emplace(name, at);
        if (!fresh) r_.fail(at, fmt::format("{}: coordinate '{}' already moves a joint (line {})", where, name, it->second.line));
        j.coordinates.push_back(name);
        j.coordinate_locs.push_back(at);
      }
    }
    if (m_.plane_normal) {  // a planar model moves in its plane only
      bool in_plane = j.kind == JointKind::revolute || j.kind == JointKind::prismatic || j.kind == JointKind::planar || j.kind == JointKind::fixed;
      if (!in_plane)
        r_.fail(r_.loc(kn), fmt::format("{}: a planar model's joints are revolute (about the plane's normal), prismatic (in the plane), planar or fixed", where));
    }
    m_.joints.push_back(std::move(j));
  }
  for (const auto& c : m_.coordinates)
    if (!used.count(c.name)) r_.fail(c.loc, fmt::format("coordinate '{}' moves no joint (name it in a joint's coordinates)", c.name));
  check_joint_tree();
}

// Every body is the child of one joint, and its chain of parents reaches the ground.
void ModelBuilder::check_joint_tree() {
  std::map<std::string, const Joint*> parent_joint;
  for (const auto& j : m_.joints) {
    auto [it, fresh] = parent_joint.emplace(j.points[1].body, &j);
    if (!fresh)
      r_.fail(j.loc, fmt::format("joint '{}': body '{}' is already the child of joint '{}'; a body has one parent joint "
                                 "(closed loops are not supported yet)", j.name, j.points[1].body, it->second->name));
  }
  for (const auto& b : m_.bodies)
    if (!parent_joint.count(b.name))
      r_.fail(b.loc, fmt::format("body '{}' is the child of no joint (join it to the ground or to another body by a [[joints]] entry)", b.name));
  for (const auto& b : m_.bodies) {
    std::set<std::string> seen;
    for (std::string at = b.name; at != "ground"; at = parent_joint.at(at)->points[0].body)
      if (!seen.insert(at).second)
        r_.fail(parent_joint.at(b.name)->loc, fmt::format("joint '{}': the joints from body '{}' form a loop that never reaches the ground",
                                                           parent_joint.at(b.name)->name, b.name));
  }
}

}  // namespace detail
}  // namespace eomc
