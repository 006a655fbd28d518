// The Newton-Euler route of eomc: free-body balances with forces at points, eliminated two ways.
// The builder's steps: the elements put their forces on the bodies (newton_euler_elements.cpp),
// implicit guides hold the directions no motion uses, then every body's balances, the
// interaction system E z = H w and the projected system are written here.
#include "derive/newton_euler_route.hpp"

#include <set>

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

NewtonEulerBuilder::NewtonEulerBuilder(const SymbolTable& s, const Kinematics& k) : sym_(s), kin_(k), coordinates_(s.coordinates()) {
  for (size_t i = 0; i < s.n_coordinates(); ++i) to_accel_[s.x(i)] = s.a(i);
  n_ = s.n_coordinates();
}

NewtonEulerResult NewtonEulerBuilder::build() {
  const Model& m = sym_.model();
  for (const Body& b : m.bodies) loads_[b.name];
  for (const auto& c : m.coordinates) out_.full_system = out_.full_system && !c.massless;
  out_.system = empty_system();
  SystemColumns totals(sym_, out_.system);
  totals_ = &totals;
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
  totals.write(true);
  totals_ = nullptr;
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
  // Only the coordinates the body's motion contains have a share.
  std::map<size_t, std::pair<Vec3, Vec3>> d;
  for (int k = 0; k < 3; ++k) {
    for (const auto& [i, c] : linear_coefficients(u[k], coordinates_)) {
      auto& e = d.try_emplace(i, Vec3{0, 0, 0}, Vec3{0, 0, 0}).first->second;
      e.first[k] = c;
    }
    for (const auto& [i, c] : linear_coefficients(th[k], coordinates_)) {
      auto& e = d.try_emplace(i, Vec3{0, 0, 0}, Vec3{0, 0, 0}).first->second;
      e.second[k] = c;
    }
  }
  for (const auto& [i, e] : d) Q[i] = dot(e.first, f) + dot(e.second, m);
  return Q;
}

void NewtonEulerBuilder::accumulate(std::vector<ex>& into, const std::vector<ex>& q) {
  for (size_t i = 0; i < into.size(); ++i)
    if (!q[i].is_zero()) into[i] += q[i];
}

LinearSystem NewtonEulerBuilder::generalized_force_system(const SymbolTable& s, const std::vector<ex>& Q) {
  LinearSystem ls = zero_system("Newton-Euler", s.coordinate_names(), s.road_names(), s.load_names());
  SystemColumns columns(s, ls);  // K = -dQ/dq, C = -dQ/dq', B = dQ/d(input)
  for (size_t r = 0; r < Q.size(); ++r)
    if (!columns.add(r, Q[r].expand(), -1)) internal_bug("generalized force is not linear");
  columns.write();
  return ls;
}

LinearSystem NewtonEulerBuilder::empty_system() const {
  return zero_system("Newton-Euler", sym_.coordinate_names(), sym_.road_names(), sym_.load_names());
}

void NewtonEulerBuilder::add_part(const char* kind, const std::string& name, const std::vector<ex>& Q) {
  std::vector<std::pair<size_t, ex>> q;  // the nonzero rows only: a part touches a few
  for (size_t r = 0; r < Q.size(); ++r) {
    if (Q[r].is_zero()) continue;
    q.emplace_back(r, Q[r].expand());
    // A generalized force is the negative of its left-hand-side terms.
    if (!totals_->add(r, q.back().second, -1)) internal_bug(fmt::format("generalized force of {} '{}' is not linear", kind, name));
  }
  const SymbolTable* sym = &sym_;
  out_.parts.push_back({kind, name, [sym, q] {
                          std::vector<ex> dense(sym->n_coordinates(), ex(0));
                          for (const auto& [r, v] : q) dense[r] = v;
                          return NewtonEulerBuilder::generalized_force_system(*sym, dense);
                        }});
}

