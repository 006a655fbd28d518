// The Lagrange route of eomc, from energies to M, C, K and input matrices.
#include "derive/lagrange_route.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "derive/linear_form.hpp"
#include "derive/system_columns.hpp"
#include "model/model_error.hpp"

namespace eomc {

namespace {

using GiNaC::ex;

// The motion symbols a deflection may contain: coordinates, plus road inputs where a ground
// end moves.
std::vector<GiNaC::symbol> with_road(const SymbolTable& s) {
  std::vector<GiNaC::symbol> v = s.coordinates();
  v.insert(v.end(), s.road().begin(), s.road().end());
  return v;
}

const char* axis_letter(int i) { return i == 0 ? "X" : i == 1 ? "Y" : "Z"; }

struct EnergyBuilder {
  const SymbolTable& sym;
  const Kinematics& kin;
  Energies out{0, 0, 0, {}, {}};
  // Looked up where a symbol stands, not asked of every expression (large models).
  SymbolIndex coordinates{sym.coordinates()}, motion{with_road(sym)}, load_inputs{sym.loads()};

  EnergyPart& begin(const char* kind, const std::string& name, const SourceLoc& loc) {
    out.parts.push_back(EnergyPart{kind, name, loc, 0, 0, 0, std::vector<ex>(sym.n_coordinates(), ex(0))});
    return out.parts.back();
  }

  ex parse_param(const ExprText& e, const std::string& what) const {
    return sym.parse(e, scope_parameters, what);
  }

  // A linear form in the coordinates: explicit text if given, else `from_points`.
  ex deflection(const std::optional<ExprText>& text, const ex& from_points, const std::string& what,
                const SourceLoc& element_loc) const {
    if (!text) {
      require_linear_form(from_points, coordinates, element_loc, what);
      return from_points;
    }
    ex e = sym.parse(*text, scope_parameters | scope_coordinates, what);
    require_linear_form(e, coordinates, text->loc, what);
    return e;
  }

  void kinetic() {
    for (const Body& b : sym.model().bodies) {
      EnergyPart& part = begin("body", b.name, b.loc);
      const auto& bm = kin.body(b.name);
      ex vel2 = 0;
      for (int i = 0; i < 3; ++i) vel2 += GiNaC::pow(sym.rate_of(bm.translation[i]), 2);
      GiNaC::matrix w(3, 1);
      for (int i = 0; i < 3; ++i) w(i, 0) = sym.rate_of(bm.rotation[i]);
      ex rot = (w.transpose().mul(bm.inertia).mul(w))(0, 0);
      part.T += GiNaC::numeric(1, 2) * (bm.mass * vel2 + rot);
    }
  }

  void spring(const Element& e, const Spring& s) {
    EnergyPart& part = begin("element", e.name, e.loc);
    std::string who = fmt::format("element '{}'", e.name);
    ex elong = spring_elongation(sym, kin, e, s);
    if (s.nonlinear()) {
      // The tension T of a force law does the virtual work -T de: Q_r = -T de/dq_r.
      ex T = sym.element_force(e.name);
      const int sense = s.law ? s.law->orientation : 1;  // the extension is sense * elong
      for (size_t r = 0; r < sym.n_coordinates(); ++r) part.Q[r] += -T * sense * linear_coefficient(elong, sym.x(r));
      return;
    }
    ex k = parse_param(s.stiffness, who + " stiffness");
    part.V += GiNaC::numeric(1, 2) * k * GiNaC::pow(elong, 2);
    if (s.damping) {
      ex c = parse_param(*s.damping, who + " damping");
      part.F += GiNaC::numeric(1, 2) * c * GiNaC::pow(sym.rate_of(elong), 2);
    }
  }

