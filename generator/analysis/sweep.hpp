// The modal analysis over a range of parameter values (the shuttle's
// natural frequencies against the Booster liquid level, the report's Figure 6).
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "model/model_ir.hpp"

namespace eomc {

// One swept parameter: NAME=FROM:TO:N, N equally spaced values from FROM to TO inclusive.
struct SweepAxis {
  std::string name;
  GiNaC::numeric from, to;
  int points = 0;
  GiNaC::numeric value(int k) const;  // exact: from + (to - from) k / (points - 1)
};

// Parses "NAME=FROM:TO:N"; a malformed one is a usage error (exit code 1).
SweepAxis parse_sweep_axis(const std::string& text);

struct SweepRequest {
  std::string model_path;
  std::map<std::string, GiNaC::numeric> overrides;  // --set, applied at every point
  std::vector<SweepAxis> axes;                      // advanced together (same N): point k sets each axis to its k-th value
  int modes = 8;                                    // frequencies per point: the lowest elastic ones ...
  double min_hz = 0;                                // ... at or above this frequency (e.g. 5 leaves out 1-3 Hz slosh modes)
  double zero_tolerance = 1e-10;
  bool skip_check = false;
};

// One point's result: the swept parameters' values and the lowest elastic frequencies at or
// above min_hz (at most `modes`).
struct SweepPoint {
  std::vector<double> values;
  std::vector<double> frequencies;
};

struct SweepResult {
  Model model;                     // the model file as loaded, for the callers' files
  std::vector<SweepPoint> points;  // in point order (every point on rank 0; this rank's elsewhere)
  size_t topologies = 0;           // derivations made (on this rank)
  double seconds = 0;              // spent on this rank's points
};

// Derives and checks the model once per topology (the items its `when` conditions keep; a
// condition may change the topology between two points) and evaluates every point exactly from
// that derivation (TopologyCache); prints "[k/N] NAME=VALUE ... (s)" to `err` per point. Points
// are spread over the MPI ranks (point k on rank k mod size) and gathered on rank 0. A failing
// point stops the sweep with the point named in the diagnostic and its own exit code; the
// ranks that do not own it throw ExitQuietly with that code.
SweepResult run_sweep(const SweepRequest& req, std::ostream& err);

}  // namespace eomc
