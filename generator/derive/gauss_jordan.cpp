// Exact Gauss-Jordan reduction: the thesis's GAUSS without its round-off.
#include "derive/gauss_jordan.hpp"

#include <algorithm>
#include <set>

#include "model/model_error.hpp"

namespace eomc {

std::optional<RationalMatrix> gauss_jordan_solve(RationalMatrix E, RationalMatrix H, size_t* singular_column) {
  const size_t n = E.size();
  const size_t m = n ? H[0].size() : 0;
  if (H.size() != n) internal_bug("gauss_jordan_solve: row counts differ");
  for (size_t j = 0; j < n; ++j) {
    size_t pivot = n;
    GiNaC::numeric best = 0;
    for (size_t k = j; k < n; ++k) {
      GiNaC::numeric a = abs(E[k][j]);
      if (!a.is_zero() && (pivot == n || a > best)) {
        best = a;
        pivot = k;
      }
    }
    if (pivot == n) {
      if (singular_column) *singular_column = j;
      return std::nullopt;
    }
    std::swap(E[pivot], E[j]);
    std::swap(H[pivot], H[j]);
    const GiNaC::numeric inv = E[j][j].inverse();
    for (size_t k = j; k < n; ++k) E[j][k] *= inv;
    for (size_t k = 0; k < m; ++k) H[j][k] *= inv;
    for (size_t i = 0; i < n; ++i) {
      if (i == j || E[i][j].is_zero()) continue;
      const GiNaC::numeric f = E[i][j];
      for (size_t k = j; k < n; ++k)
        if (!E[j][k].is_zero()) E[i][k] -= f * E[j][k];
      for (size_t k = 0; k < m; ++k)
        if (!H[j][k].is_zero()) H[i][k] -= f * H[j][k];
    }
  }
  return H;
}

namespace {

// Gauss-Jordan on sparse rows [E | H] (H's columns shifted by n). `dynamic`: the next column is
// the one with the fewest entries left (a Markowitz-like order that keeps banded systems
// banded); otherwise the columns in order, so that the first column without a pivot is the one
// the dense reduction names.
std::optional<std::vector<SparseRationalRow>> reduce(const std::vector<SparseRationalRow>& E, const std::vector<SparseRationalRow>& H,
                                                     bool dynamic, size_t* singular_column) {
  const size_t n = E.size();
  if (H.size() != n) internal_bug("sparse_gauss_jordan_solve: row counts differ");
  // rows_with[k]: rows that may have column k of E (checked when used: a row can lose an entry
  // by cancellation); count[k]: how many do.
  std::vector<SparseRationalRow> rows(n);
  std::vector<std::vector<size_t>> rows_with(n);
  std::vector<size_t> count(n, 0);
  for (size_t i = 0; i < n; ++i) {
    rows[i] = E[i];
    for (const auto& [k, v] : E[i]) {
      if (k >= n) internal_bug("sparse_gauss_jordan_solve: E is not square");
      rows_with[k].push_back(i);
      ++count[k];
    }
    for (const auto& [k, v] : H[i]) rows[i].emplace_back(n + k, v);
  }
  std::set<std::pair<size_t, size_t>> queue;  // (count, column) of the columns not yet reduced
  for (size_t k = 0; k < n; ++k) queue.emplace(dynamic ? count[k] : 0, k);
  auto recount = [&](size_t k, int by) {
    if (!dynamic) return;
    if (queue.erase({count[k], k})) queue.emplace(count[k] + by, k);
    count[k] += by;
  };
  auto entry = [&](size_t i, size_t k) -> const GiNaC::numeric* {
    auto it = std::lower_bound(rows[i].begin(), rows[i].end(), k, [](const auto& e, size_t c) { return e.first < c; });
    return it != rows[i].end() && it->first == k ? &it->second : nullptr;
  };
  std::vector<bool> pivoted(n, false);
  std::vector<size_t> pivot_of(n);
  SparseRationalRow merged;
  while (!queue.empty()) {
    const size_t j = queue.begin()->second;
    queue.erase(queue.begin());
    std::vector<size_t>& with = rows_with[j];
    std::sort(with.begin(), with.end());
    with.erase(std::unique(with.begin(), with.end()), with.end());
    with.erase(std::remove_if(with.begin(), with.end(), [&](size_t i) { return entry(i, j) == nullptr; }), with.end());
    size_t p = n;
    GiNaC::numeric best = 0;
    for (size_t i : with) {
      if (pivoted[i]) continue;
      GiNaC::numeric a = abs(*entry(i, j));
      if (p == n || rows[i].size() < rows[p].size() || (rows[i].size() == rows[p].size() && a > best)) {
        p = i;
        best = a;
      }
    }
    if (p == n) {
      if (singular_column) *singular_column = j;
      return std::nullopt;
    }
    pivoted[p] = true;
    pivot_of[j] = p;
    const GiNaC::numeric inv = entry(p, j)->inverse();
    for (auto& e : rows[p]) e.second *= inv;
    const SparseRationalRow& pr = rows[p];
    for (size_t i : with) {
      if (i == p) continue;
      const GiNaC::numeric f = *entry(i, j);
      // rows[i] -= f * rows[p], merging the two sorted rows.
      merged.clear();
      const SparseRationalRow& r = rows[i];
      size_t a = 0, b = 0;
      while (a < r.size() || b < pr.size()) {
        if (b == pr.size() || (a < r.size() && r[a].first < pr[b].first)) {
          merged.push_back(r[a++]);
        } else if (a == r.size() || pr[b].first < r[a].first) {
          merged.emplace_back(pr[b].first, -f * pr[b].second);
          if (pr[b].first < n) {
            rows_with[pr[b].first].push_back(i);
            recount(pr[b].first, 1);
          }
          ++b;
        } else {
          GiNaC::numeric v = r[a].second - f * pr[b].second;
          if (!v.is_zero()) merged.emplace_back(r[a].first, v);
          else if (r[a].first < n && r[a].first != j) recount(r[a].first, -1);
          ++a, ++b;
        }
      }
      rows[i].swap(merged);
    }
    with.assign(1, p);
  }
  std::vector<SparseRationalRow> Z(n);
  for (size_t j = 0; j < n; ++j)
    for (const auto& [k, v] : rows[pivot_of[j]])
      if (k >= n) Z[j].emplace_back(k - n, v);
  return Z;
}

}  // namespace

std::optional<std::vector<SparseRationalRow>> sparse_gauss_jordan_solve(const std::vector<SparseRationalRow>& E,
                                                                         const std::vector<SparseRationalRow>& H,
                                                                         size_t* singular_column) {
  if (auto Z = reduce(E, H, true, nullptr)) return Z;
  // Singular: name the column the ordered reduction stops at.
  return reduce(E, H, false, singular_column);
}

RationalMatrix to_rational(const GiNaC::matrix& m) {
  RationalMatrix out(m.rows(), std::vector<GiNaC::numeric>(m.cols()));
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) {
      const GiNaC::ex& e = m(i, j);
      if (!GiNaC::is_a<GiNaC::numeric>(e)) internal_bug("to_rational: entry is not a number");
      out[i][j] = GiNaC::ex_to<GiNaC::numeric>(e);
    }
  return out;
}

}  // namespace eomc
