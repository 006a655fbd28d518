// Road response spectra: response PSDs and RMS values of a model driven over a random road at a speed, with
// ISO 2631-1 weighted ride-comfort values.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "analysis/road_file.hpp"
#include "derive/pipeline.hpp"
#include "eomc/comfort_weighting.hpp"
#include "eomc/road_spectrum.hpp"

namespace eomc {

// A comfort request "x3''=z": an acceleration output and its axis on the seated person; z is
// weighted by Wk with k = 1, x and y by Wd with k = 1.4 (ISO 2631-1:1997 7.2.3, the seated
// person's multiplying factors for the vibration total value; 8.2.3 for comfort uses k = 1 on
// the seat surface, so a comfort total from the JSON's per-axis values is sqrt(sum a_w^2)).
struct ComfortAxis {
  std::string output;
  char axis = 'z';
  rt::ComfortWeighting weighting = rt::ComfortWeighting::Wk;
  double k = 1;
};
ComfortAxis parse_comfort(const std::string& text);

struct PsdRequest {
  std::string model_path, road_path;
  std::map<std::string, GiNaC::numeric> overrides;
  std::vector<std::string> outputs;
  std::vector<std::string> comfort;  // "NAME=AXIS"
  double speed = 0;                  // model length unit per second
  double from = 0.5, to = 50;
  int points = 1000;
  bool skip_check = false;
};

struct PsdRun {
  RoadFile road;
  rt::RoadExcitation excitation;
  rt::FrequencyModel model;
  rt::SpectralResult spectra;
  std::vector<double> rms;                 // per output, over the band
  std::vector<ComfortAxis> comfort;
  std::vector<double> weighted_rms;        // per comfort axis
  double total_value = 0;                  // a_v
  std::vector<double> natural_hz;
  std::string model_name;      // [model] name
  std::string length_unit;     // the model's (road_file.hpp), empty when it states none
  std::map<std::string, std::string> coordinate_units;  // for the plot labels
  double meters_per_unit = 0;  // of that unit, 0 when it states none
};

// Derives, checks (unless skipped) and computes; throws ModelError for bad input; writes nothing.
PsdRun run_psd(const PsdRequest& req, std::ostream& err);

}  // namespace eomc
