// Nonlinear springs: their laws read symbolically, the static equilibrium by Newton's method,
// and the linearization about it.
#include "derive/force_laws.hpp"

#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "derive/lagrange_route.hpp"
#include "derive/linear_form.hpp"
#include "derive/solve.hpp"
#include "model/evaluate.hpp"
#include "model/model_error.hpp"

namespace eomc {

using GiNaC::ex;
using Kind = rt::ForceLaw::Kind;

namespace {

Kind runtime_kind(LawKind k) {
  switch (k) {
    case LawKind::contact: return Kind::contact;
    case LawKind::gap: return Kind::gap;
    case LawKind::progressive: return Kind::progressive;
    case LawKind::asymmetric_damping: return Kind::asymmetric_damping;
    case LawKind::expression: return Kind::expression;
  }
  return Kind::linear;
}

double value_of(const ex& e, const GiNaC::exmap& values) { return to_double(GiNaC::evalf(e.subs(values))); }

}  // namespace

std::vector<NonlinearElement> nonlinear_elements(const SymbolTable& sym, const Kinematics& kin) {
  std::vector<NonlinearElement> out;
  const Model& m = sym.model();
  std::map<std::string, int> index;
  for (const Element& e : m.elements) {
    const Spring* s = std::get_if<Spring>(&e.kind);
    if (!s || !s->nonlinear()) continue;
    if (m.reduced_from_bonds)
      throw ModelError(e.loc, fmt::format("element '{}': force laws in a model with [bonds] are not supported", e.name));
    std::string who = fmt::format("element '{}'", e.name);
    NonlinearElement el;
    el.name = e.name;
    el.loc = s->law ? s->law->loc : s->switched_by_loc;
    el.spring = s;
    el.kind = s->law ? runtime_kind(s->law->kind) : Kind::linear;
    el.k = sym.parse(s->stiffness, scope_parameters, who + " stiffness");
    el.c = s->damping ? sym.parse(*s->damping, scope_parameters, who + " damping") : ex(0);
    el.elongation = (s->law ? s->law->orientation : 1) * spring_elongation(sym, kin, e, *s);  // the extension
    el.column = 0;
    for (size_t j = 0; j < sym.loads().size(); ++j)
      if (sym.loads()[j] == sym.element_force(e.name)) el.column = j;
    // The statics and the runtime need every elongation in the dynamic coordinates: a massless
    // coordinate is condensed by a linear solve, which a nonlinear force would make implicit.
    for (size_t i = 0; i < m.coordinates.size(); ++i)
      if (m.coordinates[i].massless && !linear_coefficient(el.elongation, sym.x(i)).is_zero())
        throw ModelError(el.loc, fmt::format("{}: a force law on massless coordinate '{}' is not supported (give it a mass)", who,
                                             m.coordinates[i].name));
    if (s->law) {
      const ForceLaw& law = *s->law;
      std::string w = who + " law";
      if (law.clearance) el.clearance = sym.parse(*law.clearance, scope_parameters, w + " clearance");
      if (law.bound) el.bound = sym.parse(*law.bound, scope_parameters, w + " bound");
      if (law.rebound) el.rebound = sym.parse(*law.rebound, scope_parameters, w + " rebound");
      for (size_t i = 0; i < law.coefficients.size(); ++i)
        el.coefficients.push_back(sym.parse(law.coefficients[i], scope_parameters, fmt::format("{} coefficient of e^{}", w, i + 2)));
      if (law.force)
        el.force = sym.parse_with(*law.force, scope_parameters, w + " force", {{"e", el.e}, {"e_dot", el.e_dot}});
    }
    index[e.name] = static_cast<int>(out.size());
    out.push_back(std::move(el));
  }
  for (auto& el : out)
    if (el.spring->switched_by) el.switched_by = index.at(*el.spring->switched_by);
  return out;
}

rt::ForceLaw numeric_law(const NonlinearElement& el, const GiNaC::exmap& values) {
  rt::ForceLaw law;
  law.kind = el.kind;
  law.k = value_of(el.k, values);
  law.c = value_of(el.c, values);
  if (el.kind == Kind::gap) {
    law.clearance = value_of(el.clearance, values);
    law.compression_side = el.spring->law->compression_side;
    law.tension_side = el.spring->law->tension_side;
  }
  for (const ex& a : el.coefficients) law.coefficients.push_back(value_of(a, values));
  if (el.kind == Kind::asymmetric_damping) {
    law.bound = value_of(el.bound, values);
    law.rebound = value_of(el.rebound, values);
  }
  law.switched_by = el.switched_by;
  return law;
}

namespace {

// Tension, and its partials, of a numeric law at (e, e'), with an expression law evaluated by
// GiNaC (the statics have no programs).
rt::LawValue law_value(const NonlinearElement& el, const rt::ForceLaw& law, double e, double edot, const GiNaC::exmap& values) {
  if (el.kind != Kind::expression) {
    std::vector<double> none(2);
    return rt::evaluate_law(law, e, edot, none);
  }
  GiNaC::exmap at = values;
  at[el.e] = GiNaC::numeric(e);
  at[el.e_dot] = GiNaC::numeric(edot);
  // Evaluated with named faults: an iterate may leave the law's domain (sqrt(e) at e < 0).
  const ExprText& text = *el.spring->law->force;
  const std::string what = fmt::format("element '{}' law force", el.name);
  const std::string where = fmt::format("the parameter values and e = {:g}, e_dot = {:g} (an iterate of the static equilibrium)", e, edot);
  return {law_expression_value(el.force, at, text, what, where), law_expression_value(el.force.diff(el.e), at, text, "the slope in e of " + what, where),
          law_expression_value(el.force.diff(el.e_dot), at, text, "the slope in e_dot of " + what, where)};
}

}  // namespace

StaticEquilibrium static_equilibrium(const SymbolTable& sym, const LinearSystem& routes, const std::vector<NonlinearElement>& elements,
                                     const GiNaC::exmap& values) {
  const size_t n = sym.n_coordinates();
  const Eigen::MatrixXd K = to_eigen(numeric_matrix(routes.K, values));
  Eigen::VectorXd W = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  const GiNaC::matrix BF = numeric_matrix(routes.B_load, values);
  if (sym.has_gravity())
    for (size_t i = 0; i < n; ++i) W(static_cast<Eigen::Index>(i)) = to_double(BF(static_cast<unsigned>(i), static_cast<unsigned>(sym.n_load_inputs())));
  const size_t m = elements.size();
  Eigen::MatrixXd P(n, m), G(m, n);
  std::vector<rt::ForceLaw> laws;
  for (size_t k = 0; k < m; ++k) {
    const NonlinearElement& el = elements[k];
    for (size_t i = 0; i < n; ++i) {
      P(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = to_double(BF(static_cast<unsigned>(i), static_cast<unsigned>(el.column)));
      G(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)) = value_of(linear_coefficient(el.elongation, sym.x(i)), values);
    }
    laws.push_back(numeric_law(el, values));
  }
  // Newton on R(q) = K q - W - P T(G q): contacts start in contact (their tangent k), the
  // others at their tangent at the reference.
  StaticEquilibrium st;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  auto tensions = [&](const Eigen::VectorXd& at, Eigen::VectorXd& T, Eigen::VectorXd& dT, bool first) {
    Eigen::VectorXd e = G * at;
    std::vector<bool> on(m, true);
    for (size_t k = 0; k < m; ++k) {
      double ek = e(static_cast<Eigen::Index>(k));
      if (first && laws[k].kind == Kind::contact) ek = std::min(ek, -1e-300);
      if (laws[k].kind == Kind::contact) on[k] = rt::in_contact(ek);
      rt::LawValue v = law_value(elements[k], laws[k], ek, 0, values);
      T(static_cast<Eigen::Index>(k)) = v.T;
      dT(static_cast<Eigen::Index>(k)) = v.dT_de;
    }
    for (size_t k = 0; k < m; ++k)
      if (laws[k].switched_by >= 0 && !on[static_cast<size_t>(laws[k].switched_by)])
        T(static_cast<Eigen::Index>(k)) = dT(static_cast<Eigen::Index>(k)) = 0;
  };
  Eigen::VectorXd T(m), dT(m);
  const double scale = std::max(1.0, W.lpNorm<Eigen::Infinity>());
  // Already in equilibrium at the reference (no gravity, laws without force there): q = 0
  // exactly, so that a contact's zero preload is recognised as such.
  tensions(q, T, dT, false);
  const bool at_reference = (W + P * T).lpNorm<Eigen::Infinity>() == 0;
  // The diagnosis when there is no equilibrium, in the model's words and located at the gravity
  // that loads it: the contacts lifted at some trial state, and when that is every contact,
  // what gravity then moves freely.
  std::vector<bool> lifted_at_a_trial(m, false);
  const SourceLoc gravity_at = sym.model().gravity ? (*sym.model().gravity)[0].loc : SourceLoc{sym.model().file, 0, 0};
  auto lifted_contacts = [&](bool& every) {
    std::vector<std::string> lifted;
    size_t contacts = 0;
    for (size_t k = 0; k < m; ++k)
      if (laws[k].kind == Kind::contact) {
        ++contacts;
        if (lifted_at_a_trial[k]) lifted.push_back(elements[k].name);
      }
    every = contacts > 0 && lifted.size() == contacts;
    return lifted;
  };
  auto every_contact_lifts = [&](const std::vector<std::string>& lifted, const std::string& moved) {
    return ModelError(gravity_at, fmt::format("no static equilibrium: every contact lifts ({}), so gravity moves {} freely: does gravity "
                                              "point away from the contacts, or does a contact's elongation have the wrong sign "
                                              "(positive = \"compression\")?", fmt::join(lifted, ", "), moved));
  };
  for (st.iterations = 0; !at_reference && st.iterations < 60; ++st.iterations) {
    tensions(q, T, dT, st.iterations == 0);
    const Eigen::VectorXd e_trial = G * q;
    for (size_t k = 0; k < m; ++k)
      if (laws[k].kind == Kind::contact && !rt::in_contact(e_trial(static_cast<Eigen::Index>(k)))) lifted_at_a_trial[k] = true;
    Eigen::VectorXd R = K * q - W - P * T;
    Eigen::MatrixXd J = K - P * dT.asDiagonal() * G;
    // Whether J dq = -R has a solution although J is singular: R orthogonal to J's left kernel
    // (a direction nothing holds, such as a lateral coordinate without a spring, and nothing loads).
    auto consistent = [&](const Eigen::MatrixXd& Jm) {
      const Eigen::MatrixXd left_kernel = Jm.transpose().fullPivLu().kernel();
      return (left_kernel.transpose() * R).lpNorm<Eigen::Infinity>() <= 1e-9 * scale;
    };
    Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
    if (!lu.isInvertible() && !consistent(J)) {
      // A law without stiffness at this iterate (a gap's stop still open): step with every
      // law engaged, the tangent it will have when it carries the load.
      Eigen::VectorXd engaged(m);
      for (size_t k = 0; k < m; ++k) engaged(static_cast<Eigen::Index>(k)) = laws[k].kind == Kind::expression ? dT(static_cast<Eigen::Index>(k)) : laws[k].k;
      J = K - P * engaged.asDiagonal() * G;
      lu.compute(J);
    }
    Eigen::VectorXd dq;
    if (lu.isInvertible()) {
      dq = lu.solve(-R);
    } else if (consistent(J)) {
      // The least-norm step leaves the free directions at the reference.
      dq = J.completeOrthogonalDecomposition().solve(-R);
    } else {
      const Eigen::MatrixXd kernel = J.transpose().fullPivLu().kernel();
      std::vector<std::string> moved;
      for (Eigen::Index i = 0; i < kernel.rows(); ++i)
        if (kernel.row(i).lpNorm<Eigen::Infinity>() > 1e-9 && std::fabs(R(i)) > 1e-9 * scale) moved.push_back(sym.model().coordinates[static_cast<size_t>(i)].name);
      bool every = false;
      const std::vector<std::string> lifted = lifted_contacts(every);
      const std::string what = moved.empty() ? std::string("the model") : fmt::format("{}", fmt::join(moved, ", "));
      if (every) throw every_contact_lifts(lifted, what);
      throw ModelError(gravity_at, fmt::format("no static equilibrium: gravity or a spring's force moves {} and nothing holds {} (a body with no "
                                       "support in that direction)", what, moved.size() == 1 ? "it" : "them"));
    }
    q += dq;
    if (dq.lpNorm<Eigen::Infinity>() <= 1e-13 * std::max(1.0, q.lpNorm<Eigen::Infinity>()) && R.lpNorm<Eigen::Infinity>() <= 1e-9 * scale)
      break;
  }
  tensions(q, T, dT, false);
  Eigen::VectorXd R = K * q - W - P * T;
  if (!(R.lpNorm<Eigen::Infinity>() <= 1e-8 * scale)) {
    // Said in the model's words: which contacts lift at the last trial state, which coordinate
    // is out of balance, located at the gravity that loads it.
    bool every = false;
    const std::vector<std::string> lifted = lifted_contacts(every);
    Eigen::Index worst = 0;
    R.cwiseAbs().maxCoeff(&worst);
    if (every) throw every_contact_lifts(lifted, sym.model().coordinates[static_cast<size_t>(worst)].name);
    throw ModelError(gravity_at, fmt::format("no static equilibrium: the forces on '{}' stay out of balance by {:.3g} after {} Newton iterations{}",
                                     sym.model().coordinates[static_cast<size_t>(worst)].name, R.cwiseAbs().maxCoeff(), st.iterations,
                                     lifted.empty() ? std::string()
                                                    : fmt::format(" (lifted at a trial state: {})", fmt::join(lifted, ", "))));
  }
  st.q.assign(q.data(), q.data() + q.size());
  {
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K - P * dT.asDiagonal() * G);
    if (!lu.isInvertible()) {
      const Eigen::MatrixXd kernel = lu.kernel();
      for (Eigen::Index i = 0; i < kernel.rows(); ++i)
        if (kernel.row(i).lpNorm<Eigen::Infinity>() > 1e-9) st.neutral.push_back(sym.model().coordinates[static_cast<size_t>(i)].name);
    }
  }
  Eigen::VectorXd e = G * q;
  st.elongation.assign(e.data(), e.data() + e.size());
  st.tension.assign(T.data(), T.data() + T.size());
  return st;
}

