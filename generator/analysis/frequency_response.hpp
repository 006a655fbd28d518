// Frequency response: complex responses H(j w) from named inputs to named outputs of a derived model.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "derive/pipeline.hpp"
#include "eomc/frequency_response.hpp"

namespace eomc {

// Output names: a coordinate "x10" (displacement), "x10'" (velocity), "x10''" (acceleration); an
// interaction force or moment of the Newton-Euler route ("K11", "axle_left_inner.tip.FZ"); a
// road input "y13" (its own displacement, 1 per unit of itself). Input names: a road input (its
// displacement together with its rate, the column B_y + j w B_ydot), a load (B_F), or a dynamic
// coordinate (a unit generalized force on it: the unit column; for models without inputs).
// Unknown names, or a force of a model without an interaction system, are usage errors located
// at `where` (the option that named them).
rt::FrequencyModel frequency_model(const Derivation& d, const std::vector<std::string>& inputs,
                                   const std::vector<std::string>& outputs, const std::string& where_inputs = "--input",
                                   const std::string& where_outputs = "--output");

// The undamped natural frequencies (Hz) of the derivation's elastic modes (zero modes left out).
std::vector<double> natural_frequencies_hz(const Derivation& d);

// The frequency grid with the command line's checks: 0 < from < to, 2 <= points <=
// max_frequency_points. Throws a usage error naming the option.
inline constexpr int max_frequency_points = 1'000'000;
std::vector<double> checked_grid(double from, double to, int points, bool log);
// A response per frequency of `rows` x `cols` complex values, at most max_spectrum_values in
// all (about 800 MB), checked before they are allocated (a usage error at --points).
inline constexpr double max_spectrum_values = 5e7;
void require_spectra_fit(size_t frequencies, size_t rows, size_t cols);

struct FrfRequest {
  std::string model_path, scenario_path;  // scenario: one response per case (optional)
  std::map<std::string, GiNaC::numeric> overrides;
  std::vector<std::string> inputs, outputs;
  double from = 0, to = 0;
  int points = 200;
  bool log = false;     // log-spaced frequencies
  bool skip_check = false;
};

// One case's responses: the frequency model, H at every grid frequency (points where the
// dynamic stiffness is singular flagged, not dropped) and the undamped natural frequencies.
struct FrfCase {
  std::string name;  // the scenario case, empty without a scenario
  size_t coordinates = 0;
  rt::FrequencyModel model;
  std::vector<rt::FrequencyPoint> points;
  std::vector<double> natural_hz;
};

// Per scenario case (or once): derived, checked unless skipped, evaluated on the grid. A
// singular frequency is named on `err` with the nearest natural frequency. `model` is the
// model file as loaded, for the callers' file names and titles.
struct FrfRun {
  Model model;
  std::vector<FrfCase> cases;
};
FrfRun run_frf(const FrfRequest& req, std::ostream& err);

}  // namespace eomc
