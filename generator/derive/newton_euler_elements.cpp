// The Newton-Euler route's element steps: each spring, beam section, torsion element,
// connection and load puts its forces on the bodies at its points, adds its rows (Hooke's law,
// section balance and compliance) to the interaction system and its generalized force to the
// projected system.
#include <algorithm>

#include <fmt/format.h>

#include "derive/lagrange_route.hpp"
#include "derive/linear_form.hpp"
#include "derive/newton_euler_builder.hpp"

namespace eomc::detail {

using GiNaC::ex;

// A road input moving a ground end along the spring's direction.
ex NewtonEulerBuilder::input_motion(const Spring& s) const {
  if (!s.input) return 0;
  ex y = sym_.road_input(*s.input);
  return s.ends[0].is_ground() ? -y : y;
}

// A force law on a written coordinate form (no points): the generalized force law * de/dq,
// shared with the Lagrange route; no system of interaction forces can be formed then.
void NewtonEulerBuilder::shared_force(const std::string& name, const ex& form, const ex& law) {
  out_.full_system = false;
  std::vector<ex> Q(n_, 0);
  for (const auto& [i, c] : linear_coefficients(form, coordinates_)) Q[i] = law * c;
  add_part("element", name, Q);
}

void NewtonEulerBuilder::spring(const Element& e, const Spring& s) {
  std::string who = fmt::format("element '{}'", e.name);
  ex k = sym_.parse(s.stiffness, scope_parameters, who + " stiffness");
  ex c = s.damping ? sym_.parse(*s.damping, scope_parameters, who + " damping") : ex(0);
  if (s.nonlinear()) {
    // A force law (loader: always with ends): its tension T pulls the second end back along d.
    // With positive = "compression" the extension runs against d: the tension pushes instead.
    ex T = (s.law ? s.law->orientation : 1) * sym_.element_force(e.name);
    ex f = unknown(e.name);
    rows_.push_back({fmt::format("force law of element '{}'", e.name), f + T});
    std::vector<ex> Q(n_, 0);
    Vec3 d = axis_vector(s.direction);
    for (int end = 0; end < 2; ++end) {
      const PointRef& p = s.ends[end];
      if (p.is_ground()) continue;
      Vec3 r = kin_.position(p);
      loads_[p.body].at(r, scale(end == 1 ? f : -f, d));
      accumulate(Q, generalized(p.body, r, scale(end == 1 ? -T : T, d), {0, 0, 0}));
    }
    add_part("element", e.name, Q);
    return;
  }
  if (!s.has_ends) {
    ex elong = sym_.parse(*s.deflection, scope_parameters | scope_coordinates, who + " deflection") + input_motion(s);
    shared_force(e.name, elong, -k * elong - c * sym_.rate_of(elong));
    return;
  }
  Vec3 d = axis_vector(s.direction);
  ex elong = dot(kin_.displacement(s.ends[1]), d) - dot(kin_.displacement(s.ends[0]), d) + input_motion(s);
  // Hooke's law (thesis eq 78): force on the second end's body along d.
  ex law = -k * elong - c * sym_.rate_of(elong);
  ex f = unknown(e.name);
  rows_.push_back({fmt::format("Hooke's law of element '{}'", e.name), f - law});
  std::vector<ex> Q(n_, 0);
  for (int end = 0; end < 2; ++end) {
    const PointRef& p = s.ends[end];
    if (p.is_ground()) continue;
    Vec3 r = kin_.position(p);
    Vec3 on_body = scale(end == 1 ? f : -f, d);
    loads_[p.body].at(r, on_body);
    accumulate(Q, generalized(p.body, r, scale(end == 1 ? law : -law, d), {0, 0, 0}));
  }
  add_part("element", e.name, Q);
}

// A massless beam section between two points (thesis eqs 2-7 and 57-77): its end loads are
// interaction unknowns held by its static balance and its compliance; its generalized force
// is that of the elastic tip load and the root load that balances it.
void NewtonEulerBuilder::beam(const Element& e, const Beam& b) {
  SectionGeometry g = section_geometry(e, b);
  SectionEndLoads s = section_end_unknowns(e.name);
  hold_section_axially(e.name, b, g, s);
  put_section_loads_on_bodies(b, g, s);
  section_balance_rows(e.name, g, s);
  auto [elastic_tipF, elastic_tipM] = section_compliance_rows(e.name, g, s, b.axis.index);
  // Root loads by the section's static balance; the axial force is a reaction (no work).
  Vec3 elastic_rootF = neg(elastic_tipF);
  Vec3 elastic_rootM = add(neg(elastic_tipM), neg(cross(g.span, elastic_tipF)));
  std::vector<ex> Q = generalized(b.tip.body, g.tip_r, elastic_tipF, elastic_tipM);
  accumulate(Q, generalized(b.root.body, g.root_r, elastic_rootF, elastic_rootM));
  add_part("element", e.name, Q);
}

NewtonEulerBuilder::SectionGeometry NewtonEulerBuilder::section_geometry(const Element& e, const Beam& b) {
  std::string who = fmt::format("element '{}'", e.name);
  SectionGeometry g;
  g.L = sym_.parse(b.length, scope_parameters, who + " length");
  g.EI = sym_.parse(b.EI, scope_parameters, who + " EI");
  if (b.JG) g.JG = sym_.parse(*b.JG, scope_parameters, who + " JG");
  g.axis = axis_vector(b.axis);
  g.span = scale(g.L, g.axis);
  g.root_r = kin_.position(b.root);
  g.tip_r = kin_.position(b.tip);
  const Kinematics::RelativeMotion rel = kin_.section_tip_motion(b.root, b.tip, b.axis, g.L);
  g.du = rel.displacement;
  g.dphi = rel.rotation;
  // The section is axially rigid: body motions that stretch it would make its axial force work.
  ex axial = sym_.without_derived(dot(g.du, g.axis)).expand();
  if (!axial.is_zero()) out_.working_reactions.push_back({e.name, "axial", axial, e.loc});
  return g;
}

NewtonEulerBuilder::SectionEndLoads NewtonEulerBuilder::section_end_unknowns(const std::string& name) {
  SectionEndLoads s;
  for (int i = 0; i < 3; ++i) {
    s.tipF[i] = unknown(fmt::format("{}.tip.F{}", name, axis_letter(i)));
    s.tipM[i] = unknown(fmt::format("{}.tip.M{}", name, axis_letter(i)));
    s.rootF[i] = unknown(fmt::format("{}.root.F{}", name, axis_letter(i)));
    s.rootM[i] = unknown(fmt::format("{}.root.M{}", name, axis_letter(i)));
  }
  return s;
}

// The axially rigid direction is held at both ends by the section's axial force. If neither
// end can move along the axis at all, that force is internal to a structure held on both
// sides (statically indeterminate): the ends are guided instead and the force is set to its
// stress-free value, zero.
void NewtonEulerBuilder::hold_section_axially(const std::string& name, const Beam& b, const SectionGeometry& g,
                                              const SectionEndLoads& s) {
  ex tip_axial = sym_.without_derived(dot(kin_.displacement(b.tip), g.axis)).expand();
  ex root_axial = sym_.without_derived(dot(kin_.displacement(b.root), g.axis)).expand();
  if (tip_axial.is_zero() && root_axial.is_zero()) {
    rows_.push_back({fmt::format("axial force of section '{}' (both ends fixed along its axis)", name), dot(s.tipF, g.axis)});
  } else {
    held_[b.tip.body].insert(b.axis.index);
    if (!b.root.is_ground()) held_[b.root.body].insert(b.axis.index);
  }
}

void NewtonEulerBuilder::put_section_loads_on_bodies(const Beam& b, const SectionGeometry& g, const SectionEndLoads& s) {
  if (!b.root.is_ground()) {
    loads_[b.root.body].at(g.root_r, s.rootF);
    loads_[b.root.body].couple(s.rootM);
  }
  loads_[b.tip.body].at(g.tip_r, s.tipF);
  loads_[b.tip.body].couple(s.tipM);
}

// Static balance of the massless section (thesis eqs 2-7): the section carries -F, -M.
void NewtonEulerBuilder::section_balance_rows(const std::string& name, const SectionGeometry& g, const SectionEndLoads& s) {
  Vec3 moment_about_root = add(add(neg(s.rootM), neg(s.tipM)), cross(g.span, neg(s.tipF)));
  for (int i = 0; i < 3; ++i)
    rows_.push_back({fmt::format("force balance of massless section '{}' along {}", name, axis_letter(i)), -s.rootF[i] - s.tipF[i]});
  for (int i = 0; i < 3; ++i)
    rows_.push_back({fmt::format("moment balance of massless section '{}' about {}", name, axis_letter(i)), moment_about_root[i]});
}

// Compliance (thesis eqs 57-77, Appendix B1-B2): for each bending plane, the tip deflection
// and slope from the load on the section's tip, -tipF and -tipM; the twist from the torque.
// Returns the elastic load on the tip body in solved form, -(stiffness)(deflection, slope).
std::pair<Vec3, Vec3> NewtonEulerBuilder::section_compliance_rows(const std::string& name, const SectionGeometry& g,
                                                                  const SectionEndLoads& s, int axis_index) {
  const ex& L = g.L;
  GiNaC::matrix compliance{{GiNaC::pow(L, 3) / (3 * g.EI), GiNaC::pow(L, 2) / (2 * g.EI)},
                           {GiNaC::pow(L, 2) / (2 * g.EI), L / g.EI}};
  GiNaC::matrix stiffness = compliance.inverse();  // exact Gauss-Jordan of the 2x2 block
  Vec3 elastic_tipF{0, 0, 0}, elastic_tipM{0, 0, 0};
  for (int j = 0; j < 3; ++j) {
    if (j == axis_index) continue;
    Vec3 d = unit(j);
    Vec3 a = cross(g.axis, d);
    ex w = g.du[j], slope = dot(g.dphi, a);
    ex Fd = dot(s.tipF, d), Ma = dot(s.tipM, a);
    rows_.push_back({fmt::format("deflection of section '{}' along {}", name, axis_letter(j)),
                     w + compliance(0, 0) * Fd + compliance(0, 1) * Ma});
    rows_.push_back({fmt::format("slope of section '{}' in the {} plane", name, axis_letter(j)),
                     slope + compliance(1, 0) * Fd + compliance(1, 1) * Ma});
    ex f = -(stiffness(0, 0) * w + stiffness(0, 1) * slope);
    ex m = -(stiffness(1, 0) * w + stiffness(1, 1) * slope);
    elastic_tipF = add(elastic_tipF, scale(f.normal(), d));
    elastic_tipM = add(elastic_tipM, scale(m.normal(), a));
  }
  if (g.JG) {
    ex twist = dot(g.dphi, g.axis);
    rows_.push_back({fmt::format("twist of section '{}' (eq 73)", name), twist + L / *g.JG * dot(s.tipM, g.axis)});
    elastic_tipM = add(elastic_tipM, scale(-*g.JG / L * twist, g.axis));
  }
  return {elastic_tipF, elastic_tipM};
}

void NewtonEulerBuilder::torsion(const Element& e, const Torsion& t) {
  std::string who = fmt::format("element '{}'", e.name);
  ex k = torsion_stiffness(sym_, t, who);
  ex c = t.damping ? sym_.parse(*t.damping, scope_parameters, who + " damping") : ex(0);
  if (!t.bodies) {
    // Only the written twist is known (e.g. between a body and a massless joint).
    ex twist = sym_.parse(*t.twist, scope_parameters | scope_coordinates, who + " twist");
    shared_force(e.name, twist, -k * twist - c * sym_.rate_of(twist));
    return;
  }
  Vec3 axis = axis_vector(*t.axis);
  const auto& [A, B] = *t.bodies;
  ex twist = dot(kin_.rotation(B), axis) - dot(kin_.rotation(A), axis);
  ex law = -k * twist - c * sym_.rate_of(twist);
  ex m = unknown(e.name);
  rows_.push_back({fmt::format("Hooke's law of element '{}'", e.name), m - law});
  if (B != "ground") loads_[B].couple(scale(m, axis));
  if (A != "ground") loads_[A].couple(scale(-m, axis));
  std::vector<ex> Q = generalized(B, {0, 0, 0}, {0, 0, 0}, scale(law, axis));
  accumulate(Q, generalized(A, {0, 0, 0}, {0, 0, 0}, scale(-law, axis)));
  add_part("element", e.name, Q);
}

// A beam on explicit end DOFs: its end forces as generalized forces -K d (shared description).
void NewtonEulerBuilder::beam2(const Element& e, const Beam2& b) {
  std::string who = fmt::format("element '{}'", e.name);
  out_.full_system = false;  // written end DOFs, no points
  GiNaC::matrix d(4, 1);
  for (int i = 0; i < 4; ++i) d(i, 0) = sym_.parse(b.dofs[i], scope_parameters | scope_coordinates, fmt::format("{} dofs[{}]", who, i));
  GiNaC::matrix f = beam2_stiffness(sym_, b, who).mul(d).mul_scalar(-1);
  std::vector<ex> Q(n_, 0);
  for (int i = 0; i < 4; ++i)
    for (const auto& [r, c] : linear_coefficients(d(i, 0), coordinates_)) Q[r] += f(i, 0) * c;
  add_part("element", e.name, Q);
}

// A connection: a reaction force or moment in every direction it does not allow, on both
// bodies; a reaction whose direction the body motions move would do work and is reported.
void NewtonEulerBuilder::connection(const Connection& c) {
  static const Dof dofs[6] = {Dof::x, Dof::y, Dof::z, Dof::rx, Dof::ry, Dof::rz};
  static const char* names[6] = {"FX", "FY", "FZ", "MX", "MY", "MZ"};
  const PointRef& pa = c.points[0];
  const PointRef& pb = c.points[1];
  Vec3 du = add(kin_.displacement(pb), neg(kin_.displacement(pa)));
  Vec3 dphi = add(kin_.rotation(pb.body), neg(kin_.rotation(pa.body)));
  for (int k = 0; k < 6; ++k) {
    if (std::find(c.allows.begin(), c.allows.end(), dofs[k]) != c.allows.end()) continue;
    ex R = unknown(c.name + "." + names[k]);
    held_[pa.body].insert(k);
    held_[pb.body].insert(k);
    Vec3 e = scale(R, unit(k % 3));
    ex rel = sym_.without_derived(k < 3 ? du[k] : dphi[k - 3]).expand();
    if (!rel.is_zero()) out_.working_reactions.push_back({c.name, names[k], rel, c.loc});
    if (k < 3) {
      if (!pb.is_ground()) loads_[pb.body].at(kin_.position(pb), e);
      if (!pa.is_ground()) loads_[pa.body].at(kin_.position(pa), neg(e));
    } else {
      if (!pb.is_ground()) loads_[pb.body].couple(e);
      if (!pa.is_ground()) loads_[pa.body].couple(neg(e));
    }
  }
}

// The weight m g of every body, at its G.
void NewtonEulerBuilder::weights() {
  if (!sym_.has_gravity()) return;
  Vec3 g;
  for (int i = 0; i < 3; ++i)
    g[i] = sym_.parse((*sym_.model().gravity)[i], scope_parameters, fmt::format("[model] gravity along {}", axis_letter(i)));
  for (const Body& b : sym_.model().bodies) {
    Vec3 w = scale(sym_.gravity() * kin_.body(b.name).mass, g);
    loads_[b.name].at({0, 0, 0}, w);
    add_part("body", b.name + " (weight)", generalized(b.name, {0, 0, 0}, w, {0, 0, 0}));
  }
}

void NewtonEulerBuilder::load(const Load& l) {
  std::string who = fmt::format("load '{}'", l.name);
  Vec3 f;
  for (int i = 0; i < 3; ++i)
    f[i] = sym_.parse(l.force[i], scope_parameters | scope_load_inputs, fmt::format("{} force along {}", who, axis_letter(i)));
  Vec3 mo{0, 0, 0};
  if (l.moment)
    for (int i = 0; i < 3; ++i)
      mo[i] = sym_.parse((*l.moment)[i], scope_parameters | scope_load_inputs, fmt::format("{} moment about {}", who, axis_letter(i)));
  Vec3 r = kin_.position(l.point);
  loads_[l.point.body].at(r, f);
  loads_[l.point.body].couple(mo);
  add_part("load", l.name, generalized(l.point.body, r, f, mo));
}

}  // namespace eomc::detail