std::vector<LawTangent> law_tangents(const std::vector<NonlinearElement>& elements, const StaticEquilibrium& st, const GiNaC::exmap& values) {
  std::vector<LawTangent> out;
  std::vector<bool> touching;
  for (size_t k = 0; k < elements.size(); ++k) touching.push_back(rt::in_contact(st.elongation[k]));
  for (size_t k = 0; k < elements.size(); ++k) {
    const NonlinearElement& el = elements[k];
    const double e = st.elongation[k];
    LawTangent t{el.k, el.c, {}};
    switch (el.kind) {
      case Kind::linear: break;
      case Kind::contact:
        if (e == 0) t.undefined = "a contact exactly at zero preload (no gravity holds it down): linearized in contact";
        else if (!touching[k]) t = {0, 0, "lifted at equilibrium: linearized without it"};
        else if (std::fabs(st.tension[k]) < 1e-12 * std::fabs(value_of(el.k, values)) * std::fabs(e))
          t.undefined = "at zero force (its damping may pull): linearized in contact";
        break;
      case Kind::gap: {
        double cl = value_of(el.clearance, values);
        bool engaged = (el.spring->law->tension_side && e - cl >= 0) || (el.spring->law->compression_side && -e - cl >= 0);
        if (std::fabs(std::fabs(e) - cl) == 0) t.undefined = "exactly at its clearance: linearized engaged";
        else if (!engaged) t = {0, 0, {}};
        break;
      }
      case Kind::progressive: {
        ex slope = el.k;
        for (size_t i = 0; i < el.coefficients.size(); ++i)
          slope += static_cast<int>(i + 2) * el.coefficients[i] * GiNaC::pow(GiNaC::numeric(e), static_cast<int>(i + 1));
        t.k = e == 0 ? el.k : slope;
        break;
      }
      case Kind::asymmetric_damping:
        t.c = (el.bound + el.rebound) / 2;
        t.undefined = "asymmetric damping at rest (bound and rebound differ): linearized with their mean";
        break;
      case Kind::expression: {
        GiNaC::exmap at{{el.e, e == 0 ? ex(0) : ex(GiNaC::numeric(e))}, {el.e_dot, 0}};
        t.k = el.force.diff(el.e).subs(at);
        t.c = el.force.diff(el.e_dot).subs(at);
        break;
      }
    }
    if (el.switched_by >= 0 && !touching[static_cast<size_t>(el.switched_by)]) t = {0, 0, "switched off by its lifted contact"};
    out.push_back(t);
  }
  return out;
}