void NewtonEulerBuilder::bodies() {
  for (const Body& b : sym_.model().bodies) {
    const auto& bm = kin_.body(b.name);
    // Projected inertia: M = sum m Ju^T Ju + Jth^T I Jth, over the coordinates the body's
    // motion contains (its rows of Ju, Jth by coordinate).
    std::array<std::map<size_t, ex>, 3> Ju, Jt;
    std::set<size_t> own;
    for (int i = 0; i < 3; ++i) {
      Ju[i] = linear_coefficients(bm.translation[i], coordinates_);
      Jt[i] = linear_coefficients(bm.rotation[i], coordinates_);
      for (const auto& e : Ju[i]) own.insert(e.first);
      for (const auto& e : Jt[i]) own.insert(e.first);
    }
    auto at = [](const std::map<size_t, ex>& row, size_t j) { auto it = row.find(j); return it == row.end() ? ex(0) : it->second; };
    std::map<std::pair<size_t, size_t>, ex> Mb;
    for (size_t i : own)
      for (size_t j : own) {
        ex e = 0;
        for (int k = 0; k < 3; ++k) e += bm.mass * at(Ju[k], i) * at(Ju[k], j);
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) e += at(Jt[k], i) * bm.inertia(k, l) * at(Jt[l], j);
        e = e.expand();
        if (e.is_zero()) continue;
        Mb[{i, j}] = e;
        if (!totals_->add(i, e * sym_.a(j))) internal_bug("body inertia is not linear: " + b.name);
      }
    const SymbolTable* symp = &sym_;
    out_.parts.push_back({"body", b.name, [symp, Mb] {
                            LinearSystem part = zero_system("Newton-Euler", symp->coordinate_names(), symp->road_names(), symp->load_names());
                            for (const auto& [ij, e] : Mb) part.M(static_cast<unsigned>(ij.first), static_cast<unsigned>(ij.second)) = e;
                            return part;
                          }});
    // Newton-Euler balances (thesis eqs 8-56).
    const BodyLoads& L = loads_.at(b.name);
    // no_pattern: symbol keys looked up, not matched one by one against every coordinate.
    const unsigned lookup = GiNaC::subs_options::no_pattern;
    Vec3 acc{bm.translation[0].subs(to_accel_, lookup), bm.translation[1].subs(to_accel_, lookup), bm.translation[2].subs(to_accel_, lookup)};
    GiNaC::matrix alpha(3, 1);
    for (int i = 0; i < 3; ++i) alpha(i, 0) = bm.rotation[i].subs(to_accel_, lookup);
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
  is.E = SparseExMatrix(static_cast<unsigned>(rows_.size()), static_cast<unsigned>(z.size()));
  is.H = SparseExMatrix(static_cast<unsigned>(rows_.size()), static_cast<unsigned>(w.size()));
  // Every term of a row is one unknown or input times its coefficient: walk the terms once.
  std::vector<GiNaC::symbol> zw = z;
  zw.insert(zw.end(), w.begin(), w.end());
  const SymbolIndex index(zw);
  for (size_t r = 0; r < rows_.size(); ++r) {
    ex row = rows_[r].second.expand();
    is.equations.push_back(rows_[r].first);
    const unsigned ur = static_cast<unsigned>(r);
    for (const ex& t : terms_of(row)) {
      if (t.is_zero()) continue;
      std::vector<size_t> in = index.present_in(t);
      ex c = in.size() == 1 ? t.diff(index[in[0]]) : ex(0);
      if (in.size() != 1 || !index.present_in(c).empty()) internal_bug("Newton-Euler row is not linear: " + rows_[r].first);
      if (in[0] < z.size()) is.E.add(ur, static_cast<unsigned>(in[0]), c);
      else is.H.add(ur, static_cast<unsigned>(in[0] - z.size()), -c);
    }
  }
}

}  // namespace detail

using GiNaC::ex;

NewtonEulerResult derive_newton_euler(const SymbolTable& symbols, const Kinematics& kin) {
  return detail::NewtonEulerBuilder(symbols, kin).build();
}

GiNaC::ex SparseExMatrix::operator()(unsigned i, unsigned j) const {
  auto it = rows_[i].find(j);
  return it == rows_[i].end() ? ex(0) : it->second;
}

void SparseExMatrix::add(unsigned i, unsigned j, const GiNaC::ex& v) {
  auto [it, fresh] = rows_[i].emplace(j, v);
  if (!fresh) it->second += v;
  if (it->second.is_zero()) rows_[i].erase(it);
}

