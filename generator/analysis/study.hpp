// Studies (eomc simulate --samples / --sweep): a study of one scenario case over many parameter points
// (Monte Carlo draws or a grid) without re-deriving: the model is derived and checked once per
// topology, compiled to a model program, and every point is evaluated and integrated
// numerically, on all cores. A point's result depends only on its parameters (and the seed),
// never on the thread that ran it, so the files are the same bytes for any number of threads.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "analysis/simulation.hpp"
#include "analysis/sweep.hpp"
#include "eomc/statistics.hpp"

namespace eomc {

// NAME=uniform:LOW:HIGH, NAME=normal:MEAN:SD or NAME=lognormal:MU:SIGMA (of the logarithm).
struct ParameterDraw {
  std::string name;
  rt::Distribution distribution;
};
ParameterDraw parse_draw(const std::string& text);

// A scalar result of each point: peak:OUTPUT (the largest |value| over every integration
// step), rms:OUTPUT (root mean square over every step), or f1 (the lowest natural frequency
// above the zero modes, Hz). OUTPUT is a coordinate or an interaction force of the scenario's
// outputs.
struct StudyStatistic {
  enum class Kind { peak, rms, first_frequency };
  Kind kind = Kind::peak;
  std::string output;  // empty for f1
  std::string label;   // "peak:x10"
};
StudyStatistic parse_statistic(const std::string& text);

// The limits of a study, checked before anything is allocated.
inline constexpr int max_study_points = 10'000'000;  // --samples (a grid's N is at most 999999)
inline constexpr int max_study_threads = 1024;       // --threads

struct StudyRequest {
  SimulateRequest simulate;           // model, scenario, case (only_case; default the first), method, step, --set
  std::vector<ParameterDraw> draws;   // Monte Carlo: parameters drawn per sample ...
  int samples = 0;
  std::uint64_t seed = 1;
  std::vector<SweepAxis> sweep;       // ... or a grid of points (advanced together)
  std::vector<StudyStatistic> statistics;
  int threads = 0;                    // 0: every core
};

struct StudyResult {
  std::string case_name;
  std::vector<std::string> parameter_names, statistic_labels;
  std::vector<std::vector<double>> parameters;  // per point
  std::vector<std::vector<double>> statistics;  // per point, per statistic
  std::vector<rt::Summary> summaries;           // per statistic
  size_t topologies = 0;
};

// Runs the study; a failing point stops it with a ModelError naming the point and its values.
// Under MPI, only rank 0's result holds every point's statistics.
StudyResult run_study(const StudyRequest& req, std::ostream& err);

}  // namespace eomc
