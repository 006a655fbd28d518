// The scene of `eomc view`: a derived model's bodies, elements and small-motion kinematics as
// plain numbers, with its modes or its runs, ready to be drawn (view_html.hpp writes it out).
#pragma once

#include <array>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <ginac/ginac.h>

#include "analysis/modes.hpp"
#include "analysis/simulation.hpp"
#include "derive/pipeline.hpp"

namespace eomc {

// A body at rest: G in the global axes, its size and how each coordinate moves it.
struct SceneBody {
  std::string name, description;
  double mass = 0;
  Eigen::Vector3d G = Eigen::Vector3d::Zero();
  bool positioned = false;         // G from the model's `position` (else laid out by view_layout)
  std::string shape = "ellipsoid";  // "ellipsoid" or "box" (the model's `shape`)
  Eigen::Vector3d half_size = Eigen::Vector3d::Ones();  // semi-axes, or half edges of the box
  std::vector<std::pair<std::string, Eigen::Vector3d>> points;  // relative to G
  // Per model coordinate (columns in the model's order): translation of G and small rotation
  // of the body for a unit value of that coordinate. u_P = T q + (R q) x r.
  Eigen::MatrixXd T, R;
};

// An element at rest, by its ends. An end on a body is a point relative to its G (the element's
// own point, or G itself when the element has no points), an end on the ground a fixed position.
struct SceneEnd {
  std::string body;  // empty: ground
  Eigen::Vector3d r = Eigen::Vector3d::Zero();  // relative to the body's G, or the ground position
  std::string input;  // a road input moving this ground end along the element's axis
};
struct SceneElement {
  // "spring", "damper", "spring_damper", "contact" (a spring that lifts off), "beam", "torsion", "beam2"
  std::string name, kind;
  std::array<SceneEnd, 2> ends;
  int axis = -1;  // global axis of a spring or beam (0 X, 1 Y, 2 Z), -1 when none
  int sign = 1;
};

struct SceneMode {
  double frequency_hz = 0, eigenvalue = 0;
  bool zero_mode = false;
  Eigen::VectorXd shape;  // over every model coordinate (0 on a condensed massless one)
  std::vector<std::pair<std::string, double>> dominant;  // the largest components, largest first
};
struct SceneDampedMode {
  double re = 0, im = 0, natural_hz = 0, damped_hz = 0, damping_ratio = 0;
  bool zero_mode = false;
};

// A run: the coordinates of every kept frame (model order), the road inputs that move ground
// ends, the chosen outputs, events and lift-off intervals.
struct SceneRun {
  std::string method;
  std::vector<double> t;                          // per frame
  Eigen::MatrixXd q;                              // frames x model coordinates
  std::map<std::string, std::vector<double>> inputs;  // road input -> value per frame
  std::vector<std::string> columns;               // outputs
  std::vector<std::vector<double>> rows;          // t then outputs, per kept sample
  std::vector<std::pair<double, std::string>> events;
  struct Loss {
    std::string contact;
    double from = 0, to = 0;
  };
  std::vector<Loss> loss;
  std::vector<std::string> plot;  // the scenario's plot columns (first one plotted first)
};

// One case: its geometry at the case's parameters, and its modes and/or its run.
struct SceneCase {
  std::string name;
  std::vector<std::string> coordinates, coordinate_units;  // the model's at this case (its topology)
  std::vector<SceneBody> bodies;
  std::vector<SceneElement> elements;
  double scale = 1;  // a length of the model's size: the largest extent of the laid-out scene
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // drawn up: against gravity or the ground springs
  bool has_modes = false;
  std::vector<SceneMode> modes;
  std::vector<SceneDampedMode> damped;
  bool has_run = false;
  SceneRun run;
};

struct Scene {
  std::string model_file, name, title, units;
  std::vector<SceneCase> cases;
};

// The geometry of a derivation at its parameter values (bodies laid out, elements by their ends).
SceneCase scene_geometry(const Derivation& d);
// The modes of a report on that geometry's coordinates.
void add_modes(SceneCase& c, const Derivation& d, const ModesReport& r);
// A run on it: frames thinned to at most `max_frames`, rows to at most `max_rows`.
void add_run(SceneCase& c, const Derivation& d, const Scenario& sc, const CaseRun& run, size_t max_frames = 1500,
             size_t max_rows = 2000);

struct ViewRequest {
  std::string model_path, scenario_path;  // no scenario: the modes
  std::map<std::string, GiNaC::numeric> overrides;
  bool modes = false;  // with a scenario: the modes of every case too
  double zero_tolerance = 1e-10;
  bool skip_check = false;
};

// The scene of a request: run_modes and/or run_scenario, each case's geometry derived at its
// parameters. Throws ModelError as those do; warnings to `err`.
Scene build_scene(const ViewRequest& req, std::ostream& err);

// The laid-out positions of G (view_layout.cpp): the model's `position`s, then what connections,
// beam sections and elements imply from bodies already placed; also the drawn up direction.
void lay_out(SceneCase& c, const Derivation& d);

}  // namespace eomc
