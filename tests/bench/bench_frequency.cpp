// Benchmarks of the frequency-domain commands' numeric core on the tractor: a 1000-frequency FRF
// by complex LU of the dynamic stiffness per frequency, the same by diagonalizing the state
// matrix once (modal superposition of the damped modes), and a 1000-frequency road PSD run.
#include <benchmark/benchmark.h>

#include <complex>
#include <numbers>

#include <Eigen/Dense>

#include "analysis/frequency_response.hpp"
#include "analysis/road_file.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "eomc/road_spectrum.hpp"

namespace {

using cd = std::complex<double>;

std::string source(const std::string& rel) { return std::string(EOMC_SOURCE_DIR) + "/" + rel; }

const eomc::Derivation& tractor() {
  static eomc::Derivation d = eomc::derive_model_file(source("models/tractor.toml"));
  return d;
}

const std::vector<std::string> kInputs = {"y13", "y23", "y33", "y43", "y73", "y83"};
const std::vector<std::string> kOutputs = {"x3", "x3''", "x1''", "x2''", "x10", "K13", "K33"};

void BM_TractorFrf1000(benchmark::State& state) {
  eomc::rt::FrequencyModel m = eomc::frequency_model(tractor(), kInputs, kOutputs);
  std::vector<double> f = eomc::rt::frequency_grid(0.1, 100, 1000, true);
  for (auto _ : state) benchmark::DoNotOptimize(eomc::rt::frequency_response(m, f));
  state.counters["pairs"] = static_cast<double>(kInputs.size() * kOutputs.size());
}
BENCHMARK(BM_TractorFrf1000)->Unit(benchmark::kMillisecond);

// The state-space alternative: x' = A x + (B0 + s B1) u in the 58 states, A = V L V^-1 once;
// then per frequency H = O_s V (s - L)^-1 V^-1 B(s) + D(s), O_s the output rows in state form.
void BM_TractorFrf1000Modal(benchmark::State& state) {
  eomc::rt::FrequencyModel m = eomc::frequency_model(tractor(), kInputs, kOutputs);
  const Eigen::Index n = m.M.rows();
  Eigen::MatrixXd Minv = m.M.inverse();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -Minv * m.K;
  A.bottomRightCorner(n, n) = -Minv * m.C;
  std::vector<double> f = eomc::rt::frequency_grid(0.1, 100, 1000, true);
  std::vector<Eigen::MatrixXcd> out;
  for (auto _ : state) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(A);
    Eigen::MatrixXcd V = es.eigenvectors(), Vi = V.inverse();
    Eigen::VectorXcd L = es.eigenvalues();
    Eigen::MatrixXcd B0 = Eigen::MatrixXcd::Zero(2 * n, m.B0.cols()), B1 = B0;
    B0.bottomRows(n) = (Minv * m.B0).cast<cd>();
    B1.bottomRows(n) = (Minv * m.B1).cast<cd>();
    Eigen::MatrixXcd VB0 = Vi * B0, VB1 = Vi * B1;
    // Outputs: accelerations through A's lower rows; displacements and velocities directly.
    Eigen::MatrixXcd Ox(m.Ox.rows(), 2 * n);
    Ox << m.Ox.cast<cd>(), m.Ov.cast<cd>();
    Eigen::MatrixXcd Oa = (m.Oa * A.bottomRows(n)).cast<cd>();
    Eigen::MatrixXcd OV = Ox * V, OaV = Oa * V;
    Eigen::MatrixXcd OaB1 = (m.Oa * Minv * m.B1).cast<cd>(), OaB0 = (m.Oa * Minv * m.B0).cast<cd>();
    out.clear();
    out.reserve(f.size());
    for (double fk : f) {
      const cd s(0, 2 * std::numbers::pi * fk);
      Eigen::VectorXcd g = (s - L.array()).inverse();
      Eigen::MatrixXcd Xs = g.asDiagonal() * (VB0 + s * VB1);
      out.push_back((OV + OaV) * Xs + OaB0 + s * OaB1 + m.D0.cast<cd>() + s * m.D1.cast<cd>());
    }
    benchmark::DoNotOptimize(out);
  }
  // Agreement with the LU route (largest difference relative to the largest |H| of its pair).
  std::vector<eomc::rt::FrequencyPoint> lu = eomc::rt::frequency_response(m, f);
  Eigen::MatrixXd scale = Eigen::MatrixXd::Zero(m.Ox.rows(), m.B0.cols()), diff = scale;
  for (size_t k = 0; k < f.size(); ++k) {
    scale = scale.cwiseMax(lu[k].H.cwiseAbs());
    diff = diff.cwiseMax((lu[k].H - out[k]).cwiseAbs());
  }
  state.counters["max_rel_diff_vs_lu"] = diff.cwiseQuotient(scale).maxCoeff();
}
BENCHMARK(BM_TractorFrf1000Modal)->Unit(benchmark::kMillisecond);

void BM_TractorPsd1000(benchmark::State& state) {
  const eomc::Derivation& d = tractor();
  eomc::RoadFile road = eomc::load_road(source("models/tractor/road_class_c.toml"), *d.model, *d.symbols);
  std::vector<std::string> inputs;
  for (const auto& w : road.wheels) inputs.push_back(w.input);
  eomc::rt::FrequencyModel m = eomc::frequency_model(d, inputs, kOutputs);
  eomc::rt::RoadExcitation ex;
  ex.psd = road.psd;
  ex.coherence = road.coherence;
  ex.speed = 44.0 / 3;  // 10 mph in ft/s
  for (size_t k = 0; k < road.wheels.size(); ++k) ex.wheels.push_back({static_cast<int>(k), road.wheels[k].track, road.wheels[k].distance});
  std::vector<double> f = eomc::rt::frequency_grid(0.5, 50, 1000, true);
  for (auto _ : state) {
    eomc::rt::SpectralResult r = eomc::rt::response_spectra(m, ex, f);
    benchmark::DoNotOptimize(eomc::rt::spectral_rms(r, 1));
  }
}
BENCHMARK(BM_TractorPsd1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
