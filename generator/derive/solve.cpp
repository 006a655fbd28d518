// Exact numeric solution of M q'' = ... for the accelerations (the thesis's G, eq 100).
#include "derive/solve.hpp"

#include <fmt/format.h>

#include <optional>

#include "derive/gauss_jordan.hpp"
#include "derive/linear_form.hpp"
#include "model/model_error.hpp"

namespace eomc {

double to_double(const GiNaC::ex& e) {
  GiNaC::ex v = e.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v)) internal_bug("not a number: " + to_text(e));
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

Eigen::MatrixXd to_eigen(const GiNaC::matrix& m) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) out(i, j) = to_double(m(i, j));
  return out;
}

GiNaC::matrix numeric_matrix(const GiNaC::matrix& m, const GiNaC::exmap& values) {
  GiNaC::matrix out(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) {
      if (m(i, j).is_zero()) continue;  // most entries of a large model
      GiNaC::ex v = m(i, j).subs(values, GiNaC::subs_options::no_pattern).expand();  // symbol keys: looked up
      if (!GiNaC::is_a<GiNaC::numeric>(v)) v = v.evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(v)) internal_bug("matrix entry has free symbols: " + to_text(v));
      out(i, j) = v;
    }
  return out;
}

namespace {

GiNaC::matrix pick(const GiNaC::matrix& m, const std::vector<unsigned>& rows, const std::vector<unsigned>& cols) {
  GiNaC::matrix out(static_cast<unsigned>(rows.size()), static_cast<unsigned>(cols.size()));
  for (unsigned i = 0; i < rows.size(); ++i)
    for (unsigned j = 0; j < cols.size(); ++j) out(i, j) = m(rows[i], cols[j]);
  return out;
}

// G = M^-1 [-K, -C, B_y, B_ydot, B_F] by sparse exact elimination when every entry is an exact
// rational (the solution is unique, so the numbers are those of the dense inverse); nullopt
// otherwise. The right-hand side is read block by block into sparse rows, never formed densely.
std::optional<GiNaC::matrix> sparse_solve(const SolvedSystem& s, bool& singular) {
  const unsigned n = s.M.rows();
  bool exact = true;
  auto put = [&](SparseRationalRow& row, size_t col, const GiNaC::ex& e, bool negate) {
    if (e.is_zero()) return;
    if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_rational()) {
      exact = false;
      return;
    }
    const GiNaC::numeric& v = GiNaC::ex_to<GiNaC::numeric>(e);
    row.emplace_back(col, negate ? -v : v);
  };
  std::vector<SparseRationalRow> E(n), H(n);
  for (unsigned i = 0; i < n && exact; ++i) {
    for (unsigned j = 0; j < n; ++j) put(E[i], j, s.M(i, j), false);
    // One loop per column block, in the order of the columns.
    for (unsigned j = 0; j < n; ++j) put(H[i], s.col_x(j), s.K(i, j), true);
    for (unsigned j = 0; j < n; ++j) put(H[i], s.col_v(j), s.C(i, j), true);
    for (unsigned k = 0; k < s.B_road.cols(); ++k) put(H[i], s.col_y(k), s.B_road(i, k), false);
    for (unsigned k = 0; k < s.B_road_rate.cols(); ++k) put(H[i], s.col_ydot(k), s.B_road_rate(i, k), false);
    for (unsigned k = 0; k < s.B_load.cols(); ++k) put(H[i], s.col_load(k), s.B_load(i, k), false);
  }
  if (!exact) return std::nullopt;
  auto Z = sparse_gauss_jordan_solve(E, H);
  singular = !Z;
  GiNaC::matrix G(n, static_cast<unsigned>(s.col_load(s.B_load.cols())));
  if (Z)
    for (unsigned i = 0; i < n; ++i)
      for (const auto& [j, v] : (*Z)[i]) G(i, static_cast<unsigned>(j)) = v;
  return G;
}

std::vector<unsigned> all(unsigned n) {
  std::vector<unsigned> v(n);
  for (unsigned i = 0; i < n; ++i) v[i] = i;
  return v;
}