  void beam(const Element& e, const Beam& b) {
    EnergyPart& part = begin("element", e.name, e.loc);
    std::string who = fmt::format("element '{}'", e.name);
    ex L = parse_param(b.length, who + " length");
    ex EI = parse_param(b.EI, who + " EI");
    Vec3 axis = axis_vector(b.axis);
    // Geometric tip motion relative to the root's rigid extension by L along the axis.
    const Kinematics::RelativeMotion geo = kin.section_tip_motion(b.root, b.tip, b.axis, L);
    Vec3 du, dphi;
    for (int i = 0; i < 3; ++i) {
      std::optional<ExprText> tu, tr;
      if (b.tip_displacement) tu = (*b.tip_displacement)[i];
      if (b.tip_rotation) tr = (*b.tip_rotation)[i];
      du[i] = deflection(tu, geo.displacement[i], fmt::format("{} tip displacement along {}", who, axis_letter(i)), e.loc);
      dphi[i] = deflection(tr, geo.rotation[i], fmt::format("{} tip rotation about {}", who, axis_letter(i)), e.loc);
    }
    ex axial = dot(du, axis).expand();
    if (!axial.is_zero()) {
      SourceLoc at = b.tip_displacement ? (*b.tip_displacement)[b.axis.index].loc : e.loc;
      throw ModelError(at, fmt::format("{} is axially rigid, but its tip moves along the axis by '{}'", who, to_text(axial)));
    }
    // Bending in the two planes containing the axis (Appendix B, B12).
    for (int j = 0; j < 3; ++j) {
      if (j == b.axis.index) continue;
      Vec3 d{0, 0, 0};
      d[j] = 1;
      ex w = du[j];
      ex slope = dot(dphi, cross(axis, d));
      part.V += 6 * EI / GiNaC::pow(L, 3) * GiNaC::pow(w, 2) - 6 * EI / GiNaC::pow(L, 2) * w * slope +
               2 * EI / L * GiNaC::pow(slope, 2);
    }
    if (b.JG) {
      ex JG = parse_param(*b.JG, who + " JG");
      part.V += GiNaC::numeric(1, 2) * JG / L * GiNaC::pow(dot(dphi, axis), 2);
    }
  }

  void torsion(const Element& e, const Torsion& t) {
    EnergyPart& part = begin("element", e.name, e.loc);
    std::string who = fmt::format("element '{}'", e.name);
    ex geometric = 0;
    if (t.bodies) {
      Vec3 axis = axis_vector(*t.axis);
      geometric = dot(kin.rotation((*t.bodies)[1]), axis) - dot(kin.rotation((*t.bodies)[0]), axis);
    }
    ex twist = deflection(t.twist, geometric, who + " twist", e.loc);
    ex k = torsion_stiffness(sym, t, who);
    part.V += GiNaC::numeric(1, 2) * k * GiNaC::pow(twist, 2);
    if (t.damping) {
      ex c = parse_param(*t.damping, who + " damping");
      part.F += GiNaC::numeric(1, 2) * c * GiNaC::pow(sym.rate_of(twist), 2);
    }
  }

  void beam2(const Element& e, const Beam2& b) {
    EnergyPart& part = begin("element", e.name, e.loc);
    std::string who = fmt::format("element '{}'", e.name);
    GiNaC::matrix d(4, 1);
    for (int i = 0; i < 4; ++i) {
      d(i, 0) = sym.parse(b.dofs[i], scope_parameters | scope_coordinates, fmt::format("{} dofs[{}]", who, i));
      require_linear_form(d(i, 0), coordinates, b.dofs[i].loc, fmt::format("{} dofs[{}]", who, i));
    }
    GiNaC::matrix K = beam2_stiffness(sym, b, who);
    part.V += GiNaC::numeric(1, 2) * (d.transpose().mul(K).mul(d))(0, 0);
  }

  // The weight m g of every body at its G, by virtual work (the potential -m g.u_G).
  void weights() {
    if (!sym.has_gravity()) return;
    Vec3 g;
    for (int i = 0; i < 3; ++i)
      g[i] = sym.parse((*sym.model().gravity)[i], scope_parameters, fmt::format("[model] gravity along {}", axis_letter(i)));
    for (const Body& b : sym.model().bodies) {
      EnergyPart& part = begin("body", b.name + " (weight)", b.loc);
      const auto& bm = kin.body(b.name);
      for (size_t r = 0; r < sym.n_coordinates(); ++r)
        for (int i = 0; i < 3; ++i) part.Q[r] += sym.gravity() * bm.mass * g[i] * linear_coefficient(bm.translation[i], sym.x(r));
    }
  }

