// The large-motion derivation in one place.
#include "derive/multibody_derivation.hpp"

#include <fmt/format.h>

namespace eomc {

std::unique_ptr<MultibodyDerivation> derive_multibody(const SymbolTable& symbols, const Kinematics& bodies) {
  auto d = std::make_unique<MultibodyDerivation>();
  d->kinematics = std::make_unique<MultibodyKinematics>(symbols, bodies);
  d->trig = std::make_unique<TrigForms>(symbols, d->kinematics->is_angle());
  d->lagrange = multibody_lagrange(*d->kinematics, *d->trig, &d->energy);
  d->newton = multibody_newton_euler(*d->kinematics, *d->trig);
  d->equations = multibody_equations(symbols, *d);
  return d;
}

MultibodyEquations multibody_equations(const SymbolTable& sy, const MultibodyDerivation& d) {
  const Model& m = sy.model();
  const MultibodySystem& s = d.lagrange;
  const TrigForms& trig = *d.trig;
  const unsigned n = static_cast<unsigned>(sy.n_coordinates());
  MultibodyEquations eq;
  eq.model_name = m.name;
  eq.q = sy.coordinates();
  eq.qd = sy.rates();
  eq.qdd = sy.accelerations();
  eq.coordinate_names = sy.coordinate_names();
  for (size_t i = 0; i < sy.n_load_inputs(); ++i) {
    eq.inputs.push_back(sy.loads()[i]);
    eq.input_names.push_back(sy.load_names()[i]);
  }
  const GiNaC::exmap values = sy.parameter_values();
  for (const auto& p : m.parameters) {
    eq.parameters.push_back(sy.named(p.name));
    eq.parameter_names.push_back(p.name);
    eq.parameter_values.push_back(GiNaC::ex_to<GiNaC::numeric>(values.at(sy.named(p.name))).to_double());
  }
  for (const auto& dp : m.derived) eq.derived.emplace_back(sy.named(dp.name), sy.derived_definitions().at(sy.named(dp.name)));
  eq.is_angle = trig.is_angle();

  eq.M = GiNaC::matrix(n, n);
  eq.f = GiNaC::matrix(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    for (unsigned j = 0; j < n; ++j) eq.M(i, j) = trig.reduced(s.M(i, j));
    eq.f(i, 0) = trig.reduced(s.velocity(i, 0)) + trig.reduced(s.gravity(i, 0));
  }
  GiNaC::exmap tensions;  // the Newton-Euler reactions' tension symbols -> the tension laws
  // The potential from the reference configuration (q = 0), where it is zero.
  GiNaC::exmap reference;
  for (const auto& q : eq.q) reference[q] = 0;
  GiNaC::ex V = d.energy.V - d.energy.V.subs(reference, GiNaC::subs_options::no_pattern);
  for (size_t e = 0; e < m.elements.size(); ++e) {
    const Element& el = m.elements[e];
    const Spring& sp = std::get<Spring>(el.kind);
    Vec3 a = d.kinematics->point_position(sp.ends[0]), b = d.kinematics->point_position(sp.ends[1]);
    GiNaC::ex L2 = 0;
    for (int i = 0; i < 3; ++i) L2 += GiNaC::pow(b[i] - a[i], 2);
    GiNaC::ex L = GiNaC::sqrt(trig.reduced(L2));
    GiNaC::ex LLdot = 0;  // L L' = (L dL/dq) . q'
    std::vector<GiNaC::ex> col(n);
    for (unsigned i = 0; i < n; ++i) {
      col[i] = trig.reduced(s.elements[e].column(i, 0));
      LLdot += col[i] * sy.v(i);
    }
    GiNaC::ex T = spring_stiffness(sy, el, sp) * (L - free_length(*d.kinematics, el, sp)) + spring_damping(sy, el, sp) * LLdot / L;
    for (unsigned i = 0; i < n; ++i) eq.f(i, 0) = eq.f(i, 0) - T * col[i] / L;
    tensions[d.newton.tensions[e]] = T;
    eq.outputs.push_back({el.name + ".length", L});
    eq.outputs.push_back({el.name + ".tension", T});
  }
  for (const auto& l : s.loads)
    for (unsigned i = 0; i < n; ++i) eq.f(i, 0) = eq.f(i, 0) + trig.reduced(l.column(i, 0));

  for (const auto& b : d.kinematics->bodies())
    for (int i = 0; i < 3; ++i) eq.outputs.push_back({fmt::format("{}.{}", b.name, "xyz"[i]), trig.reduced(b.r[i])});
  eq.outputs.push_back({"energy.kinetic", d.energy.T});
  eq.outputs.push_back({"energy.potential", V});
  eq.outputs.push_back({"energy.total", d.energy.T + V});
  for (const auto& r : d.newton.reactions)
    for (int i = 0; i < 3; ++i) eq.outputs.push_back({fmt::format("{}.F{}", r.joint, "XYZ"[i]), r.force[i].subs(tensions, GiNaC::subs_options::no_pattern)});
  for (const auto& r : d.newton.reactions)
    for (int i = 0; i < 3; ++i) eq.outputs.push_back({fmt::format("{}.M{}", r.joint, "XYZ"[i]), r.moment[i].subs(tensions, GiNaC::subs_options::no_pattern)});
  return eq;
}

}  // namespace eomc
