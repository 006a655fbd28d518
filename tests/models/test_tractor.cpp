// The tractor thesis model: symmetry and definiteness of the derived matrices, and the
// reproduction of Appendix C (the 29 equations solved for the accelerations).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "output/print_equations.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

const eomc::Derivation& tractor() {
  static const eomc::Derivation d = eomc::derive_model_file(source_path("models/tractor.toml"));
  return d;
}

TEST(Tractor, HasTwentyNineCoordinatesAndThesisInputs) {
  const auto& d = tractor();
  EXPECT_EQ(d.lagrange.coordinates.size(), 29u);
  EXPECT_EQ(d.lagrange.road_inputs.size(), 18u);
  EXPECT_EQ(d.lagrange.load_inputs.size(), 3u);
  EXPECT_EQ(d.model->bodies.size(), 8u);
}

TEST(Tractor, MatricesAreSymmetricExactly) {
  const auto& sys = tractor().lagrange;
  for (const auto* m : {&sys.M, &sys.C, &sys.K})
    for (unsigned i = 0; i < m->rows(); ++i)
      for (unsigned j = 0; j < i; ++j)
        EXPECT_TRUE(((*m)(i, j) - (*m)(j, i)).expand().is_zero()) << sys.coordinates[i] << "," << sys.coordinates[j];
}


TEST(Tractor, MassMatrixIsPositiveDefiniteAtTableV) {
  Eigen::MatrixXd M = eomc::to_eigen(tractor().solved.M);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
  ASSERT_EQ(es.info(), Eigen::Success);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  // Smallest inertia in Table V is J1X = J2X = 0.57 lb ft s^2, and the wheels' spins x8, x9
  // carry only J1Y = J2Y = 1.14: the spectrum stays well away from zero.
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.1);
}

TEST(Tractor, StiffnessAndDampingArePositiveSemidefinite) {
  for (const auto* gm : {&tractor().solved.K, &tractor().solved.C}) {
    Eigen::MatrixXd K = eomc::to_eigen(*gm);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
    ASSERT_EQ(es.info(), Eigen::Success);
    EXPECT_GT(es.eigenvalues().minCoeff(), -1e-9 * es.eigenvalues().maxCoeff());
  }
}

// --- Appendix C ------------------------------------------------------------------------------

// Column index of G for a listing name (X5, VX5, FDB1, Y11, YD11).
std::map<std::string, size_t> listing_columns(const eomc::SolvedSystem& s) {
  std::map<std::string, size_t> cols;
  for (size_t j = 0; j < s.n(); ++j) {
    cols[eomc::listing_name_x(s.coordinates[j])] = s.col_x(j);
    cols[eomc::listing_name_v(s.coordinates[j])] = s.col_v(j);
  }
  for (size_t k = 0; k < s.road_inputs.size(); ++k) {
    cols[eomc::listing_name_input(s.road_inputs[k])] = s.col_y(k);
    cols[eomc::listing_name_input_rate(s.road_inputs[k])] = s.col_ydot(k);
  }
  for (size_t k = 0; k < s.load_inputs.size(); ++k) cols[eomc::listing_name_input(s.load_inputs[k])] = s.col_load(k);
  return cols;
}

// A printed term agrees with eomc when it matches to the printed precision: half a unit in the
// fourth decimal, plus the thesis's single-precision noise. REAL*4 carries 6 to 7 digits, and
// the thesis prints one exact value two ways at the 1e-6 level (eq 12: 450768.2500 and
// 450767.8125 for KA2*(D32+L37)-KA6 = KA2*D73+KA6 over M7), so 5e-6 relative.
constexpr double kPrintedHalfUnit = 0.5e-4;
constexpr double kSinglePrecisionRel = 5e-6;
bool agrees(double eomc, double printed) {
  return std::fabs(eomc - printed) <= kPrintedHalfUnit + kSinglePrecisionRel * std::fabs(printed);
}

struct Exception {
  double printed = 0, eomc = 0;
  std::string kind, reason;
};

