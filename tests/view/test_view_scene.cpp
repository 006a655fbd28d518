// The scene of eomc view against the derivation: body kinematics rebuild the derived mass matrix,
// mode shapes are run_modes's eigenvectors, positions are the model's, the layout keeps
// connections closed, the page inlines everything it needs, and the command writes it or nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/modes.hpp"
#include "commands/cli.hpp"
#include "derive/solve.hpp"
#include "test_helpers.hpp"
#include "view/view_html.hpp"
#include "view/view_scene.hpp"

namespace {

using namespace eomc::testing;

const eomc::SceneBody& body(const eomc::SceneCase& c, const std::string& name) {
  for (const auto& b : c.bodies)
    if (b.name == name) return b;
  throw std::runtime_error("no body " + name);
}

Eigen::Vector3d point(const eomc::SceneBody& b, const std::string& name) {
  for (const auto& [n, r] : b.points)
    if (n == name) return b.G + r;
  throw std::runtime_error("no point " + name);
}

// sum over bodies of m T^T T + R^T I R is the Lagrange route's mass matrix: the scene moves each
// body exactly as the derivation does.
TEST(ViewScene, BodyKinematicsRebuildTheDerivedMassMatrix) {
  for (const char* model : {"models/tractor.toml", "models/shuttle.toml"}) {
    eomc::Derivation d = eomc::derive_model_file(source_path(model));
    eomc::SceneCase c = eomc::scene_geometry(d);
    const GiNaC::exmap values = d.symbols->parameter_values();
    const Eigen::MatrixXd M = eomc::to_eigen(eomc::numeric_matrix(d.lagrange.M, values));
    Eigen::MatrixXd rebuilt = Eigen::MatrixXd::Zero(M.rows(), M.cols());
    for (const eomc::SceneBody& b : c.bodies) {
      const Eigen::MatrixXd I = eomc::to_eigen(eomc::numeric_matrix(d.kinematics->body(b.name).inertia, values));
      EXPECT_NEAR(b.mass, eomc::to_double(d.kinematics->body(b.name).mass.subs(values)), 1e-12);
      rebuilt += b.mass * b.T.transpose() * b.T + b.R.transpose() * I * b.R;
    }
    EXPECT_LT((rebuilt - M).norm(), 1e-9 * M.norm()) << model;
  }
}

// Each mode in the scene is the eigenvector run_modes reports, placed at its coordinates.
TEST(ViewScene, ModeShapesAreTheEigenvectorsOfRunModes) {
  std::ostringstream err;
  const std::string path = source_path("models/tractor.toml");
  eomc::ModesRun modes = eomc::run_modes({path, "", {}, 1e-10, true}, err);
  eomc::Scene scene = eomc::build_scene({path, "", {}, false, 1e-10, true}, err);
  ASSERT_EQ(scene.cases.size(), 1u);
  const eomc::SceneCase& c = scene.cases[0];
  const eomc::ModesReport& r = modes.cases[0];
  ASSERT_TRUE(c.has_modes);
  ASSERT_EQ(c.modes.size(), r.modes.undamped.size());
  for (size_t j = 0; j < c.modes.size(); ++j) {
    EXPECT_DOUBLE_EQ(c.modes[j].frequency_hz, r.modes.undamped[j].frequency_hz);
    for (size_t i = 0; i < r.coordinates.size(); ++i) {
      const size_t at = static_cast<size_t>(std::find(c.coordinates.begin(), c.coordinates.end(), r.coordinates[i]) - c.coordinates.begin());
      ASSERT_LT(at, c.coordinates.size());
      EXPECT_DOUBLE_EQ(c.modes[j].shape[static_cast<Eigen::Index>(at)], r.modes.undamped[j].shape[static_cast<Eigen::Index>(i)]);
    }
    EXPECT_EQ(c.modes[j].dominant.size(), 3u);
  }
  EXPECT_EQ(c.damped.size(), r.modes.damped.size());
}

// The shuttle condenses massless coordinates: they are zero in the scene's shapes, the rest as run_modes.
TEST(ViewScene, CondensedCoordinatesAreZeroInTheShapes) {
  std::ostringstream err;
  eomc::Scene scene = eomc::build_scene({source_path("models/shuttle.toml"), "", {}, false, 1e-10, true}, err);
  const eomc::SceneCase& c = scene.cases[0];
  const auto it = std::find(c.coordinates.begin(), c.coordinates.end(), "phi9");
  ASSERT_NE(it, c.coordinates.end());
  for (const eomc::SceneMode& m : c.modes) EXPECT_EQ(m.shape[it - c.coordinates.begin()], 0.0);
}

// A body with a `position` is drawn there; its points at G + r.
TEST(ViewScene, PositionedBodiesAreWhereTheModelPutsThem) {
  eomc::Derivation d = eomc::derive_model_file(data_path("models/hinged_bars.toml"));
  eomc::SceneCase c = eomc::scene_geometry(d);
  EXPECT_TRUE(body(c, "a").positioned);
  EXPECT_LT((body(c, "a").G - Eigen::Vector3d(-0.5, 0, 0)).norm(), 1e-15);
  EXPECT_LT((body(c, "b").G - Eigen::Vector3d(0.5, 0, 0)).norm(), 1e-15);
  EXPECT_LT((point(body(c, "a"), "hinge") - point(body(c, "b"), "hinge")).norm(), 1e-15);
  EXPECT_EQ(c.up, Eigen::Vector3d::UnitZ());
}

// The tractor gives no positions: the layout closes its connections and puts each axle
// section's tip its length along its axis from the root.
TEST(ViewScene, TractorLayoutClosesConnectionsAndSections) {
  eomc::Derivation d = eomc::derive_model_file(source_path("models/tractor.toml"));
  eomc::SceneCase c = eomc::scene_geometry(d);
  for (const eomc::Connection& cn : d.model->connections)
    EXPECT_LT((point(body(c, cn.points[0].body), cn.points[0].point) - point(body(c, cn.points[1].body), cn.points[1].point)).norm(), 1e-12)
        << cn.name;
  const GiNaC::exmap values = d.symbols->parameter_values();
  int sections = 0;
  for (const eomc::Element& e : d.model->elements)
    if (const auto* b = std::get_if<eomc::Beam>(&e.kind)) {
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[b->axis.index] = b->axis.sign;
      const double L = eomc::to_double(d.symbols->parse(b->length, eomc::scope_parameters, "length").subs(values));
      EXPECT_LT((point(body(c, b->tip.body), b->tip.point) - point(body(c, b->root.body), b->root.point) - L * axis).norm(), 1e-12) << e.name;
      ++sections;
    }
  EXPECT_EQ(sections, 4);
  // Z down in the tractor's axes: the tyres' ground springs put up at -Z.
  EXPECT_EQ(c.up, Eigen::Vector3d(0, 0, -1));
}

// A run's frames are the run's coordinates; a road input moves the ground ends it names.
TEST(ViewScene, RunFramesAreTheSimulatedCoordinates) {
  std::ostringstream err;
  const std::string model = source_path("models/tractor.toml"), scenario = source_path("models/tractor/bump.toml");
  eomc::Scene scene = eomc::build_scene({model, scenario, {}, false, 1e-10, true}, err);
  ASSERT_EQ(scene.cases.size(), 2u);
  const eomc::SceneCase& soft = scene.cases[0];
  ASSERT_TRUE(soft.has_run);
  EXPECT_FALSE(soft.has_modes);
  EXPECT_GT(soft.run.t.size(), 100u);
  EXPECT_LE(soft.run.t.size(), 1500u);
  // x10 in the output rows at t = 0.3 s against the frames at the same time.
  const auto col = std::find(soft.run.columns.begin(), soft.run.columns.end(), "x10") - soft.run.columns.begin();
  const auto q = std::find(soft.coordinates.begin(), soft.coordinates.end(), "x10") - soft.coordinates.begin();
  int matched = 0;
  for (const auto& row : soft.run.rows)
    for (size_t f = 0; f < soft.run.t.size(); ++f)
      if (std::fabs(soft.run.t[f] - row[0]) < 1e-12) {
        EXPECT_NEAR(soft.run.q(static_cast<Eigen::Index>(f), q), row[static_cast<size_t>(col) + 1], 1e-12);
        ++matched;
      }
  EXPECT_GT(matched, 40);
  ASSERT_EQ(soft.run.inputs.count("y33"), 1u);
  bool moved = false;
  for (const eomc::SceneElement& e : soft.elements)
    for (const eomc::SceneEnd& end : e.ends) moved = moved || end.input == "y33";
  EXPECT_TRUE(moved);
  for (size_t f = 0; f < soft.run.t.size(); ++f) {
    if (soft.run.t[f] > 0.1 && soft.run.t[f] < 0.6) {
      EXPECT_NEAR(soft.run.inputs.at("y33")[f], -0.416 * std::sin(4.61 * soft.run.t[f]), 1e-12);
    }
  }
}

// The page carries three.js, its licence, the viewer and the scene, and loads nothing from outside.
TEST(ViewHtml, PageIsSelfContained) {
  std::ostringstream err;
  eomc::Scene scene = eomc::build_scene({data_path("models/quarter_car.toml"), "", {}, false, 1e-10, true}, err);
  const std::string html = eomc::view_html(scene);
  EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(html.find("The MIT License"), std::string::npos);
  EXPECT_NE(html.find("three.js " + eomc::three_version()), std::string::npos);
  EXPECT_NE(html.find("export function start(root, scene)"), std::string::npos);
  for (const char* outside : {"src=\"http", "href=\"http", "import(\"http", "from \"http", "from 'http"})
    EXPECT_EQ(html.find(outside), std::string::npos) << outside;
  // The scene parses back as JSON.
  const auto start = html.find("data-eomc=\"scene\">") + 18;
  const nlohmann::json j = nlohmann::json::parse(html.substr(start, html.find("</script>", start) - start));
  EXPECT_EQ(j["name"], "quarter_car");
  EXPECT_EQ(j["cases"][0]["modes"].size(), 2u);
}

}  // namespace

