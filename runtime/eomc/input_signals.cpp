// Building u(t) from named input functions, road rates analytic or by central difference.
#include "eomc/input_signals.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace eomc::rt {

InputSignals::InputSignals(int road_inputs, int inputs) : road_inputs_(road_inputs), inputs_(inputs) {
  if (road_inputs < 0 || inputs < 2 * road_inputs)
    throw std::invalid_argument("InputSignals: " + std::to_string(inputs) + " inputs cannot hold " + std::to_string(road_inputs) +
                                " road profiles and their rates");
}

InputSignals& InputSignals::road(int index, Signal profile, Signal rate) {
  if (index >= road_inputs_ && index < 2 * road_inputs_)
    throw std::invalid_argument("InputSignals::road: input " + std::to_string(index) + " is the rate of road input " +
                                std::to_string(index - road_inputs_) + "; give the rate as the third argument of road()");
  if (index < 0 || index >= road_inputs_)
    throw std::invalid_argument("InputSignals::road: input " + std::to_string(index) + " is not a road profile (the model has " +
                                std::to_string(road_inputs_) + ")");
  if (!profile) throw std::invalid_argument("InputSignals::road: input " + std::to_string(index) + " has an empty profile");
  std::erase_if(roads_, [&](const Road& r) { return r.index == index; });  // the last call wins
  roads_.push_back({index, std::move(profile), std::move(rate)});
  return *this;
}

InputSignals& InputSignals::load(int index, Signal value) {
  if (index < 2 * road_inputs_ || index >= inputs_)
    throw std::invalid_argument("InputSignals::load: input " + std::to_string(index) + " is not a load (loads are inputs " +
                                std::to_string(2 * road_inputs_) + " to " + std::to_string(inputs_ - 1) + ")");
  if (!value) throw std::invalid_argument("InputSignals::load: input " + std::to_string(index) + " has an empty signal");
  std::erase_if(others_, [&](const Other& o) { return o.index == index; });
  others_.push_back({index, std::move(value)});
  return *this;
}

double InputSignals::central_difference(const Signal& f, double t) {
  const double h = kRelativeStep * std::max(1.0, std::abs(t));
  // The step as the machine represents it, so that the quotient divides by the exact spacing.
  const volatile double up = t + h, down = t - h;
  return (f(up) - f(down)) / (up - down);
}

void InputSignals::operator()(double t, Eigen::VectorXd& u) const {
  u.setZero(inputs_);
  for (const Road& r : roads_) {
    u[r.index] = r.profile(t);
    u[road_inputs_ + r.index] = r.rate ? r.rate(t) : central_difference(r.profile, t);
  }
  for (const Other& o : others_) u[o.index] = o.value(t);
}

}  // namespace eomc::rt
