// Exact numeric solution of M q'' = ... for the accelerations (the thesis's G, eq 100).
#include "solve.hpp"

#include <fmt/format.h>

#include "linear_form.hpp"
#include "model_error.hpp"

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

namespace {

GiNaC::matrix numeric_matrix(const GiNaC::matrix& m, const GiNaC::exmap& values) {
  GiNaC::matrix out(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) {
      GiNaC::ex v = m(i, j).subs(values).expand();
      if (!GiNaC::is_a<GiNaC::numeric>(v)) v = v.evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(v)) internal_bug("matrix entry has free symbols: " + to_text(v));
      out(i, j) = v;
    }
  return out;
}

}  // namespace

SolvedSystem solve_accelerations(const LinearSystem& sys, const GiNaC::exmap& values, const SourceLoc& model_loc,
                                 const std::vector<SourceLoc>& coordinate_locs) {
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
  const unsigned n = s.M.rows(), ny = s.B_road.cols(), nf = s.B_load.cols();

  std::vector<std::string> massless;
  SourceLoc at = model_loc;
  for (unsigned i = 0; i < n; ++i) {
    bool zero_row = true;
    for (unsigned j = 0; j < n; ++j) zero_row = zero_row && s.M(i, j).is_zero();
    if (zero_row) {
      if (massless.empty() && i < coordinate_locs.size()) at = coordinate_locs[i];
      massless.push_back(s.coordinates[i]);
    }
  }
  if (!massless.empty()) {
    std::string names;
    for (const auto& c : massless) names += (names.empty() ? "" : ", ") + c;
    throw ModelError(at, fmt::format("the mass matrix is singular: coordinate(s) {} carry no mass or inertia (no body's motion contains them)", names));
  }
  GiNaC::matrix rhs(n, 2 * n + 2 * ny + nf);
  for (unsigned i = 0; i < n; ++i) {
    for (unsigned j = 0; j < n; ++j) {
      rhs(i, s.col_x(j)) = -s.K(i, j);
      rhs(i, s.col_v(j)) = -s.C(i, j);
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
    throw ModelError(model_loc, "the mass matrix is singular: the body motions do not give every coordinate independent inertia");
  }
  s.G = inv.mul(rhs);
  return s;
}

}  // namespace eomc
