// The Newton-Euler route of eomc: free-body balances with forces at points, eliminated two ways.
// The builder's steps: the elements put their forces on the bodies (newton_euler_elements.cpp),
// implicit guides hold the directions no motion uses, then every body's balances, the
// interaction system E z = H w and the projected system are written here.
#include "derive/newton_euler_route.hpp"

#include <fmt/format.h>

#include "derive/linear_form.hpp"
#include "derive/newton_euler_builder.hpp"
#include "model/model_error.hpp"

namespace eomc {

namespace detail {

using GiNaC::ex;

const char* axis_letter(int i) { return i == 0 ? "X" : i == 1 ? "Y" : "Z"; }

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(const ex& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
Vec3 neg(const Vec3& a) { return scale(-1, a); }
Vec3 unit(int i) {
  Vec3 v{0, 0, 0};
  v[i] = 1;
  return v;
}

NewtonEulerBuilder::NewtonEulerBuilder(const SymbolTable& s, const Kinematics& k) : sym_(s), kin_(k) {
  for (size_t i = 0; i < s.n_coordinates(); ++i) to_accel_[s.x(i)] = s.a(i);
  n_ = s.n_coordinates();
}

NewtonEulerResult NewtonEulerBuilder::build() {
  const Model& m = sym_.model();
  for (const Body& b : m.bodies) loads_[b.name];
  for (const auto& c : m.coordinates) out_.full_system = out_.full_system && !c.massless;
  // Joints that are bonds may be statically indeterminate (the tram's two frame joints carry
  // six reactions of rank five): the route is the projection, where reactions drop out.
  if (m.reduced_from_bonds) out_.full_system = false;
  for (const Element& e : m.elements) {
    if (auto s = std::get_if<Spring>(&e.kind)) spring(e, *s);
    else if (auto b = std::get_if<Beam>(&e.kind)) beam(e, *b);
    else if (auto t = std::get_if<Torsion>(&e.kind)) torsion(e, *t);
    else if (auto b2 = std::get_if<Beam2>(&e.kind)) beam2(e, *b2);
  }
  for (const Connection& c : m.connections) connection(c);
  for (const Load& l : m.loads) load(l);
  weights();
  guides();
  bodies();
  if (out_.full_system) assemble_interaction_system();
  out_.system = sum_parts();
  return std::move(out_);
}

// An interaction unknown, marked as used by the system.
ex NewtonEulerBuilder::unknown(const std::string& name) {
  used_.insert(name);
  return sym_.interaction(name);
}

// Body directions that the body's motion never uses and no reaction holds: an implicit guide
// to ground carries them (no work: the motion component is identically zero).
void NewtonEulerBuilder::guides() {
  static const char* names[6] = {"FX", "FY", "FZ", "MX", "MY", "MZ"};
  for (const Body& b : sym_.model().bodies) {
    const auto& bm = kin_.body(b.name);
    for (int k = 0; k < 6; ++k) {
      const ex& comp = k < 3 ? bm.translation[k] : bm.rotation[k - 3];
      if (!comp.expand().is_zero() || held_[b.name].count(k)) continue;
      ex R = unknown("guide." + b.name + "." + names[k]);
      if (k < 3) loads_[b.name].at({0, 0, 0}, scale(R, unit(k)));
      else loads_[b.name].couple(scale(R, unit(k - 3)));
    }
  }
}

// Generalized force of a force f at point r of `body` and of a couple m on it (virtual power).
std::vector<ex> NewtonEulerBuilder::generalized(const std::string& body, const Vec3& r, const Vec3& f, const Vec3& m) const {
  std::vector<ex> Q(n_, 0);
  if (body == "ground") return Q;
  Vec3 u = kin_.displacement_at(body, r);
  Vec3 th = kin_.rotation(body);
  for (size_t i = 0; i < n_; ++i) {
    Vec3 du{linear_coefficient(u[0], sym_.x(i)), linear_coefficient(u[1], sym_.x(i)), linear_coefficient(u[2], sym_.x(i))};
    Vec3 dth{linear_coefficient(th[0], sym_.x(i)), linear_coefficient(th[1], sym_.x(i)), linear_coefficient(th[2], sym_.x(i))};
    Q[i] = dot(du, f) + dot(dth, m);
  }
  return Q;
}

void NewtonEulerBuilder::accumulate(std::vector<ex>& into, const std::vector<ex>& q) {
  for (size_t i = 0; i < into.size(); ++i) into[i] += q[i];
}

// Part of the projected system from a generalized force linear in q, q', y, y', F.
LinearSystem NewtonEulerBuilder::from_generalized_force(const std::vector<ex>& Q) const {
  LinearSystem ls = empty_system();
  for (size_t r = 0; r < n_; ++r) {
    ex q = Q[r].expand();
    for (size_t j = 0; j < n_; ++j) {
      ls.K(r, j) = -q.diff(sym_.x(j));
      ls.C(r, j) = -q.diff(sym_.v(j));
    }
    for (size_t k = 0; k < sym_.road().size(); ++k) {
      ls.B_road(r, k) = q.diff(sym_.road()[k]);
      ls.B_road_rate(r, k) = q.diff(sym_.road_rates()[k]);
    }
    for (size_t k = 0; k < sym_.loads().size(); ++k) ls.B_load(r, k) = q.diff(sym_.loads()[k]);
  }
  return ls;
}

LinearSystem NewtonEulerBuilder::empty_system() const {
  return zero_system("Newton-Euler", sym_.coordinate_names(), sym_.road_names(), sym_.load_names());
}

void NewtonEulerBuilder::add_part(const char* kind, const std::string& name, const std::vector<ex>& Q) {
  out_.parts.push_back({kind, name, from_generalized_force(Q)});
}

void NewtonEulerBuilder::bodies() {
  for (const Body& b : sym_.model().bodies) {
    const auto& bm = kin_.body(b.name);
    // Projected inertia: M = sum m Ju^T Ju + Jth^T I Jth.
    LinearSystem part = empty_system();
    GiNaC::matrix Ju(3, n_), Jt(3, n_);
    for (int i = 0; i < 3; ++i)
      for (size_t j = 0; j < n_; ++j) {
        Ju(i, j) = linear_coefficient(bm.translation[i], sym_.x(j));
        Jt(i, j) = linear_coefficient(bm.rotation[i], sym_.x(j));
      }
    GiNaC::matrix Mb = Ju.transpose().mul(Ju).mul_scalar(bm.mass).add(Jt.transpose().mul(bm.inertia).mul(Jt));
    for (size_t i = 0; i < n_; ++i)
      for (size_t j = 0; j < n_; ++j) part.M(i, j) = Mb(i, j).expand();
    out_.parts.push_back({"body", b.name, part});
    // Newton-Euler balances (thesis eqs 8-56).
    const BodyLoads& L = loads_.at(b.name);
    Vec3 acc{bm.translation[0].subs(to_accel_), bm.translation[1].subs(to_accel_), bm.translation[2].subs(to_accel_)};
    GiNaC::matrix alpha(3, 1);
    for (int i = 0; i < 3; ++i) alpha(i, 0) = bm.rotation[i].subs(to_accel_);
    GiNaC::matrix Jalpha = bm.inertia.mul(alpha);
    std::array<ex, 6> bal;
    for (int i = 0; i < 3; ++i) {
      bal[i] = (L.force[i] - bm.mass * acc[i]).expand();
      bal[3 + i] = (L.moment[i] - Jalpha(i, 0)).expand();
      rows_.push_back({fmt::format("force balance of body '{}' along {}", b.name, axis_letter(i)), bal[i]});
    }
    for (int i = 0; i < 3; ++i)
      rows_.push_back({fmt::format("moment balance of body '{}' about {}", b.name, axis_letter(i)), bal[3 + i]});
    out_.body_balances.push_back(bal);
  }
}

void NewtonEulerBuilder::assemble_interaction_system() {
  InteractionSystem& is = out_.interactions;
  std::vector<GiNaC::symbol> z;
  for (const auto& s : sym_.interactions()) {
    if (!used_.count(s.name)) continue;
    z.push_back(s.sym);
    is.unknowns.push_back(s.name);
  }
  is.n_interactions = z.size();
  for (size_t i = 0; i < n_; ++i) {
    z.push_back(sym_.a(i));
    is.unknowns.push_back(sym_.coordinate_names()[i] + "_ddot");
  }
  std::vector<GiNaC::symbol> w;
  for (const auto& s : sym_.coordinates()) w.push_back(s);
  for (const auto& s : sym_.rates()) w.push_back(s);
  for (const auto& s : sym_.road()) w.push_back(s);
  for (const auto& s : sym_.road_rates()) w.push_back(s);
  for (const auto& s : sym_.loads()) w.push_back(s);
  if (rows_.size() != z.size()) {
    throw ModelError({sym_.model().file, 0, 0},
                     fmt::format("the Newton-Euler system has {} equations for {} unknowns ({} interaction forces and moments, "
                                 "{} accelerations): the connections and sections do not determine every reaction",
                                 rows_.size(), z.size(), is.n_interactions, n_));
  }
  is.E = GiNaC::matrix(rows_.size(), z.size());
  is.H = GiNaC::matrix(rows_.size(), w.size());
  for (size_t r = 0; r < rows_.size(); ++r) {
    ex row = rows_[r].second.expand();
    is.equations.push_back(rows_[r].first);
    ex rebuilt = 0;
    for (size_t j = 0; j < z.size(); ++j) {
      is.E(r, j) = row.diff(z[j]);
      rebuilt += is.E(r, j) * z[j];
    }
    for (size_t j = 0; j < w.size(); ++j) {
      is.H(r, j) = -row.diff(w[j]);
      rebuilt -= is.H(r, j) * w[j];
    }
    if (!(row - rebuilt).expand().is_zero()) internal_bug("Newton-Euler row is not linear: " + rows_[r].first);
  }
}

LinearSystem NewtonEulerBuilder::sum_parts() const {
  LinearSystem total = empty_system();
  for (const auto& p : out_.parts) {
    total.M = total.M.add(p.contribution.M);
    total.C = total.C.add(p.contribution.C);
    total.K = total.K.add(p.contribution.K);
    total.B_road = total.B_road.add(p.contribution.B_road);
    total.B_road_rate = total.B_road_rate.add(p.contribution.B_road_rate);
    total.B_load = total.B_load.add(p.contribution.B_load);
  }
  for (auto* m : {&total.M, &total.C, &total.K, &total.B_road, &total.B_road_rate, &total.B_load})
    for (unsigned i = 0; i < m->rows(); ++i)
      for (unsigned j = 0; j < m->cols(); ++j) (*m)(i, j) = (*m)(i, j).expand();
  return total;
}

}  // namespace detail

using GiNaC::ex;

NewtonEulerResult derive_newton_euler(const SymbolTable& symbols, const Kinematics& kin) {
  return detail::NewtonEulerBuilder(symbols, kin).build();
}

SolvedInteractions solve_interactions(const SymbolTable& symbols, const InteractionSystem& sys, const GiNaC::exmap& values) {
  auto numeric = [&](const GiNaC::matrix& m) {
    RationalMatrix out(m.rows(), std::vector<GiNaC::numeric>(m.cols()));
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) {
        ex v = m(i, j).is_zero() ? ex(0) : m(i, j).subs(values);
        if (!GiNaC::is_a<GiNaC::numeric>(v)) v = v.evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(v)) internal_bug("interaction system entry has free symbols");
        out[i][j] = GiNaC::ex_to<GiNaC::numeric>(v);
      }
    return out;
  };
  size_t bad = 0;
  auto Z = gauss_jordan_solve(numeric(sys.E), numeric(sys.H), &bad);
  if (!Z)
    throw ModelError({symbols.model().file, 0, 0},
                     fmt::format("the Newton-Euler system is singular: no equation determines '{}' (a mechanism, or a reaction "
                                 "that no stiffness or inertia carries)", sys.unknowns[bad]));
  SolvedInteractions s;
  s.unknowns = sys.unknowns;
  s.n_interactions = sys.n_interactions;
  s.Z = to_matrix(*Z);
  const size_t n = symbols.n_coordinates();
  s.G = GiNaC::matrix(n, s.Z.cols());
  for (size_t i = 0; i < n; ++i)
    for (unsigned j = 0; j < s.Z.cols(); ++j) s.G(i, j) = s.Z(s.n_interactions + i, j);
  return s;
}

}  // namespace eomc
