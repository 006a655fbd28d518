// InputSignals: u(t) = [y; y'; F] from named input functions, rates given or by central difference,
// and the emitted solver's named indices it is used with.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "eomc/input_signals.hpp"
#include "tractor/tractor.hpp"

namespace {

using eomc::rt::InputSignals;
namespace tractor = eomc::generated::tractor;

TEST(InputSignals, GivenRatesAreUsedAsGivenAndOtherInputsAreZero) {
  InputSignals s(3, 8);  // y0 y1 y2, their rates, two loads
  s.road(1, [](double t) { return std::sin(t); }, [](double t) { return std::cos(t); });
  s.load(7, [](double t) { return 2 * t; });
  Eigen::VectorXd u;
  s(0.3, u);
  ASSERT_EQ(u.size(), 8);
  EXPECT_EQ(u[1], std::sin(0.3));
  EXPECT_EQ(u[4], std::cos(0.3));  // the rate of road input 1 sits at 3 + 1
  EXPECT_EQ(u[7], 0.6);
  for (int i : {0, 2, 3, 5, 6}) EXPECT_EQ(u[i], 0.0) << i;
}

TEST(InputSignals, MissingRatesAreCentralDifferencesWithinTheirTruncationError) {
  InputSignals s(1, 2);
  s.road(0, [](double t) { return 0.2 * std::sin(4.61 * t); });
  Eigen::VectorXd u;
  // h = cbrt(eps) max(1, |t|): truncation h^2 |f'''| / 6 ~ 1e-10 and rounding eps |f| / h ~ 1e-11 at
  // t of order 1; both grow with |t|, so the bound is relative to max(1, |t|)^2.
  for (double t : {0.0, 0.01, 0.5, 3.0, 250.0}) {
    s(t, u);
    const double want = 0.2 * 4.61 * std::cos(4.61 * t), scale = std::max(1.0, std::abs(t));
    EXPECT_NEAR(u[1], want, 2e-9 * scale * scale) << "t = " << t;
  }
  EXPECT_DOUBLE_EQ(InputSignals::kRelativeStep, std::cbrt(std::numeric_limits<double>::epsilon()));
}

TEST(InputSignals, IndicesOutsideTheirPartAreRefused) {
  InputSignals s(2, 5);
  auto f = [](double) { return 1.0; };
  try {
    s.road(3, f);  // the rate of road input 1
    FAIL() << "a rate index was accepted as a road profile";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is the rate of road input 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(s.road(-1, f), std::invalid_argument);
  EXPECT_THROW(s.load(1, f), std::invalid_argument);  // a road profile, not a load
  EXPECT_THROW(s.load(5, f), std::invalid_argument);
  EXPECT_THROW(s.road(0, nullptr), std::invalid_argument);
  EXPECT_THROW(InputSignals(3, 5), std::invalid_argument);  // 5 inputs cannot hold 3 profiles and 3 rates
}

// The tractor's bump through the named constants equals u assembled by hand at the documented
// input order (y11 y12 y13 y21 ... y33 is 9th, its rate 18 later).
TEST(InputSignals, TheTractorsBumpByNameEqualsTheHandAssembledInputs) {
  EXPECT_EQ(tractor::input::y33, 8);
  EXPECT_EQ(tractor::input::y73, 14);
  EXPECT_EQ(tractor::input::y33_dot, 8 + tractor::System::kRoadInputs);
  EXPECT_EQ(tractor::input::FDB1, 2 * tractor::System::kRoadInputs);
  EXPECT_STREQ(tractor::System::kInputNames[tractor::input::y73_dot], "y73_dot");
  auto y = [](double t) { return t >= 0 && t <= 0.6815 ? -0.416 * std::sin(4.61 * t) : 0.0; };
  auto y_rate = [](double t) { return t >= 0 && t <= 0.6815 ? -0.416 * 4.61 * std::cos(4.61 * t) : 0.0; };
  auto s = InputSignals::of<tractor::System>();
  s.road(tractor::input::y33, y, y_rate).road(tractor::input::y73, y);  // y73's rate by difference
  Eigen::VectorXd u;
  for (double t : {-0.1, 0.2, 0.6, 0.9}) {
    s(t, u);
    Eigen::VectorXd want = Eigen::VectorXd::Zero(39);
    want[8] = want[14] = y(t);
    want[26] = want[32] = y_rate(t);
    ASSERT_EQ(u.size(), 39);
    EXPECT_EQ(u.head(32), want.head(32)) << "t = " << t;
    EXPECT_NEAR(u[32], want[32], 1e-9) << "t = " << t;
    EXPECT_EQ(u.tail(6), want.tail(6));
  }
}

}  // namespace
