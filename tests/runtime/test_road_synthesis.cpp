// The synthesized road (road_synthesis.hpp) against its spectrum: the time mean square over
// the window 2 / df is the PSD's midpoint sum exactly (one realization), and that sum is the
// PSD's integral over the band up to the midpoint rule's error; the same seed gives the same
// road, the wheel delays are exactly distance / speed, identical tracks are identical and
// independent ones uncorrelated over the window.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "eomc/road_synthesis.hpp"

namespace {

using eomc::rt::RoadExcitation;
using eomc::rt::RoadSynthesis;
using eomc::rt::TrackCoherence;

constexpr double from_hz = 1, to_hz = 20, speed = 10;
constexpr int harmonics = 190;  // df = 0.1 Hz; 4 from / df = 40, an integer
constexpr double df = (to_hz - from_hz) / harmonics;

// ISO 8608 class B as a straight line (waviness 2): Gd(n) = gd0 (n0 / n)^2, so the temporal
// PSD is G(f) = Gd(f / v) / v = C / f^2 with C = gd0 n0^2 v.
RoadExcitation road(TrackCoherence::Kind coherence) {
  RoadExcitation r;
  r.psd.gd0 = 64e-6;
  r.psd.n0 = 0.1;
  r.psd.waviness = 2;
  r.coherence.kind = coherence;
  r.speed = speed;
  r.wheels = {{0, 0, 0.0}, {1, 1, 0.0}, {2, 0, 2.5}};
  return r;
}
const std::vector<std::pair<int, int>> columns = {{0, 3}, {1, 4}, {2, 5}};
constexpr double C = 64e-6 * 0.1 * 0.1 * speed;

// The time mean of f(t) over one window T = 2 / df by M equally spaced samples: every product
// of two harmonics has a frequency that is a multiple of df / 2 = 1 / T, at most 2 * 20 Hz,
// so M > 2 * 20 * T = 800 samples make the mean exact up to rounding.
template <class F>
double window_mean(F&& f) {
  const double T = 2 / df;
  const int M = 4096;
  double sum = 0;
  for (int i = 0; i < M; ++i) sum += f(T * i / M);
  return sum / M;
}

TEST(RoadSynthesisDirect, MeanSquareIsThePsdIntegral) {
  const RoadExcitation r = road(TrackCoherence::Kind::independent);
  const RoadSynthesis s = eomc::rt::synthesize_road(r, columns, from_hz, to_hz, harmonics, 7);
  ASSERT_EQ(s.omega.size(), static_cast<size_t>(harmonics));
  // The midpoint sum: sum A_k^2 / 2 = sum G(f_k) df.
  double midpoint = 0;
  for (size_t k = 0; k < s.amplitude.size(); ++k) midpoint += 0.5 * s.amplitude[k] * s.amplitude[k];
  const double ms = window_mean([&](double t) {
    double z, zd;
    s.track(0, t, z, zd);
    return z * z;
  });
  // One realization, exact over the window: rounding only (4096 terms, 1e-12 relative).
  EXPECT_NEAR(ms, midpoint, 1e-12 * midpoint);
  // The integral of C / f^2 over [1, 20] Hz is C (1 - 1/20); the midpoint rule misses it by
  // df^2 / 24 (G'(b) - G'(a)) to leading order (Euler-Maclaurin; the next term is 4e-3 of
  // it here), G' = -2 C / f^3.
  const double integral = C * (1 / from_hz - 1 / to_hz);
  const double leading = df * df / 24 * (-2 * C / std::pow(to_hz, 3) + 2 * C / std::pow(from_hz, 3));
  EXPECT_NEAR(integral - midpoint, leading, 0.01 * std::abs(leading));
  EXPECT_NEAR(midpoint, integral, 1e-3 * integral);  // the rule itself: 9e-4 relative
  // The rate's mean square is sum (w_k A_k)^2 / 2, likewise exact over the window.
  double rate = 0;
  for (size_t k = 0; k < s.amplitude.size(); ++k) rate += 0.5 * std::pow(s.omega[k] * s.amplitude[k], 2);
  const double ms_rate = window_mean([&](double t) {
    double z, zd;
    s.track(0, t, z, zd);
    return zd * zd;
  });
  EXPECT_NEAR(ms_rate, rate, 1e-12 * rate);
}

TEST(RoadSynthesisDirect, SameSeedSameRoad) {
  const RoadExcitation r = road(TrackCoherence::Kind::independent);
  const RoadSynthesis a = eomc::rt::synthesize_road(r, columns, from_hz, to_hz, harmonics, 42);
  const RoadSynthesis b = eomc::rt::synthesize_road(r, columns, from_hz, to_hz, harmonics, 42);
  const RoadSynthesis c = eomc::rt::synthesize_road(r, columns, from_hz, to_hz, harmonics, 43);
  EXPECT_EQ(a.phase_left, b.phase_left);
  EXPECT_EQ(a.phase_right, b.phase_right);
  EXPECT_NE(a.phase_left, c.phase_left);
  for (double ph : a.phase_left) {
    EXPECT_GE(ph, 0.0);
    EXPECT_LT(ph, 2 * std::numbers::pi);
  }
  // std::mt19937_64 is specified by the standard: its first output for seed 42 is fixed, so the
  // first phase is 2 pi (x >> 11) 2^-53 on every platform.
  std::mt19937_64 gen(42);
  EXPECT_EQ(a.phase_left[0], 2 * std::numbers::pi * static_cast<double>(gen() >> 11) * 0x1.0p-53);
  double za, zb, d;
  a.track(1, 3.7, za, d);
  b.track(1, 3.7, zb, d);
  EXPECT_EQ(za, zb);
}

TEST(RoadSynthesisDirect, WheelDelaysAreExact) {
  const RoadExcitation r = road(TrackCoherence::Kind::independent);
  const RoadSynthesis s = eomc::rt::synthesize_road(r, columns, from_hz, to_hz, harmonics, 3);
  ASSERT_EQ(s.wheels.size(), 3u);
  EXPECT_EQ(s.wheels[2].delay, 0.25);  // 2.5 m at 10 m/s
  EXPECT_EQ(s.wheels[2].y_column, 2);
  EXPECT_EQ(s.wheels[2].ydot_column, 5);
  for (double t : {0.0, 0.25, 1.3, 17.77}) {
    Eigen::VectorXd u = Eigen::VectorXd::Constant(6, 1.0);  // add_inputs adds to what is there
    s.add_inputs(t, u);
    double z0, zd0, z1, zd1, z2, zd2;
    s.track(0, t, z0, zd0);
    s.track(1, t, z1, zd1);
    s.track(0, t - 0.25, z2, zd2);
    EXPECT_EQ(u[0], 1 + z0);
    EXPECT_EQ(u[3], 1 + zd0);
    EXPECT_EQ(u[1], 1 + z1);
    EXPECT_EQ(u[4], 1 + zd1);
    EXPECT_EQ(u[2], 1 + z2);  // the rear wheel sees the front's profile 0.25 s later
    EXPECT_EQ(u[5], 1 + zd2);
  }
}

TEST(RoadSynthesisDirect, CoherenceOfTheTracks) {
  // Identical tracks: the right track is the left one, bit for bit.
  const RoadSynthesis same = eomc::rt::synthesize_road(road(TrackCoherence::Kind::identical), columns, from_hz, to_hz, harmonics, 5);
  for (double t : {0.0, 0.9, 11.1}) {
    double zl, dl, zr, dr;
    same.track(0, t, zl, dl);
    same.track(1, t, zr, dr);
    EXPECT_EQ(zl, zr);
    EXPECT_EQ(dl, dr);
  }
  // Independent tracks: uncorrelated over the window (their frequencies differ by odd
  // multiples of df / 2), and the right track's mean square is its own trapezoid sum.
  const RoadSynthesis ind = eomc::rt::synthesize_road(road(TrackCoherence::Kind::independent), columns, from_hz, to_hz, harmonics, 5);
  double left = 0, right = 0;
  for (double a : ind.amplitude) left += 0.5 * a * a;
  for (double a : ind.amplitude_right) right += 0.5 * a * a;
  const double cross = window_mean([&](double t) {
    double zl, dl, zr, dr;
    ind.track(0, t, zl, dl);
    ind.track(1, t, zr, dr);
    return zl * zr;
  });
  const double ms_right = window_mean([&](double t) {
    double z, d;
    ind.track(1, t, z, d);
    return z * z;
  });
  EXPECT_NEAR(cross, 0.0, 1e-12 * left);
  EXPECT_NEAR(ms_right, right, 1e-12 * right);
  // The trapezoid sum of C / f^2 is within df^2 / 12 (G'(b) - G'(a)) of the integral (twice
  // the midpoint rule's error, the other sign): 1.8e-3 relative; asserted 3e-3.
  const double integral = C * (1 / from_hz - 1 / to_hz);
  EXPECT_NEAR(right, integral, 3e-3 * integral);
}

}  // namespace