namespace {

int view_cli(const std::vector<std::string>& args, std::string& err_text) {
  std::vector<const char*> argv{"eomc", "view"};
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = eomc::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  err_text = err.str();
  return code;
}

// eomc view writes its one page, or, on a located error, nothing and a non-zero exit code.
TEST(ViewCommand, WritesThePageOrNothing) {
  const std::filesystem::path dir = scratch_dir("view_command");
  std::string err;
  ASSERT_EQ(view_cli({data_path("models/quarter_car.toml"), "-o", (dir / "ok").string()}, err), 0) << err;
  EXPECT_TRUE(std::filesystem::exists(dir / "ok" / "view.html"));
  ASSERT_EQ(view_cli({data_path("models/quarter_car.toml"), data_path("models/quarter_car_step.toml"), "-o", (dir / "ok").string()}, err), 0) << err;
  EXPECT_TRUE(std::filesystem::exists(dir / "ok" / "view_quarter_car_step.html"));
  // A scenario of another model: located at its line and column, exit code 2, no file.
  EXPECT_EQ(view_cli({data_path("models/quarter_car.toml"), source_path("models/tractor/bump.toml"), "-o", (dir / "bad").string()}, err), 2);
  EXPECT_NE(err.find("bump.toml:16:9: error:"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  EXPECT_EQ(view_cli({data_path("models/quarter_car.toml"), "--set", "nope=1", "-o", (dir / "bad").string()}, err), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

}  // namespace