namespace {

// A tangent's deviation T_dev = k e + c e', e = g q + h y, as a linear form over
// w = [q; q'; y; y']: (index into w, coefficient) for each term.
std::vector<std::pair<unsigned, ex>> tangent_form(const SymbolTable& sym, const NonlinearElement& el, const LawTangent& t) {
  const auto n = static_cast<unsigned>(sym.n_coordinates()), ny = static_cast<unsigned>(sym.road().size());
  std::vector<std::pair<unsigned, ex>> form;
  for (unsigned i = 0; i < n; ++i) {
    const ex g = linear_coefficient(el.elongation, sym.x(i));
    if (g.is_zero()) continue;
    form.push_back({i, t.k * g});
    form.push_back({n + i, t.c * g});
  }
  for (unsigned l = 0; l < ny; ++l) {
    const ex h = linear_coefficient(el.elongation, sym.road()[l]);
    if (h.is_zero()) continue;
    form.push_back({2 * n + l, t.k * h});
    form.push_back({2 * n + ny + l, t.c * h});
  }
  return form;
}

GiNaC::matrix first_columns(const GiNaC::matrix& m, unsigned cols) {
  GiNaC::matrix out(m.rows(), cols);
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned c = 0; c < cols; ++c) out(r, c) = m(r, c);
  return out;
}

}  // namespace