  void loads() {
    for (const Load& l : sym.model().loads) {
      EnergyPart& part = begin("load", l.name, l.loc);
      std::string who = fmt::format("load '{}'", l.name);
      Vec3 u = kin.displacement(l.point);
      for (int i = 0; i < 3; ++i) {
        std::string wf = fmt::format("{} force along {}", who, axis_letter(i));
        ex f = sym.parse(l.force[i], scope_parameters | scope_load_inputs, wf);
        if (!f.is_zero()) require_linear_form(f, load_inputs, l.force[i].loc, wf);
        std::optional<ExprText> tu;
        if (l.displacement) tu = (*l.displacement)[i];
        ex ui = deflection(tu, u[i], fmt::format("{} displacement along {}", who, axis_letter(i)), l.loc);
        for (const auto& [r, c] : linear_coefficients(ui, coordinates)) part.Q[r] += f * c;
      }
      if (!l.moment) continue;
      // A couple works on the body's rotation.
      Vec3 th = kin.rotation(l.point.body);
      for (int i = 0; i < 3; ++i) {
        std::string wm = fmt::format("{} moment about {}", who, axis_letter(i));
        ex mo = sym.parse((*l.moment)[i], scope_parameters | scope_load_inputs, wm);
        if (!mo.is_zero()) require_linear_form(mo, load_inputs, (*l.moment)[i].loc, wm);
        for (const auto& [r, c] : linear_coefficients(th[i], coordinates)) part.Q[r] += mo * c;
      }
    }
  }
};

}  // namespace

GiNaC::ex spring_elongation(const SymbolTable& sym, const Kinematics& kin, const Element& e, const Spring& s) {
  std::string who = fmt::format("element '{}'", e.name);
  Vec3 d = axis_vector(s.direction);
  ex geometric = dot(kin.displacement(s.ends[1]), d) - dot(kin.displacement(s.ends[0]), d);
  ex elong;
  if (!s.deflection) {
    require_linear_form(geometric, sym.coordinates(), e.loc, who + " deflection");
    elong = geometric;
  } else {
    elong = sym.parse(*s.deflection, scope_parameters | scope_coordinates, who + " deflection");
    require_linear_form(elong, sym.coordinates(), s.deflection->loc, who + " deflection");
  }
  if (s.input) {
    // The ground end moves by the input along the direction.
    ex y = sym.road_input(*s.input);
    elong += s.ends[0].is_ground() ? -y : y;
  }
  require_linear_form(elong, with_road(sym), e.loc, who + " elongation");
  return elong;
}

GiNaC::ex torsion_stiffness(const SymbolTable& sym, const Torsion& t, const std::string& who) {
  if (t.stiffness) return sym.parse(*t.stiffness, scope_parameters, who + " stiffness");
  return sym.parse(*t.JG, scope_parameters, who + " JG") / sym.parse(*t.length, scope_parameters, who + " length");
}

GiNaC::matrix beam2_stiffness(const SymbolTable& sym, const Beam2& b, const std::string& who) {
  ex L = sym.parse(b.length, scope_parameters, who + " length");
  ex EI = sym.parse(b.EI, scope_parameters, who + " EI");
  ex beta = b.shear ? sym.parse(*b.shear, scope_parameters, who + " shear") : ex(0);
  ex N = 1 + 4 * beta, A = 1 + beta, B = 1 - 2 * beta;
  GiNaC::matrix K{{12, -6 * L, -12, -6 * L},
                  {-6 * L, 4 * A * L * L, 6 * L, 2 * B * L * L},
                  {-12, 6 * L, 12, 6 * L},
                  {-6 * L, 2 * B * L * L, 6 * L, 4 * A * L * L}};
  return K.mul_scalar(EI / (GiNaC::pow(L, 3) * N));
}

Energies lagrange_energies(const SymbolTable& symbols, const Kinematics& kin) {
  EnergyBuilder b{symbols, kin};
  b.kinetic();
  for (const Element& e : symbols.model().elements) {
    if (auto s = std::get_if<Spring>(&e.kind)) b.spring(e, *s);
    else if (auto be = std::get_if<Beam>(&e.kind)) b.beam(e, *be);
    else if (auto t = std::get_if<Torsion>(&e.kind)) b.torsion(e, *t);
    else if (auto b2 = std::get_if<Beam2>(&e.kind)) b.beam2(e, *b2);
  }
  b.weights();
  b.loads();
  Energies& en = b.out;
  // One sum of all parts' terms each (adding part by part would rebuild a growing sum).
  GiNaC::exvector T, V, F;
  std::vector<GiNaC::exvector> Q(symbols.n_coordinates());
  for (auto& p : en.parts) {
    p.T = p.T.expand();
    p.V = p.V.expand();
    p.F = p.F.expand();
    T.push_back(p.T);
    V.push_back(p.V);
    F.push_back(p.F);
    for (size_t r = 0; r < p.Q.size(); ++r)
      if (!p.Q[r].is_zero()) {
        p.Q[r] = p.Q[r].expand();
        Q[r].push_back(p.Q[r]);
      }
  }
  en.T = GiNaC::add(T);
  en.V = GiNaC::add(V);
  en.F = GiNaC::add(F);
  en.Q.assign(symbols.n_coordinates(), 0);
  for (size_t r = 0; r < en.Q.size(); ++r) en.Q[r] = GiNaC::add(Q[r]);
  return std::move(en);  // en is the builder's: move, not copy, its parts
}

LinearSystem lagrange_equations(const SymbolTable& s, const Energies& en) {
  return lagrange_equations(s, en.T, en.V, en.F, en.Q);
}

LinearSystem lagrange_equations(const SymbolTable& s, const ex& T, const ex& V, const ex& F, const std::vector<ex>& Q) {
  const size_t n = s.n_coordinates();
  LinearSystem sys = zero_system("Lagrange", s.coordinate_names(), s.road_names(), s.load_names());
  // Coordinate r's equation needs only the energy terms that contain x_r or x_r': each term
  // is filed once under the coordinates it contains, so a part touches only its own few rows.
  const SymbolIndex rates(s.rates()), coordinates(s.coordinates());
  std::vector<GiNaC::exvector> T_r(n), V_r(n), F_r(n);
  auto file = [&](const ex& energy, std::vector<GiNaC::exvector>& into) {
    for (const ex& t : terms_of(energy)) {
      std::vector<size_t> rows = rates.present_in(t);
      for (size_t r : coordinates.present_in(t)) rows.push_back(r);
      std::sort(rows.begin(), rows.end());
      rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
      for (size_t r : rows) into[r].push_back(t);
    }
  };
  file(T.expand(), T_r);
  file(V.expand(), V_r);
  file(F.expand(), F_r);
  SystemColumns columns(s, sys);
  for (size_t r = 0; r < n; ++r) {
    const ex Tr = GiNaC::add(T_r[r]), Vr = GiNaC::add(V_r[r]), Fr = GiNaC::add(F_r[r]);
    // d/dt of a function of q and q': chain rule through q' -> q'' and q -> q'.
    ex p = Tr.diff(s.v(r));
    GiNaC::exvector dpdt;
    std::vector<size_t> in_p = rates.present_in(p);
    for (size_t j : coordinates.present_in(p)) in_p.push_back(j);
    std::sort(in_p.begin(), in_p.end());
    in_p.erase(std::unique(in_p.begin(), in_p.end()), in_p.end());
    for (size_t j : in_p) dpdt.push_back(p.diff(s.v(j)) * s.a(j) + p.diff(s.x(j)) * s.v(j));
    ex eq = (GiNaC::add(dpdt) - Tr.diff(s.x(r)) + Fr.diff(s.v(r)) + Vr.diff(s.x(r)) - Q[r]).expand();
    // The energies were checked to be quadratic forms, so the equation is exactly linear.
    if (!columns.assign(r, eq, 1))
      internal_bug(fmt::format("Lagrange equation {} is not linear: {}", sys.coordinates[r], to_text(eq)));
  }
  return sys;
}

}  // namespace eomc
