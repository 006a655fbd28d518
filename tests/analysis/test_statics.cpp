// analysis/statics: the equilibrium of a model with a direction nothing holds (neutral, held at
// the reference), and equilibria that do not exist, said in the model's words at their place.
#include <gtest/gtest.h>

#include <filesystem>

#include "analysis/statics.hpp"
#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

// The quarter car on a contact tyre under gravity, its body also free to slide sideways (ys):
// no spring, no damper and no weight acts along Y.
std::string lateral_quarter_car(const std::string& gravity) {
  return "[model]\nname = \"lateral\"\nunits = \"kg, m, s\"\ngravity = " + gravity +
         "\n\n[parameters]\nms = 250.0\nmu = 40.0\nks = 16000.0\nkt = 160000.0\ncs = 1000.0\ng = 9.81\n\n"
         "[coordinates]\nys = \"body lateral\"\nzs = \"body vertical\"\nzu = \"wheel vertical\"\n\n"
         "[[bodies]]\nname = \"body\"\nmass = \"ms\"\ninertia = [0, 0, 0]\ntranslation = [0, \"ys\", \"zs\"]\nrotation = [0, 0, 0]\n"
         "points = { seat = [0, 0, 0] }\n\n"
         "[[bodies]]\nname = \"wheel\"\nmass = \"mu\"\ninertia = [0, 0, 0]\ntranslation = [0, 0, \"zu\"]\nrotation = [0, 0, 0]\n"
         "points = { top = [0, 0, 0], contact = [0, 0, 0] }\n\n"
         "[[elements]]\nname = \"suspension\"\nkind = \"spring\"\nends = [\"wheel.top\", \"body.seat\"]\ndirection = \"Z\"\n"
         "stiffness = \"ks\"\ndamping = \"cs\"\n\n"
         "[[elements]]\nname = \"tyre\"\nkind = \"spring\"\nends = [\"ground\", \"wheel.contact\"]\ndirection = \"Z\"\n"
         "stiffness = \"kt\"\nlaw = { kind = \"contact\" }\n";
}

TEST(Statics, ADirectionNothingLoadsIsHeldAtTheReferenceAndNamedNeutral) {
  auto dir = scratch_dir("statics-neutral");
  std::string model = write_file(dir / "lateral.toml", lateral_quarter_car("[0, 0, \"-g\"]"));
  std::ostringstream err;
  eomc::StaticsRequest req;
  req.model_path = model;
  eomc::StaticsReport r = eomc::run_statics(req, err);
  ASSERT_TRUE(r.nonlinear);
  auto value = [&](const std::string& kind, const std::string& name) {
    for (const auto& row : r.rows)
      if (row.kind == kind && row.name == name) return row.value;
    ADD_FAILURE() << kind << " " << name << " missing";
    return 0.0;
  };
  // Hand statics: the tyre carries (ms + mu) g, the suspension ms g (to round-off of Newton's
  // method, 1e-9 relative).
  const double g = 9.81, ms = 250, mu = 40, ks = 16000, kt = 160000;
  EXPECT_EQ(value("coordinate", "ys"), 0.0);
  EXPECT_NEAR(value("coordinate", "zu"), -(ms + mu) * g / kt, 1e-9 * (ms + mu) * g / kt);
  EXPECT_NEAR(value("coordinate", "zs"), -(ms + mu) * g / kt - ms * g / ks, 1e-9 * ms * g / ks);
  EXPECT_NEAR(value("contact", "tyre"), (ms + mu) * g, 1e-9 * (ms + mu) * g);
  EXPECT_NE(err.str().find("warning: static equilibrium: ys held at the reference: neither gravity nor any element loads or holds it "
                           "(neutral)"),
            std::string::npos)
      << err.str();
}

TEST(Statics, GravityThatLiftsEveryContactIsNamedAtTheGravityKey) {
  auto dir = scratch_dir("statics-upward");
  const std::string text = lateral_quarter_car("[0, 0, \"g\"]");
  std::string model = write_file(dir / "up.toml", text);
  CliResult r = run({"statics", model});
  EXPECT_EQ(r.code, eomc::exit_model_error) << r.err;
  // [model] gravity is on line 4; its first component at column 12.
  EXPECT_NE(r.err.find(model + ":4:12: error: no static equilibrium: every contact lifts (tyre)"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