LinearSystem linearize(const LinearSystem& routes, const SymbolTable& sym, const std::vector<NonlinearElement>& elements,
                       const std::vector<LawTangent>& tangents) {
  LinearSystem s = routes;
  // M q'' + C q' + K q = B_y y + B_ydot y' + ... + b T: the tangent's q and q' terms cross to the left.
  const auto n = static_cast<unsigned>(sym.n_coordinates()), ny = static_cast<unsigned>(sym.road().size());
  for (size_t k = 0; k < elements.size(); ++k) {
    const auto form = tangent_form(sym, elements[k], tangents[k]);
    const auto col = static_cast<unsigned>(elements[k].column);
    for (unsigned r = 0; r < routes.B_load.rows(); ++r) {
      const ex b = routes.B_load(r, col);
      if (b.is_zero()) continue;
      for (const auto& [w, coefficient] : form) {
        ex& entry = w < n ? s.K(r, w) : w < 2 * n ? s.C(r, w - n) : w < 2 * n + ny ? s.B_road(r, w - 2 * n) : s.B_road_rate(r, w - 2 * n - ny);
        entry = (entry + (w < 2 * n ? -1 : 1) * b * coefficient).expand();
      }
    }
  }
  const auto nf = static_cast<unsigned>(sym.n_load_inputs());
  s.B_load = first_columns(routes.B_load, nf);
  s.load_inputs.resize(nf);
  return s;
}

