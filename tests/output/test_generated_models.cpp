// The scaling benchmark's generated models (tests/bench/generated_models.hpp), small: both
// routes agree and M, C, K and the input matrices are the hand-assembled ones, so the models
// the benchmark times are the models it claims.
#include <gtest/gtest.h>

#include "bench/generated_models.hpp"
#include "check/check_derivation.hpp"
#include "derive/pipeline.hpp"
#include "model/load_model.hpp"
#include "test_helpers.hpp"

namespace {

using eomc::testing::same;
using GiNaC::ex;

void expect_matrix(const GiNaC::matrix& got, const GiNaC::matrix& want, const char* name) {
  ASSERT_EQ(got.rows(), want.rows()) << name;
  ASSERT_EQ(got.cols(), want.cols()) << name;
  for (unsigned i = 0; i < got.rows(); ++i)
    for (unsigned j = 0; j < got.cols(); ++j)
      EXPECT_TRUE(same(got(i, j), want(i, j))) << name << "(" << i << "," << j << "): " << got(i, j) << " vs " << want(i, j);
}

// Chain of 5 nodes: M = m I; each section clamped at both ends (the nodes do not turn) is a
// spring of 12 EI/L^3 (Euler-Bernoulli, fixed-guided), so K is tridiagonal: 2 ks + k on the
// diagonal (ks + k at the free end), -ks beside it; C = c I; y drives node 1's spring
// (B_y = k, B_ydot = c), F acts on the last node.
TEST(GeneratedChain, ChecksAndMatchesHandAssembly) {
  const int n = 5;
  auto d = eomc::derive_model(eomc::load_model_from_string(eomc::bench::chain_model(n), "chain.toml"));
  EXPECT_TRUE(eomc::check(d, 2).identical());
  const auto& s = *d.symbols;
  ex m = s.named("m"), EI = s.named("EI"), L = s.named("L"), k = s.named("k"), c = s.named("c");
  const ex ks = 12 * EI / pow(L, 3);
  GiNaC::matrix M(n, n), K(n, n), C(n, n), By(n, 1), Bydot(n, 1), BF(n, 1);
  for (unsigned i = 0; i < n; ++i) {
    M(i, i) = m;
    C(i, i) = c;
    K(i, i) = (i + 1 < n ? 2 * ks : ks) + k;
    if (i + 1 < n) K(i, i + 1) = K(i + 1, i) = -ks;
  }
  By(0, 0) = k;
  Bydot(0, 0) = c;
  BF(n - 1, 0) = 1;
  expect_matrix(d.lagrange.M, M, "M");
  expect_matrix(d.lagrange.K, K, "K");
  expect_matrix(d.lagrange.C, C, "C");
  expect_matrix(d.lagrange.B_road, By, "B_y");
  expect_matrix(d.lagrange.B_road_rate, Bydot, "B_ydot");
  expect_matrix(d.lagrange.B_load, BF, "B_F");
}

// Grid of 9 nodes (3 x 3): M = m I, K = k (graph Laplacian of the grid) + kg I, C = c Laplacian;
// y drives node 1_1's ground spring (B_y = kg), F acts on node 3_3.
TEST(GeneratedGrid, ChecksAndMatchesHandAssembly) {
  const int n = 9;
  auto [rows, cols] = eomc::bench::grid_shape(n);
  ASSERT_EQ(rows, 3);
  ASSERT_EQ(cols, 3);
  auto d = eomc::derive_model(eomc::load_model_from_string(eomc::bench::grid_model(n), "grid.toml"));
  EXPECT_TRUE(eomc::check(d, 2).identical());
  const auto& s = *d.symbols;
  ex m = s.named("m"), k = s.named("k"), kg = s.named("kg"), c = s.named("c");
  GiNaC::matrix M(n, n), K(n, n), C(n, n), By(n, 1), Bydot(n, 1), BF(n, 1);
  auto at = [&](int r, int col) { return static_cast<unsigned>(r * cols + col); };
  for (int r = 0; r < rows; ++r)
    for (int col = 0; col < cols; ++col) {
      unsigned i = at(r, col);
      M(i, i) = m;
      K(i, i) += kg;
      for (auto [dr, dc] : {std::pair{0, 1}, std::pair{1, 0}}) {
        if (r + dr >= rows || col + dc >= cols) continue;
        unsigned j = at(r + dr, col + dc);
        K(i, i) += k, K(j, j) += k, K(i, j) -= k, K(j, i) -= k;
        C(i, i) += c, C(j, j) += c, C(i, j) -= c, C(j, i) -= c;
      }
    }
  By(0, 0) = kg;
  BF(n - 1, 0) = 1;
  expect_matrix(d.lagrange.M, M, "M");
  expect_matrix(d.lagrange.K, K, "K");
  expect_matrix(d.lagrange.C, C, "C");
  expect_matrix(d.lagrange.B_road, By, "B_y");
  expect_matrix(d.lagrange.B_road_rate, Bydot, "B_ydot");
  expect_matrix(d.lagrange.B_load, BF, "B_F");
  // The centre node has four neighbours.
  EXPECT_TRUE(same(d.lagrange.K(4, 4), 4 * k + kg));
}

}  // namespace
