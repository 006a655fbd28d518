// Modal analysis: natural frequencies, damping ratios, mode shapes and energy shares of a model.
#pragma once

#include <map>
#include <ostream>
#include <string>

#include <ginac/ginac.h>

#include "check/zero_modes.hpp"
#include "derive/pipeline.hpp"
#include "eomc/modal_analysis.hpp"

namespace eomc {

struct ModesRequest {
  std::string model_path, scenario_path;  // scenario: one analysis per case (optional)
  std::map<std::string, GiNaC::numeric> overrides;
  double zero_tolerance = 1e-10;
  bool skip_check = false;
};

struct ModesReport {
  std::string case_name;
  rt::ModalResult modes;
  std::vector<std::string> coordinates, bodies;
  std::vector<std::vector<double>> energy;  // per undamped mode, per body
  ZeroModeNames zero_names;                 // rigid-body and stiffness-free zero modes
};

// The modal analysis of a derivation at its parameter values (body shares from the
// Newton-Euler route's per-body mass matrices).
ModesReport analyse_modes(const Derivation& d, double zero_tolerance);
// The same at other parameter values of the derivation's topology (a study point).
ModesReport analyse_modes(const Derivation& d, const SolvedSystem& solved, const GiNaC::exmap& values, double zero_tolerance);

// Every case of the request's scenario (or one unnamed case without one): derived, checked by
// both routes unless skipped, analysed. Sanity warnings and the skip-check warning go to `err`.
// `model` is the model file as loaded, for the callers' tables and files.
struct ModesRun {
  Model model;
  std::vector<ModesReport> cases;
};
ModesRun run_modes(const ModesRequest& req, std::ostream& err);

}  // namespace eomc
