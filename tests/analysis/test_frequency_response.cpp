// Frequency responses and road spectra: the quarter car against its closed form, wheel delays,
// the spectral RMS against the Lyapunov covariance of a shaping-filter model, ISO 8608 units,
// ISO 2631-1 weightings against the standard's table, and the commands' bad-input paths.
#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unsupported/Eigen/KroneckerProduct>
#include <nlohmann/json.hpp>

#include "analysis/frequency_response.hpp"
#include "analysis/psd.hpp"
#include "analysis/simulation.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "eomc/comfort_weighting.hpp"
#include "eomc/road_spectrum.hpp"
#include "eomc/svg_plot.hpp"
#include "test_helpers.hpp"

namespace eomc {
namespace {

using cd = std::complex<double>;
using namespace eomc::testing;
constexpr double kPi = std::numbers::pi;

// Quarter car (tests/data/models/quarter_car.toml) by hand: with s = j w,
//   (ms s^2 + cs s + ks) Zs - (cs s + ks) Zu = 0
//   -(cs s + ks) Zs + (mu s^2 + cs s + ks + kt) Zu = kt Zr
struct QuarterCar {
  double ms = 250, mu = 40, ks = 16000, kt = 160000, cs = 1000;
  void at(double f, cd& zs, cd& zu) const {
    const cd s(0, 2 * kPi * f);
    const cd a = ms * s * s + cs * s + ks, b = cs * s + ks, c = mu * s * s + cs * s + ks + kt;
    const cd det = a * c - b * b;
    zu = kt * a / det;
    zs = kt * b / det;
  }
};

bool near(cd got, cd want, double rel) { return std::abs(got - want) <= rel * std::abs(want); }

TEST(QuarterCarFrf, EqualsTheClosedFormAtSeveralFrequencies) {
  Derivation d = derive_model_file(data_path("models/quarter_car.toml"));
  rt::FrequencyModel m = frequency_model(d, {"zr"}, {"zs", "zu", "zs'", "zs''", "tyre", "zr"});
  QuarterCar q;
  for (double f : {0.1, 1.0, 1.3, 3.7, 10.0, 11.2, 40.0}) {
    rt::FrequencyPoint p = rt::frequency_response(m, f);
    ASSERT_FALSE(p.singular);
    cd zs, zu;
    q.at(f, zs, zu);
    const cd s(0, 2 * kPi * f);
    EXPECT_TRUE(near(p.H(0, 0), zs, 1e-9)) << f << " Hz: " << p.H(0, 0) << " vs " << zs;
    EXPECT_TRUE(near(p.H(1, 0), zu, 1e-9)) << f << " Hz";
    EXPECT_TRUE(near(p.H(2, 0), s * zs, 1e-9)) << f << " Hz";
    EXPECT_TRUE(near(p.H(3, 0), s * s * zs, 1e-9)) << f << " Hz";
    // The tyre force is kt times its deflection zu - zr (its sign is the route's convention).
    const double tyre = q.kt * std::abs(zu - 1.0);
    EXPECT_NEAR(std::abs(p.H(4, 0)), tyre, 1e-9 * tyre) << f << " Hz";
    EXPECT_EQ(p.H(5, 0), cd(1, 0));  // the road input itself
  }
}

TEST(QuarterCarFrf, CommandWritesCsvJsonAndBodePlot) {
  auto dir = scratch_dir("frf-quarter-car");
  CliResult r = run({"frf", data_path("models/quarter_car.toml"), "--input", "zr", "--output", "zs", "--output", "zu''", "--from", "0.5",
                     "--to", "20", "--points", "40", "--log", "-o", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  auto rows = read_csv((dir / "frf.csv").string());
  ASSERT_EQ(rows.size(), 40u);
  QuarterCar q;
  for (const auto& row : rows) {
    double f = std::stod(row.at("frequency_hz"));
    cd zs, zu;
    q.at(f, zs, zu);
    cd h(std::stod(row.at("zs/zr:re")), std::stod(row.at("zs/zr:im")));
    EXPECT_TRUE(near(h, zs, 1e-8)) << f;  // 10 significant digits in the file
    EXPECT_NEAR(std::stod(row.at("zs/zr:mag")), std::abs(zs), 1e-8 * std::abs(zs));
    EXPECT_NEAR(std::stod(row.at("zs/zr:phase_deg")), std::arg(zs) * 180 / kPi, 1e-6);
    const cd s(0, 2 * kPi * f);
    EXPECT_TRUE(near(cd(std::stod(row.at("zu''/zr:re")), std::stod(row.at("zu''/zr:im"))), s * s * zu, 1e-8)) << f;
  }
  EXPECT_DOUBLE_EQ(std::stod(rows.front().at("frequency_hz")), 0.5);
  EXPECT_DOUBLE_EQ(std::stod(rows.back().at("frequency_hz")), 20);
  auto j = nlohmann::json::parse(read_file((dir / "frf.json").string()));
  EXPECT_EQ(j["inputs"], nlohmann::json::array({"zr"}));
  EXPECT_EQ(j["responses"].size(), 2u);
  // Both natural frequencies (about 1.2 and 10.5 Hz) are in the band: two markers per panel.
  ASSERT_EQ(j["natural_frequencies_hz"].size(), 2u);
  std::string svg = read_file((dir / "frf.svg").string());
  size_t markers = 0;
  for (size_t at = svg.find("class=\"marker\""); at != std::string::npos; at = svg.find("class=\"marker\"", at + 1)) ++markers;
  EXPECT_EQ(markers, 4u);
}

// Undamped, a grid point exactly at a natural frequency: reported, left out, never Inf or NaN.
TEST(QuarterCarFrf, SingularFrequencyIsReportedNotWritten) {
  QuarterCar q;
  // cs = 0: (ks - ms w^2)(ks + kt - mu w^2) = ks^2, a quadratic in w^2 (smaller root).
  const double A = q.ms * q.mu, B = -(q.ms * (q.ks + q.kt) + q.mu * q.ks), C = q.ks * q.kt;
  const double w2 = (-B - std::sqrt(B * B - 4 * A * C)) / (2 * A);
  const double f1 = std::sqrt(w2) / (2 * kPi);
  auto dir = scratch_dir("frf-singular");
  CliResult r = run({"frf", data_path("models/quarter_car.toml"), "--set", "cs=0", "--input", "zr", "--output", "zs", "--from",
                     fmt::format("{:.17g}", f1 / 2), "--to", fmt::format("{:.17g}", f1), "--points", "2", "-o", dir.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("left out"), std::string::npos) << r.err;
  std::string csv = read_file((dir / "frf.csv").string());
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_EQ(read_csv((dir / "frf.csv").string()).size(), 1u);  // only f1 / 2
  auto j = nlohmann::json::parse(read_file((dir / "frf.json").string()));
  ASSERT_EQ(j["singular_frequencies_hz"].size(), 1u);
  EXPECT_NEAR(j["singular_frequencies_hz"][0].get<double>(), f1, 1e-12 * f1);
}

// The rear of two identical uncoupled quarter cars sees the front one's road L / v later: the
// cross-spectrum of their responses is the front PSD times e^{-j w L / v}.
TEST(RoadSpectrum, FrontToRearPhaseDelayIsOmegaWheelbaseOverSpeed) {
  Derivation d = derive_model_file(data_path("models/two_quarter_cars.toml"));
  const double L = 2.6, v = 15;
  rt::FrequencyModel m = frequency_model(d, {"z1", "z2"}, {"zs1", "zs2", "zu1''", "zu2''", "z1", "z2"});
  rt::RoadExcitation road;
  ASSERT_TRUE(rt::iso8608_class('C', 1.0, 2, 0, road.psd));
  road.speed = v;
  road.wheels = {{0, 0, 0.0}, {1, 0, L}};
  for (double f : {0.7, 1.2, 3.3, 9.0, 17.0}) {
    rt::FrequencyPoint p = rt::frequency_response(m, f);
    Eigen::MatrixXcd S = rt::response_spectrum(p, road);
    const cd delay = std::polar(1.0, -2 * kPi * f * L / v);
    EXPECT_TRUE(near(S(1, 0) / S(0, 0), delay, 1e-9)) << f << " Hz";
    EXPECT_TRUE(near(S(3, 2) / S(2, 2), delay, 1e-9)) << f << " Hz";
    EXPECT_NEAR(S(1, 1).real(), S(0, 0).real(), 1e-12 * S(0, 0).real());
    // The road inputs themselves: G(f) on the diagonal, G e^{-j w L / v} across.
    const double G = rt::temporal_psd(road, f);
    EXPECT_TRUE(near(S(5, 4), G * delay, 1e-12)) << f << " Hz";
    EXPECT_NEAR(S(4, 4).real(), G, 1e-12 * G);
  }
}

// The same through the coupled half car: the phase of the rear road input against the front's.
TEST(RoadSpectrum, HalfCarRoadInputsCarryTheWheelbaseDelay) {
  Derivation d = derive_model_file(data_path("models/half_car.toml"));
  const double L = 2.6, v = 8;
  rt::FrequencyModel m = frequency_model(d, {"yf", "yr"}, {"yf", "yr", "z''"});
  rt::RoadExcitation road;
  ASSERT_TRUE(rt::iso8608_class('B', 1.0, 2, 0, road.psd));
  road.speed = v;
  road.wheels = {{0, 0, 0.0}, {1, 0, L}};
  for (double f : {0.5, 1.5, 4.0}) {
    Eigen::MatrixXcd S = rt::response_spectrum(rt::frequency_response(m, f), road);
    double phase = std::arg(S(1, 0)), want = std::remainder(-2 * kPi * f * L / v, 2 * kPi);
    EXPECT_NEAR(phase, want, 1e-9) << f << " Hz";
  }
}

// Left and right tracks: identical (coherence 1), independent (0) or a table (linear in n).
TEST(RoadSpectrum, TrackCoherenceLinksLeftAndRight) {
  rt::RoadExcitation road;
  rt::iso8608_class('C', 1.0, 2, 0, road.psd);
  road.speed = 10;
  road.wheels = {{0, 0, 0.0}, {1, 1, 0.0}};
  const double f = 2.0, G = rt::temporal_psd(road, f);  // n = 0.2 cycles/m
  road.coherence.kind = rt::TrackCoherence::Kind::identical;
  EXPECT_NEAR(rt::input_spectrum(road, 2, f)(0, 1).real(), G, 1e-15 * G);
  road.coherence.kind = rt::TrackCoherence::Kind::independent;
  EXPECT_EQ(rt::input_spectrum(road, 2, f)(0, 1), cd(0, 0));
  road.coherence.kind = rt::TrackCoherence::Kind::table;
  road.coherence.n = {0.1, 0.3};
  road.coherence.gamma = {0.8, 0.2};
  Eigen::MatrixXcd S = rt::input_spectrum(road, 2, f);
  EXPECT_NEAR(S(0, 1).real(), 0.5 * G, 1e-12 * G);  // gamma(0.2) = 0.5
  EXPECT_NEAR(S(1, 1).real(), G, 1e-15 * G);
  EXPECT_NEAR(road.coherence(0.05), 0.8, 1e-15);  // held outside the table
}

// The Lyapunov route: the model augmented with the shaping filter z' = -a z + w (w white, two-
// sided intensity q), road y = z at every wheel, gives the covariance P from
// A P + P A^T + B q B^T = 0 (solved here by Kronecker vectorization). Its PSD in f (one-sided)
// is 2 q / (w^2 + a^2), which equals the road PSD Gd(n) = Gd(n0) n0^2 / (n^2 + nc^2) divided by
// v at n = f / v when a = 2 pi v nc and q = 2 pi^2 Gd(n0) n0^2 v.
struct LyapunovCheck {
  std::vector<double> spectral, lyapunov;
};

LyapunovCheck lyapunov_check(const std::string& model, const std::vector<std::string>& inputs, const std::vector<std::string>& outputs,
                             double nc, double v) {
  Derivation d = derive_model_file(data_path(model));
  rt::FrequencyModel fm = frequency_model(d, inputs, outputs);
  rt::RoadExcitation road;
  EXPECT_TRUE(rt::iso8608_class('D', 1.0, 2, nc, road.psd));
  road.speed = v;
  for (size_t k = 0; k < inputs.size(); ++k) road.wheels.push_back({static_cast<int>(k), 0, 0.0});
  LyapunovCheck out;
  rt::SpectralResult sp = rt::response_spectra(fm, road, rt::frequency_grid(1e-4, 2e3, 40000, true));
  for (size_t o = 0; o < outputs.size(); ++o) out.spectral.push_back(rt::spectral_rms(sp, static_cast<Eigen::Index>(o)));

  const SolvedSystem& s = d.solved;
  const Eigen::Index n = static_cast<Eigen::Index>(s.n()), ny = static_cast<Eigen::Index>(s.road_inputs.size());
  Eigen::MatrixXd G = to_eigen(s.G);
  const double a = 2 * kPi * v * nc, q = 2 * kPi * kPi * road.psd.gd0 * road.psd.n0 * road.psd.n0 * v;
  // State X = [q; q'; z]; the inputs' y columns and y' columns summed over the wheels.
  Eigen::VectorXd gy = Eigen::VectorXd::Zero(n), gyd = Eigen::VectorXd::Zero(n);
  for (const auto& in : inputs) {
    long r = std::find(s.road_inputs.begin(), s.road_inputs.end(), in) - s.road_inputs.begin();
    gy += G.col(2 * n + r);
    gyd += G.col(2 * n + ny + r);
  }
  const Eigen::Index N = 2 * n + 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, N);
  Eigen::VectorXd B = Eigen::VectorXd::Zero(N);
  A.block(0, n, n, n).setIdentity();
  A.block(n, 0, n, 2 * n) = G.leftCols(2 * n);
  A.block(n, 2 * n, n, 1) = gy - a * gyd;
  B.segment(n, n) = gyd;
  A(2 * n, 2 * n) = -a;
  B(2 * n) = 1;
  Eigen::MatrixXd I = Eigen::MatrixXd::Identity(N, N);
  Eigen::MatrixXd L = Eigen::kroneckerProduct(I, A) + Eigen::kroneckerProduct(A, I);
  Eigen::MatrixXd Q = q * B * B.transpose();
  Eigen::VectorXd p = L.fullPivLu().solve(-Eigen::Map<Eigen::VectorXd>(Q.data(), N * N));
  Eigen::MatrixXd P = Eigen::Map<Eigen::MatrixXd>(p.data(), N, N);
  // Each output as c X + e w: rows of the frequency model in state form.
  for (size_t o = 0; o < outputs.size(); ++o) {
    const Eigen::Index i = static_cast<Eigen::Index>(o);
    Eigen::RowVectorXd c = Eigen::RowVectorXd::Zero(N);
    double e = 0;
    c.segment(0, n) += fm.Ox.row(i);
    c.segment(n, n) += fm.Ov.row(i);
    c += fm.Oa.row(i) * A.topRows(2 * n).bottomRows(n);  // q'' = A's velocity-rate rows
    e += (fm.Oa.row(i) * B.segment(n, n)).value();
    for (Eigen::Index k = 0; k < fm.D0.cols(); ++k) {
      c(2 * n) += fm.D0(i, k) - a * fm.D1(i, k);
      e += fm.D1(i, k);
    }
    EXPECT_EQ(e, 0) << outputs[o] << ": a white-noise feedthrough has no finite variance";
    out.lyapunov.push_back(std::sqrt((c * P * c.transpose()).value()));
  }
  return out;
}

TEST(RoadSpectrum, SpectralRmsEqualsTheLyapunovCovarianceQuarterCar) {
  std::vector<std::string> outputs = {"zs", "zu", "zs'", "zs''", "zu''", "tyre", "zr"};
  LyapunovCheck c = lyapunov_check("models/quarter_car.toml", {"zr"}, outputs, 0.05, 20);
  for (size_t o = 0; o < outputs.size(); ++o) {
    EXPECT_GT(c.lyapunov[o], 0) << outputs[o];
    EXPECT_NEAR(c.spectral[o], c.lyapunov[o], 1e-3 * c.lyapunov[o]) << outputs[o];  // quadrature over 1e-4..2e3 Hz
  }
}

TEST(RoadSpectrum, SpectralRmsEqualsTheLyapunovCovarianceHalfCar) {
  std::vector<std::string> outputs = {"z", "th", "z''", "th''", "zf", "zr'", "front_tyre", "rear_suspension"};
  LyapunovCheck c = lyapunov_check("models/half_car.toml", {"yf", "yr"}, outputs, 0.02, 12);
  for (size_t o = 0; o < outputs.size(); ++o) {
    EXPECT_GT(c.lyapunov[o], 0) << outputs[o];
    EXPECT_NEAR(c.spectral[o], c.lyapunov[o], 1e-3 * c.lyapunov[o]) << outputs[o];
  }
}

// ISO 8608: Gd(n0) = 16e-6 m^3 for class A, x4 per class; in feet the same physical road.
TEST(RoadSpectrum, Iso8608ClassesAndLengthUnits) {
  for (char c = 'A'; c <= 'H'; ++c) {
    rt::RoadPsd m;
    ASSERT_TRUE(rt::iso8608_class(c, 1.0, 2, 0, m));
    EXPECT_NEAR(m(0.1), 16e-6 * std::pow(4.0, c - 'A'), 1e-18 * std::pow(4.0, c - 'A'));
    EXPECT_NEAR(m(1.0), m(0.1) / 100, 1e-12 * m(0.1));  // waviness 2
    rt::RoadPsd ft;
    ASSERT_TRUE(rt::iso8608_class(c, 0.3048, 2, 0, ft));
    // A spatial frequency of n cycles/m is 0.3048 n cycles/ft; Gd in ft^3 is Gd in m^3 / 0.3048^3.
    for (double n : {0.01, 0.1, 2.0}) EXPECT_NEAR(ft(0.3048 * n), m(n) / std::pow(0.3048, 3), 1e-12 * ft(0.3048 * n));
  }
  rt::RoadPsd bad;
  EXPECT_FALSE(rt::iso8608_class('I', 1.0, 2, 0, bad));
  // A table holding the class-C line interpolates it exactly (log-log) and is zero outside.
  rt::RoadPsd c, t;
  rt::iso8608_class('C', 1.0, 2, 0, c);
  t.kind = rt::RoadPsd::Kind::table;
  t.n = {0.01, 0.1, 1, 10};
  for (double n : t.n) t.gd.push_back(c(n));
  for (double n : {0.013, 0.5, 7.7}) EXPECT_NEAR(t(n), c(n), 1e-12 * c(n));
  EXPECT_EQ(t(20), 0);
}

// ISO 2631-1:1997 Table 3 (principal weightings, factors x 1000, at the nominal one-third-octave
// frequencies), transcribed from a public copy of the table (github, an ISO2631Analyzer script);
// its Wd at 10 Hz reads 212, where the standard's row (-13.9 dB) and the Annex A function give
// 202. The table has 3 significant figures; the Annex A functions with the parameters of
// weighting_parameters() reproduce it within 0.4 % (largest: Wd at 16 Hz, 0.33 %).
TEST(ComfortWeighting, Iso2631TableValues) {
  const std::vector<std::pair<double, double>> wk = {
      {0.1, 31.2}, {0.2, 121}, {0.4, 352}, {0.5, 418},  {0.8, 477},  {1.0, 482},  {1.6, 494}, {2.0, 531}, {3.15, 804},
      {4.0, 967},  {5.0, 1039}, {6.3, 1054}, {8.0, 1036}, {10.0, 988}, {12.5, 902}, {20, 636}, {40, 314}, {80, 132}};
  const std::vector<std::pair<double, double>> wd = {
      {0.1, 62.4}, {0.2, 243}, {0.4, 713}, {0.5, 853}, {0.8, 992}, {1.0, 1011}, {1.6, 968}, {2.0, 890}, {3.15, 642},
      {4.0, 512},  {6.3, 323}, {8.0, 253}, {10.0, 202}, {12.5, 161}, {20, 100}, {40, 49.4}, {80, 21.1}};
  for (auto [f, w] : wk) EXPECT_NEAR(1000 * std::abs(rt::comfort_weighting(rt::ComfortWeighting::Wk, f)), w, 0.004 * w) << "Wk " << f;
  for (auto [f, w] : wd) EXPECT_NEAR(1000 * std::abs(rt::comfort_weighting(rt::ComfortWeighting::Wd, f)), w, 0.004 * w) << "Wd " << f;
  // f6 = 3.32 Hz (printed in some copies of Annex A) misses Table 3 by 2 % below 2 Hz.
  rt::WeightingParameters other = rt::weighting_parameters(rt::ComfortWeighting::Wk);
  other.f6 = 3.32;
  EXPECT_GT(std::fabs(1000 * std::abs(rt::comfort_weighting(other, 1.0)) / 482 - 1), 0.015);
  EXPECT_NEAR(rt::vibration_total_value({1.4, 1.4, 1.0}, {0.1, 0.2, 0.3}), std::sqrt(1.96 * 0.01 + 1.96 * 0.04 + 0.09), 1e-15);
}

TEST(SvgPlot, LogTicksAtOneTwoFiveOrDecades) {
  EXPECT_EQ(rt::log_ticks(0.1, 30), (std::vector<double>{0.1, 0.2, 0.5, 1, 2, 5, 10, 20}));
  EXPECT_EQ(rt::log_ticks(0.01, 1000), (std::vector<double>{0.01, 0.1, 1, 10, 100, 1000}));
  EXPECT_EQ(rt::log_ticks(3, 4), (std::vector<double>{3, 4}));  // no tick inside: the ends
  EXPECT_TRUE(rt::log_ticks(0, 10).empty());
}

std::string write_road(const std::filesystem::path& dir, const std::string& text) { return write_file(dir / "road.toml", text); }
constexpr const char* kWheelZr = "[wheels]\nzr = { track = \"left\", distance = 0 }\n";
const std::string kWheel = kWheelZr;

TEST(PsdCommand, QuarterCarRmsAndComfortFiles) {
  auto dir = scratch_dir("psd-quarter-car");
  std::string road = write_road(dir, "[road]\nclass = \"C\"\ntracks = \"identical\"\n[wheels]\nzr = { track = \"left\", distance = 0 }\n");
  CliResult r = run({"psd", data_path("models/quarter_car.toml"), road, "--speed", "20", "--output", "zs''", "--output", "tyre",
                     "--comfort", "zs''=z", "-o", (dir / "out").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(read_file((dir / "out" / "psd.json").string()));
  double rms = j["rms"]["zs''"], weighted = j["comfort"][0]["weighted_rms"];
  EXPECT_GT(rms, 0);
  EXPECT_LT(weighted, rms);  // Wk <= 1.06 and well below 1 outside 4-12 Hz
  EXPECT_DOUBLE_EQ(j["vibration_total_value"].get<double>(), weighted);
  // The RMS in the JSON is the trapezoid integral of the CSV's PSD column.
  auto rows = read_csv((dir / "out" / "psd.csv").string());
  double sum = 0;
  for (size_t k = 1; k < rows.size(); ++k)
    sum += 0.5 * (std::stod(rows[k]["zs''"]) + std::stod(rows[k - 1]["zs''"])) *
           (std::stod(rows[k]["frequency_hz"]) - std::stod(rows[k - 1]["frequency_hz"]));
  EXPECT_NEAR(std::sqrt(sum), rms, 1e-7 * rms);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "psd.svg"));
  // Two axes: the weighted column integrates to each weighted RMS, and a_v = sqrt(sum (k a_w)^2)
  // with k = 1 for z and 1.4 for x (ISO 2631-1 7.2.3).
  r = run({"psd", data_path("models/quarter_car.toml"), road, "--speed", "20", "--comfort", "zs''=z", "--comfort", "zu''=x", "-o",
           (dir / "two").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(read_file((dir / "two" / "psd.json").string()));
  rows = read_csv((dir / "two" / "psd.csv").string());
  std::vector<double> aw;
  for (const char* col : {"zs'':Wk", "zu'':Wd"}) {
    double s2 = 0;
    for (size_t k = 1; k < rows.size(); ++k)
      s2 += 0.5 * (std::stod(rows[k][col]) + std::stod(rows[k - 1][col])) *
            (std::stod(rows[k]["frequency_hz"]) - std::stod(rows[k - 1]["frequency_hz"]));
    aw.push_back(std::sqrt(s2));
  }
  EXPECT_NEAR(j["comfort"][0]["weighted_rms"].get<double>(), aw[0], 1e-7 * aw[0]);
  EXPECT_NEAR(j["comfort"][1]["weighted_rms"].get<double>(), aw[1], 1e-7 * aw[1]);
  EXPECT_EQ(j["comfort"][1]["k"].get<double>(), 1.4);
  const double av = std::sqrt(aw[0] * aw[0] + 1.96 * aw[1] * aw[1]);
  EXPECT_NEAR(j["vibration_total_value"].get<double>(), av, 1e-7 * av);
  EXPECT_NE(r.out.find("vibration total value a_v"), std::string::npos) << r.out;
}

// The same road in time: the quarter car simulated over the synthesized profile. The harmonics
// sit at f_k = 0.5 + (k + 1/2) df with df = 0.1 Hz, so a 20 s window (2 / df) holds a whole number
// of periods of every harmonic and of every sum and difference of two: the time mean square over
// it is exactly sum G(f_k) |H_k|^2 df, the midpoint rule of the spectral integral (no
// statistical error); the window starts after 5 s, when the start-up transient (slowest decay
// about 1.9 /s) is below e^-9. Tolerance 1 %: that rule against the trapezoid rule on 4000
// log-spaced points.
void simulated_against_spectral(const std::string& name, const std::string& model, const std::string& road_text,
                                const std::vector<std::string>& outputs, rt::RoadExcitation road, const std::vector<std::string>& inputs) {
  auto dir = scratch_dir("road-time-" + name);
  write_road(dir, road_text);
  std::string list;
  for (const auto& o : outputs) list += (list.empty() ? "\"" : ", \"") + o + "\"";
  std::string scenario = write_file(dir / "random.toml", "[scenario]\nduration = 25\nstep = 0.001\nmethod = \"rkg\"\noutputs = [" + list +
                                                             "]\n[road]\nfile = \"road.toml\"\nspeed = 20\nseed = 7\nharmonics = 295\n"
                                                             "from = 0.5\nto = 30\n");
  SimulateRequest req;
  req.model_path = data_path(model);
  req.scenario_path = scenario;
  std::ostringstream err;
  std::vector<CaseRun> runs = run_scenario(req, err);
  ASSERT_EQ(runs.size(), 1u);
  std::vector<double> ms(outputs.size(), 0);
  long count = 0;
  for (const auto& row : runs[0].rows) {
    if (row[0] <= 5 + 1e-9) continue;  // (5, 25]: 20000 samples, 2 / df
    for (size_t o = 0; o < outputs.size(); ++o) ms[o] += row[o + 1] * row[o + 1];
    ++count;
  }
  ASSERT_EQ(count, 20000);
  Derivation d = derive_model_file(data_path(model));
  rt::FrequencyModel fm = frequency_model(d, inputs, outputs);
  road.speed = 20;
  rt::SpectralResult sp = rt::response_spectra(fm, road, rt::frequency_grid(0.5, 30, 4000, true));
  for (size_t o = 0; o < outputs.size(); ++o) {
    const double spectral = rt::spectral_rms(sp, static_cast<Eigen::Index>(o)), simulated = std::sqrt(ms[o] / count);
    EXPECT_NEAR(simulated, spectral, 0.01 * spectral) << name << " " << outputs[o];
  }
  // Deterministic for a seed: the same run twice gives the same samples.
  std::vector<CaseRun> again = run_scenario(req, err);
  EXPECT_EQ(again[0].rows[12345], runs[0].rows[12345]);
}

TEST(RoadSynthesis, SimulatedRmsEqualsTheSpectralRms) {
  rt::RoadExcitation road;
  rt::iso8608_class('C', 1.0, 2, 0, road.psd);
  road.wheels = {{0, 0, 0.0}};
  simulated_against_spectral("quarter_car", "models/quarter_car.toml", "[road]\nclass = \"C\"\n" + std::string(kWheelZr), {"zs", "zu", "tyre"},
                             road, {"zr"});
}

// Two tracks: the half car's front tyre on the left track, the rear one 2.6 m behind on the right,
// independent. One realization of the synthesized road has no left-right cross terms over 2 / df
// (the right track's harmonics sit between the left one's; its sum is the trapezoid rule), so it
// matches too.
TEST(RoadSynthesis, TwoIndependentTracksWithDelay) {
  rt::RoadExcitation road;
  rt::iso8608_class('B', 1.0, 2, 0, road.psd);
  road.coherence.kind = rt::TrackCoherence::Kind::independent;
  road.wheels = {{0, 0, 0.0}, {1, 1, 2.6}};
  simulated_against_spectral("half_car", "models/half_car.toml",
                             "[road]\nclass = \"B\"\ntracks = \"independent\"\n[wheels]\nyf = { track = \"left\", distance = 0 }\n"
                             "yr = { track = \"right\", distance = 2.6 }\n",
                             {"z", "th", "zf", "rear_suspension"}, road, {"yf", "yr"});
}

// Bad input: a located diagnostic, a non-zero exit code, nothing written.
struct BadCase {
  std::string name;
  std::vector<std::string> args;  // after the command; ROAD is replaced by the road file
  std::string road;               // road file text (empty: none)
  std::string message;            // part of the diagnostic
  int code;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, IsLocatedAndWritesNothing) {
  const BadCase& c = GetParam();
  auto dir = scratch_dir("frf-bad-" + c.name);
  std::vector<std::string> args = c.args;
  std::string road = c.road.empty() ? "" : write_road(dir, c.road);
  for (auto& a : args) {
    if (a == "ROAD") a = road;
    if (a == "QC") a = data_path("models/quarter_car.toml");
    if (a == "SERIES") a = data_path("models/series_springs.toml");
  }
  args.push_back("-o");
  args.push_back((dir / "out").string());
  CliResult r = run(args);
  EXPECT_EQ(r.code, c.code) << r.err;
  EXPECT_NE(r.err.find("error: " + c.message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}


INSTANTIATE_TEST_SUITE_P(
    FrfAndPsd, BadInput,
    ::testing::Values(
        BadCase{"zero_from", {"frf", "QC", "--input", "zr", "--output", "zs", "--from", "0", "--to", "10"}, "", "the band must start above 0 Hz", 1},
        BadCase{"negative_to", {"frf", "QC", "--input", "zr", "--output", "zs", "--from", "1", "--to", "-2"}, "", "the band must end above 0 Hz", 1},
        BadCase{"empty_band", {"frf", "QC", "--input", "zr", "--output", "zs", "--from", "5", "--to", "1"}, "", "empty band", 1},
        BadCase{"unknown_input", {"frf", "QC", "--input", "zq", "--output", "zs", "--from", "1", "--to", "2"}, "",
                "'zq' is neither a road input, a load nor a dynamic coordinate", 1},
        BadCase{"unknown_output", {"frf", "QC", "--input", "zr", "--output", "zz", "--from", "1", "--to", "2"}, "",
                "output 'zz' is neither a coordinate", 1},
        BadCase{"unknown_primed_output", {"frf", "QC", "--input", "zr", "--output", "zz''", "--from", "1", "--to", "2"}, "",
                "output 'zz''': 'zz' is not a dynamic coordinate", 1},
        BadCase{"force_without_system", {"frf", "SERIES", "--input", "F", "--output", "upper", "--from", "1", "--to", "2"}, "",
                "output 'upper': interaction forces of a model with massless coordinates or bonds is not supported yet", 3},
        BadCase{"class_outside", {"psd", "QC", "ROAD", "--speed", "10", "--output", "zs"}, "[road]\nclass = \"I\"\n" + kWheel,
                "road class 'I' is not an ISO 8608 class (A to H)", 2},
        BadCase{"zero_speed", {"psd", "QC", "ROAD", "--speed", "0", "--output", "zs"}, "[road]\nclass = \"C\"\n" + kWheel,
                "the speed must be positive", 1},
        BadCase{"table_not_increasing", {"psd", "QC", "ROAD", "--speed", "10", "--output", "zs"},
                "[road]\npsd = [[0.01, 1e-3], [0.1, 1e-5], [0.05, 1e-6]]\n" + kWheel, "psd: n must increase: 0.05 follows 0.1", 2},
        BadCase{"unknown_wheel", {"psd", "QC", "ROAD", "--speed", "10", "--output", "zs"},
                "[road]\nclass = \"C\"\n[wheels]\nzq = { track = \"left\", distance = 0 }\n", "'zq' is not a road input", 2},
        BadCase{"psd_empty_band", {"psd", "QC", "ROAD", "--speed", "10", "--output", "zs", "--from", "3", "--to", "3"},
                "[road]\nclass = \"C\"\n" + kWheel, "empty band: --from 3 Hz is not below --to 3 Hz", 1},
        BadCase{"psd_one_point", {"psd", "QC", "ROAD", "--speed", "10", "--output", "zs", "--points", "1"},
                "[road]\nclass = \"C\"\n" + kWheel, "a band needs at least 2 frequencies", 1},
        BadCase{"negative_distance", {"psd", "QC", "ROAD", "--speed", "10", "--output", "zs"},
                "[road]\nclass = \"C\"\n[wheels]\nzr = { track = \"left\", distance = \"-ms/100\" }\n", "distance -2.5 is negative", 2}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

// [model] length_unit: checked where written; without it, the length among [model] units; with
// neither, an ISO class is refused at its line (a table in the model's own units still works).
TEST(PsdCommand, ModelLengthUnit) {
  auto dir = scratch_dir("psd-length-unit");
  std::string qc = read_file(data_path("models/quarter_car.toml"));
  auto with_header = [&](const std::string& header) {
    std::string text = qc;
    text.replace(text.find("units = \"kg, m, s\""), std::string("units = \"kg, m, s\"").size(), header);
    return write_file(dir / "model.toml", text);
  };
  std::string road = write_road(dir, "[road]\nclass = \"C\"\n" + kWheel);
  std::string model = with_header("units = \"kg, m, s\"\nlength_unit = \"furlong\"");
  CliResult r = run({"psd", model, road, "--speed", "10", "--output", "zs", "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(model + ":4:15: error: unknown length_unit 'furlong' (m, cm, mm, ft, in)"), std::string::npos) << r.err;
  model = with_header("units = \"kg, s\"");
  r = run({"psd", model, road, "--speed", "10", "--output", "zs", "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(road + ":2:9: error: an ISO 8608 class needs the model's length unit"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // In millimetres the same physical road: the displacement RMS is 1000 times the metric one.
  CliResult metres = run({"psd", data_path("models/quarter_car.toml"), road, "--speed", "10", "--output", "zs", "-o", (dir / "m").string()});
  model = with_header("units = \"kg, m, s\"\nlength_unit = \"mm\"");
  CliResult mm = run({"psd", model, road, "--speed", "10000", "--output", "zs", "-o", (dir / "mm").string()});
  ASSERT_EQ(metres.code, 0) << metres.err;
  ASSERT_EQ(mm.code, 0) << mm.err;
  double rm = nlohmann::json::parse(read_file((dir / "m" / "psd.json").string()))["rms"]["zs"];
  double rmm = nlohmann::json::parse(read_file((dir / "mm" / "psd.json").string()))["rms"]["zs"];
  EXPECT_NEAR(rmm, 1000 * rm, 1e-9 * rmm);
}

// The located cases point at the line and column of the culprit in the road file.
TEST(PsdCommand, RoadFileErrorsCarryLineAndColumn) {
  auto dir = scratch_dir("psd-located");
  std::string road = write_road(dir, "[road]\nclass = \"C\"\ntracks = \"both\"\n" + kWheel);
  CliResult r = run({"psd", data_path("models/quarter_car.toml"), road, "--speed", "10", "--output", "zs", "-o", (dir / "out").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(road + ":3:10: error: tracks must be"), std::string::npos) << r.err;
  road = write_road(dir, "[road]\npsd = [[0.01, 1e-3], [0.1, 1e-5], [0.05, 1e-6]]\n" + kWheel);
  r = run({"psd", data_path("models/quarter_car.toml"), road, "--speed", "10", "--output", "zs", "-o", (dir / "out").string()});
  EXPECT_NE(r.err.find(road + ":2:35: error: psd: n must increase"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace eomc
