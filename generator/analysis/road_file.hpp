// Road files: a random road profile (ISO 8608 class or a PSD table), the track coherence and
// which road input of the model is on which track, at which distance behind the first axle.
#pragma once

#include <string>
#include <vector>

#include "eomc/road_spectrum.hpp"
#include "model/model_ir.hpp"
#include "model/symbols.hpp"

namespace eomc {

struct RoadWheel {
  std::string input;  // a road input of the model
  int track = 0;      // 0 left, 1 right
  double distance = 0;
  SourceLoc loc;
};

struct RoadFile {
  std::string file, description;
  std::string road_class;   // "A".."H", or empty for a table
  std::string length_unit;  // the model's, used for the class values
  rt::RoadPsd psd;          // in the model's length unit
  rt::TrackCoherence coherence;
  std::vector<RoadWheel> wheels;
  SourceLoc loc;
};

// The model's length unit: [model] length_unit, else the first of m, cm, mm, ft, in among the
// comma-separated [model] units ("lb, ft, s" -> ft); empty when neither says.
std::string model_length_unit(const Model& model);

// Reads and validates a road file against a model (its road inputs, its parameters for the
// distances, its length unit for an ISO class). Throws ModelError at file:line:col.
RoadFile load_road(const std::string& path, const Model& model, const SymbolTable& symbols);

}  // namespace eomc