TEST(TractorAppendixC, EveryLegibleTermAgreesOrIsAnExplainedException) {
  const auto& s = tractor().solved;
  auto cols = listing_columns(s);
  auto terms = read_csv(data_path("tractor_appendix_c.csv"));
  ASSERT_EQ(terms.size(), 434u) << "the transcription has 434 printed terms";
  std::map<std::pair<int, std::string>, Exception> exceptions;
  for (auto& r : read_csv(data_path("tractor_appendix_c_exceptions.csv"))) {
    Exception e{r["printed"] == "" ? 0.0 : std::stod(r["printed"]), std::stod(r["eomc"]), r["kind"], r["reason"]};
    EXPECT_FALSE(e.reason.empty()) << "every exception needs a reason: " << r["equation"] << " " << r["term"];
    exceptions[{std::stoi(r["equation"]), r["term"]}] = e;
  }
  std::set<std::pair<int, std::string>> printed_terms, used_exceptions;
  int agreed = 0;
  for (auto& r : terms) {
    int eq = std::stoi(r["equation"]);
    const std::string& term = r["term"];
    ASSERT_TRUE(cols.count(term)) << "unknown column " << term;
    printed_terms.insert({eq, term});
    double printed = std::stod(r["value"]);
    double g = eomc::to_double(s.G(eq - 1, cols[term]));
    auto ex = exceptions.find({eq, term});
    if (ex == exceptions.end()) {
      EXPECT_TRUE(agrees(g, printed)) << "EQUATION " << eq << " " << term << ": thesis " << r["value"] << ", eomc "
                                      << fmt::format("{:.6f}", g) << " (unlisted difference)";
      agreed += agrees(g, printed);
      continue;
    }
    used_exceptions.insert(ex->first);
    // An exception records eomc's value so the list stays in step with the derivation.
    EXPECT_NEAR(g, ex->second.eomc, 1e-4 + 1e-7 * std::fabs(g)) << "EQUATION " << eq << " " << term << " exception is stale";
    EXPECT_DOUBLE_EQ(printed, ex->second.printed) << "EQUATION " << eq << " " << term;
    EXPECT_FALSE(agrees(g, printed)) << "EQUATION " << eq << " " << term << " is listed as an exception but agrees";
    if (ex->second.kind == "single-precision") {
      double rel = std::fabs(g - printed) / std::fabs(printed);
      EXPECT_LE(rel, 1e-3) << "EQUATION " << eq << " " << term << ": a single-precision difference above 1e-3 needs a reason";
    }
  }
  // Terms eomc finds above the print threshold that the transcription lacks must be listed.
  for (size_t i = 0; i < s.n(); ++i)
    for (const auto& [name, col] : cols) {
      double g = eomc::to_double(s.G(i, col));
      if (std::fabs(g) <= 0.0001) continue;
      std::pair<int, std::string> key{static_cast<int>(i) + 1, name};
      if (printed_terms.count(key)) continue;
      auto ex = exceptions.find(key);
      EXPECT_TRUE(ex != exceptions.end() && ex->second.kind == "not-printed")
          << "EQUATION " << key.first << " " << name << " = " << fmt::format("{:.4f}", g)
          << " is not in the transcription and not listed as not printed";
      if (ex != exceptions.end()) used_exceptions.insert(key);
    }
  for (const auto& [key, e] : exceptions)
    EXPECT_TRUE(used_exceptions.count(key)) << "exception for EQUATION " << key.first << " " << key.second << " matches no term";
  EXPECT_GT(agreed, 350) << "most of Appendix C must agree to the printed precision";
}

TEST(TractorAppendixC, ListingHasThesisLayout) {
  std::string listing = eomc::appendix_c_listing(tractor().solved);
  // EQUATION 10 starts with KA1/M3 on x3: 12 EI / L53^3 / M3 = 12*1.33e6/8/11.33 = 176081.20035
  // (the thesis prints 176081.1250 in single precision).
  EXPECT_NE(listing.find("EQUATION 10\n1.0 AX10 =+(176081.2004)X3 +(-674390.9974)X4"), std::string::npos)
      << listing.substr(0, 400);
  EXPECT_EQ(listing.substr(0, 29), "EQUATION 1\n1.0 AX1 =+(-29185.");
}

}  // namespace