InteractionSystem linearize(const InteractionSystem& sys, const SymbolTable& sym, const std::vector<NonlinearElement>& elements,
                            const std::vector<LawTangent>& tangents) {
  // E z = H w, w = [q; q'; y; y'; F]: the tension's column of H goes to its tangent's columns,
  // the weight's and the tensions' columns are dropped.
  const auto n = static_cast<unsigned>(sym.n_coordinates()), ny = static_cast<unsigned>(sym.road().size());
  const unsigned loads0 = 2 * n + 2 * ny, kept = loads0 + static_cast<unsigned>(sym.n_load_inputs());
  InteractionSystem s;
  s.unknowns = sys.unknowns;
  s.equations = sys.equations;
  s.E = sys.E;
  s.n_interactions = sys.n_interactions;
  s.H = SparseExMatrix(sys.H.rows(), kept);
  for (unsigned r = 0; r < sys.H.rows(); ++r)
    for (const auto& [c, v] : sys.H.row(r))
      if (c < kept) s.H.add(r, c, v);
  for (size_t k = 0; k < elements.size(); ++k) {
    const auto form = tangent_form(sym, elements[k], tangents[k]);
    const unsigned col = loads0 + static_cast<unsigned>(elements[k].column);
    for (unsigned r = 0; r < sys.H.rows(); ++r) {
      const ex b = sys.H(r, col);
      if (b.is_zero()) continue;
      for (const auto& [w, coefficient] : form) s.H.add(r, w, (b * coefficient).expand());
    }
  }
  return s;
}

}  // namespace eomc
