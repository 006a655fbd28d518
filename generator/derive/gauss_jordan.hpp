// Gauss-Jordan reduction in exact rational arithmetic (the thesis's subroutine GAUSS, exact).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <ginac/ginac.h>

namespace eomc {

using RationalMatrix = std::vector<std::vector<GiNaC::numeric>>;

// Solves E Z = H (E square) by Gauss-Jordan reduction with row pivoting on the largest
// magnitude, as GAUSS in the thesis's Appendix A, but exact. Returns Z, or nullopt when E is
// singular; then `*singular_column` (if given) is the first column without a pivot.
std::optional<RationalMatrix> gauss_jordan_solve(RationalMatrix E, RationalMatrix H, size_t* singular_column = nullptr);

// A sparse rational row: (column, nonzero value), ascending by column.
using SparseRationalRow = std::vector<std::pair<size_t, GiNaC::numeric>>;

// The same solution (exact, so identical) for sparse E (n x n) and H (n rows): the columns of E
// in order, each pivot the unpivoted row with the fewest entries (then the largest magnitude),
// so that the banded systems of large models stay sparse. Returns Z by rows, or nullopt when
// E is singular, with the same `*singular_column` as gauss_jordan_solve.
std::optional<std::vector<SparseRationalRow>> sparse_gauss_jordan_solve(const std::vector<SparseRationalRow>& E,
                                                                         const std::vector<SparseRationalRow>& H,
                                                                         size_t* singular_column = nullptr);

// A numeric GiNaC matrix (entries exact numbers) as a RationalMatrix.
RationalMatrix to_rational(const GiNaC::matrix& m);

}  // namespace eomc