// Static condensation of the massless coordinates, in exact arithmetic.
void condense(SolvedSystem& s, const std::vector<bool>& massless, const std::vector<SourceLoc>& locs, const SourceLoc& model_loc) {
  std::vector<unsigned> d, c;
  for (unsigned i = 0; i < s.M.rows(); ++i) (i < massless.size() && massless[i] ? c : d).push_back(i);
  if (c.empty()) return;
  auto name_list = [&](const std::vector<unsigned>& idx) {
    std::string out;
    for (unsigned i : idx) out += (out.empty() ? "" : ", ") + s.coordinates[i];
    return out;
  };
  const SourceLoc at = c.front() < locs.size() ? locs[c.front()] : model_loc;
  for (unsigned i : c) {
    bool damped = false;
    for (unsigned j = 0; j < s.C.cols(); ++j) damped = damped || !s.C(i, j).is_zero();
    for (unsigned k = 0; k < s.B_road_rate.cols(); ++k) damped = damped || !s.B_road_rate(i, k).is_zero();
    if (damped)
      throw ModelError(i < locs.size() ? locs[i] : model_loc,
                       fmt::format("massless coordinate '{}' carries damping: its equation would be first order; eomc does not "
                                   "regularize it (give it a mass or move the damper)",
                                   s.coordinates[i]));
  }
  GiNaC::matrix Kcc = pick(s.K, c, c), Kcc_inv;
  try {
    Kcc_inv = Kcc.inverse(GiNaC::solve_algo::gauss);
  } catch (const std::runtime_error&) {
    throw ModelError(at, fmt::format("the stiffness among the massless coordinates {} is singular: they are not held by any element",
                                     name_list(c)));
  }
  GiNaC::matrix Kdc = pick(s.K, d, c), T = Kdc.mul(Kcc_inv);  // K_dc K_cc^-1
  auto reduce = [&](const GiNaC::matrix& B) {
    std::vector<unsigned> cols = all(B.cols());
    return pick(B, d, cols).sub(T.mul(pick(B, c, cols)));
  };
  s.K = pick(s.K, d, d).sub(T.mul(pick(s.K, c, d)));
  s.B_road = reduce(s.B_road);
  s.B_load = reduce(s.B_load);
  s.B_road_rate = pick(s.B_road_rate, d, all(s.B_road_rate.cols()));
  s.M = pick(s.M, d, d);
  s.C = pick(s.C, d, d);
  std::vector<std::string> names;
  for (unsigned i : d) names.push_back(s.coordinates[i]);
  for (unsigned i : c) s.condensed.push_back(s.coordinates[i]);
  s.coordinates = names;
}

}  // namespace

SolvedSystem solve_accelerations(const LinearSystem& sys, const Model& model, const GiNaC::exmap& values) {
  std::vector<SourceLoc> locs;
  std::vector<bool> massless;
  for (const auto& c : model.coordinates) {
    locs.push_back(c.loc);
    massless.push_back(c.massless);
  }
  return solve_accelerations(sys, values, SourceLoc{model.file, 0, 0}, locs, massless);
}

SolvedSystem solve_accelerations(const LinearSystem& sys, const GiNaC::exmap& values, const SourceLoc& model_loc,
                                 const std::vector<SourceLoc>& coordinate_locs, const std::vector<bool>& massless) {
  SolvedSystem s;
  s.coordinates = sys.coordinates;
  s.road_inputs = sys.road_inputs;
  s.load_inputs = sys.load_inputs;
  s.M = numeric_matrix(sys.M, values);
  s.C = numeric_matrix(sys.C, values);
  s.K = numeric_matrix(sys.K, values);
  s.B_road = numeric_matrix(sys.B_road, values);
  s.B_road_rate = numeric_matrix(sys.B_road_rate, values);
  s.B_load = numeric_matrix(sys.B_load, values);
  std::vector<SourceLoc> locs = coordinate_locs;
  if (!massless.empty()) {
    condense(s, massless, coordinate_locs, model_loc);
    locs.clear();
    for (size_t i = 0; i < coordinate_locs.size(); ++i)
      if (!(i < massless.size() && massless[i])) locs.push_back(coordinate_locs[i]);
  }
  const unsigned n = s.M.rows(), ny = s.B_road.cols(), nf = s.B_load.cols();

  std::vector<std::string> no_inertia;
  SourceLoc at = model_loc;
  for (unsigned i = 0; i < n; ++i) {
    bool zero_row = true;
    for (unsigned j = 0; j < n; ++j) zero_row = zero_row && s.M(i, j).is_zero();
    if (zero_row) {
      if (no_inertia.empty() && i < locs.size()) at = locs[i];
      no_inertia.push_back(s.coordinates[i]);
    }
  }
  if (!no_inertia.empty()) {
    std::string names;
    for (const auto& c : no_inertia) names += (names.empty() ? "" : ", ") + c;
    throw ModelError(at, fmt::format("the mass matrix is singular: coordinate(s) {} carry no mass or inertia (no body's motion contains them; mark a node without mass 'massless = true')", names));
  }
  const char* singular_m = "the mass matrix is singular: the body motions do not give every coordinate independent inertia";
  bool singular = false;
  if (auto G = sparse_solve(s, singular)) {
    if (singular) throw ModelError(model_loc, singular_m);
    s.G = std::move(*G);
    return s;
  }
  GiNaC::matrix rhs(n, 2 * n + 2 * ny + nf);
  for (unsigned i = 0; i < n; ++i) {
    for (unsigned j = 0; j < n; ++j) {  // a negated zero would be a new expression: skip them (large models)
      if (!s.K(i, j).is_zero()) rhs(i, s.col_x(j)) = -s.K(i, j);
      if (!s.C(i, j).is_zero()) rhs(i, s.col_v(j)) = -s.C(i, j);
    }
    for (unsigned k = 0; k < ny; ++k) {
      rhs(i, s.col_y(k)) = s.B_road(i, k);
      rhs(i, s.col_ydot(k)) = s.B_road_rate(i, k);
    }
    for (unsigned k = 0; k < nf; ++k) rhs(i, s.col_load(k)) = s.B_load(i, k);
  }
  GiNaC::matrix inv;
  try {
    inv = s.M.inverse(GiNaC::solve_algo::gauss);
  } catch (const std::runtime_error&) {
    throw ModelError(model_loc, singular_m);
  }
  s.G = inv.mul(rhs);
  return s;
}

}  // namespace eomc
