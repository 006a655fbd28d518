// u(t) = [y; y'; F] of an emitted solver from functions of time, one per named input: each road
// rate y' from the function given for it, or by central difference of its profile y.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

namespace eomc::rt {

class InputSignals {
 public:
  using Signal = std::function<double(double t)>;

  // u = [y; y'; the rest]: `road_inputs` profiles, their rates, then `inputs - 2 road_inputs`
  // other inputs (loads; a model with force laws adds its weight and tensions after them).
  InputSignals(int road_inputs, int inputs);
  // The sizes of an emitted solver: InputSignals::of<tractor::System>().
  template <class System>
  static InputSignals of() {
    return InputSignals(System::kRoadInputs, System::kInputs);
  }

  // Road input `index` (an input:: constant of the solver, below kRoadInputs) follows `profile`;
  // its rate (at index + kRoadInputs) is `rate` when given, else the central difference of
  // `profile` (central_difference). Throws std::invalid_argument for an index that is not a
  // road profile's (a rate's index included: give the rate as the third argument).
  InputSignals& road(int index, Signal profile, Signal rate = nullptr);
  // Any other input (a load) at `index`; throws std::invalid_argument for a road profile or rate.
  InputSignals& load(int index, Signal value);

  // u(t), resized to the solver's inputs; an input without a signal is zero. Usable as the
  // runtime's InputFunction (SimulationProblem::inputs, NonlinearProblem::inputs).
  void operator()(double t, Eigen::VectorXd& u) const;

  // The step of the central difference, relative to max(1, |t|): cbrt(machine epsilon), which
  // balances its truncation error (h^2 f'''/6) against rounding (eps f / h); about 1e-10 relative
  // for a smooth signal on the scale of seconds. At a kink of the profile (a bump's start) the
  // difference within h of it is the mean of the two slopes: give the rate where that matters.
  static constexpr double kRelativeStep = 6.0554544523933395e-06;
  static double central_difference(const Signal& f, double t);

 private:
  struct Road {
    int index;
    Signal profile, rate;
  };
  struct Other {
    int index;
    Signal value;
  };
  int road_inputs_, inputs_;
  std::vector<Road> roads_;
  std::vector<Other> others_;
};

}  // namespace eomc::rt