GiNaC::matrix SparseExMatrix::dense() const {
  GiNaC::matrix m(rows(), cols_);
  for (unsigned i = 0; i < rows(); ++i)
    for (const auto& [j, v] : rows_[i]) m(i, j) = v;
  return m;
}

namespace {

// The interaction system at numeric values, solved: every unknown's row over w. Sparse where
// all entries are exact (the solution is unique, so any pivot order gives the same numbers);
// the thesis's dense largest-pivot order where evalf left a floating-point entry.
std::vector<SparseRationalRow> solved_rows(const SymbolTable& symbols, const InteractionSystem& sys, const GiNaC::exmap& values) {
  bool exact = true;
  auto numeric = [&](const SparseExMatrix& m) {
    std::vector<SparseRationalRow> out(m.rows());
    for (unsigned i = 0; i < m.rows(); ++i)
      for (const auto& [j, e] : m.row(i)) {
        ex v = e.subs(values, GiNaC::subs_options::no_pattern);  // symbol keys: looked up
        if (!GiNaC::is_a<GiNaC::numeric>(v)) v = v.evalf();
        if (!GiNaC::is_a<GiNaC::numeric>(v)) internal_bug("interaction system entry has free symbols");
        const GiNaC::numeric& x = GiNaC::ex_to<GiNaC::numeric>(v);
        exact = exact && x.is_rational();
        if (!x.is_zero()) out[i].emplace_back(j, x);
      }
    return out;
  };
  std::vector<SparseRationalRow> E = numeric(sys.E), H = numeric(sys.H);
  size_t bad = 0;
  std::optional<std::vector<SparseRationalRow>> Z;
  if (exact) {
    Z = sparse_gauss_jordan_solve(E, H, &bad);
  } else {
    auto dense = [](const std::vector<SparseRationalRow>& rows, size_t cols) {
      RationalMatrix m(rows.size(), std::vector<GiNaC::numeric>(cols));
      for (size_t i = 0; i < rows.size(); ++i)
        for (const auto& [j, v] : rows[i]) m[i][j] = v;
      return m;
    };
    auto D = gauss_jordan_solve(dense(E, sys.E.cols()), dense(H, sys.H.cols()), &bad);
    if (D) {
      Z.emplace(D->size());
      for (size_t i = 0; i < D->size(); ++i)
        for (size_t j = 0; j < (*D)[i].size(); ++j)
          if (!(*D)[i][j].is_zero()) (*Z)[i].emplace_back(j, (*D)[i][j]);
    }
  }
  if (!Z)
    throw ModelError({symbols.model().file, 0, 0},
                     fmt::format("the Newton-Euler system is singular: no equation determines '{}' (a mechanism, or a reaction "
                                 "that no stiffness or inertia carries)", sys.unknowns[bad]));
  return std::move(*Z);
}

GiNaC::matrix rows_as_matrix(const std::vector<SparseRationalRow>& Z, size_t from, size_t count, unsigned cols) {
  GiNaC::matrix m(static_cast<unsigned>(count), cols);
  for (size_t i = 0; i < count; ++i)
    for (const auto& [j, v] : Z[from + i]) m(static_cast<unsigned>(i), static_cast<unsigned>(j)) = v;
  return m;
}

}  // namespace

SolvedInteractions solve_interactions(const SymbolTable& symbols, const InteractionSystem& sys, const GiNaC::exmap& values) {
  std::vector<SparseRationalRow> Z = solved_rows(symbols, sys, values);
  SolvedInteractions s;
  s.unknowns = sys.unknowns;
  s.n_interactions = sys.n_interactions;
  s.Z = rows_as_matrix(Z, 0, Z.size(), sys.H.cols());
  s.G = rows_as_matrix(Z, s.n_interactions, symbols.n_coordinates(), sys.H.cols());
  return s;
}

GiNaC::matrix solve_interaction_accelerations(const SymbolTable& symbols, const InteractionSystem& sys, const GiNaC::exmap& values) {
  return rows_as_matrix(solved_rows(symbols, sys, values), sys.n_interactions, symbols.n_coordinates(), sys.H.cols());
}

}  // namespace eomc
