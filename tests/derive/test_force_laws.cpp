// Nonlinear force laws and gravity: the model syntax (extends, amend, law, switched_by), both
// routes with every law, the static equilibrium against hand statics, the linearization about
// it, and the runtime model's exact Jacobian against finite differences.
#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "check/check_derivation.hpp"
#include "analysis/scenario.hpp"
#include "analysis/simulation.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "eomc/force_law_model.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "output/model_program.hpp"
#include "test_helpers.hpp"

namespace eomc {
namespace {

using testing::data_path;

// A quarter car with a lateral tyre spring on a second coordinate, so that a switch has
// something to switch: zs, zu vertical, xu lateral (along X) of the wheel.
std::string quarter_car(const std::string& suspension_law, const std::string& tyre_law, const std::string& extra = "",
                        const std::string& tyre_deflection = "") {
  return std::string(R"([model]
name = "qc"
gravity = [0, 0, "-g"]

[parameters]
ms = 250.0
mu = 40.0
ks = 16000.0
cs = 1000.0
kt = 160000.0
ct = 50.0
kx = 90000.0
g = 9.81
gap = 0.02
k3 = 4.0e7
cb = 800.0
cr = 2400.0

[coordinates]
zs = "sprung mass, up"
zu = "unsprung mass, up"
xu = "unsprung mass, lateral"

[inputs]
zr = { kind = "road", unit = "m" }

[[bodies]]
name = "body"
mass = "ms"
inertia = [0, 0, 0]
translation = [0, 0, "zs"]
rotation = [0, 0, 0]
points = { seat = [0, 0, 0] }

[[bodies]]
name = "wheel"
mass = "mu"
inertia = [0, 0, 0]
translation = ["xu", 0, "zu"]
rotation = [0, 0, 0]
points = { top = [0, 0, 0], contact = [0, 0, 0] }

[[elements]]
name = "suspension"
kind = "spring"
ends = ["wheel.top", "body.seat"]
direction = "Z"
stiffness = "ks"
)") + (suspension_law.find("asymmetric") == std::string::npos && suspension_law.find("expression") == std::string::npos
              ? "damping = \"cs\"\n"
              : "") +
         suspension_law + R"(

[[elements]]
name = "tyre"
kind = "spring"
ends = ["ground", "wheel.contact"]
direction = "Z"
stiffness = "kt"
damping = "ct"
input = "zr"
)" + tyre_deflection + tyre_law + R"(

[[elements]]
name = "tyre_lateral"
kind = "spring"
ends = ["ground", "wheel.contact"]
direction = "X"
stiffness = "kx"
)" + extra + "\n";
}

Derivation derive_text(const std::string& text) { return derive_model(load_model_from_string(text, "qc.toml")); }

// Whether two derivations' matrices are equal symbolically: each has its own symbols, so b's
// parameters are renamed to a's by name first.
void expect_same_matrix(const Derivation& a, const GiNaC::matrix& ma, const Derivation& b, const GiNaC::matrix& mb, const char* what) {
  GiNaC::exmap rename;
  for (const auto& p : b.symbols->parameters())
    for (const auto& q : a.symbols->parameters())
      if (p.get_name() == q.get_name()) rename[p] = q;
  ASSERT_EQ(ma.rows(), mb.rows()) << what;
  ASSERT_EQ(ma.cols(), mb.cols()) << what;
  for (unsigned i = 0; i < ma.rows(); ++i)
    for (unsigned j = 0; j < ma.cols(); ++j)
      EXPECT_TRUE((ma(i, j) - mb(i, j).subs(rename)).expand().is_zero()) << what << "(" << i + 1 << ", " << j + 1 << "): " << ma(i, j)
                                                                         << " vs " << mb(i, j);
}

struct LawCase {
  const char* name;
  std::string suspension, tyre, lateral;
};

void PrintTo(const LawCase& c, std::ostream* os) { *os << c.name; }

class EveryLaw : public ::testing::TestWithParam<LawCase> {};

// Both routes put each tension on the bodies their own way (virtual work of -T de against
// forces at the points): the check compares the lever arms and the weights entry by entry.
TEST_P(EveryLaw, RoutesIdentical) {
  const LawCase& c = GetParam();
  Derivation d = derive_text(quarter_car(c.suspension, c.tyre, c.lateral));
  ASSERT_TRUE(d.nonlinear);
  CheckReport r = check(d);
  EXPECT_TRUE(r.identical()) << format_check_report(*d.model, r);
  // The tension columns are in the compared matrices: one per nonlinear spring, plus gravity.
  EXPECT_EQ(d.nonlinear->lagrange.B_load.cols(), 1 + d.nonlinear->elements.size());
}

INSTANTIATE_TEST_SUITE_P(
    Laws, EveryLaw,
    ::testing::Values(LawCase{"contact", "", "law = { kind = \"contact\" }", ""},
                      LawCase{"contact_switching_lateral", "", "law = { kind = \"contact\" }", "switched_by = \"tyre\""},
                      LawCase{"gap", "law = { kind = \"gap\", clearance = \"gap\", side = \"compression\" }", "", ""},
                      LawCase{"progressive", "law = { kind = \"progressive\", coefficients = [\"0\", \"k3\"] }", "", ""},
                      LawCase{"asymmetric_damping", "law = { kind = \"asymmetric_damping\", bound = \"cb\", rebound = \"cr\" }", "", ""},
                      LawCase{"expression", "law = { kind = \"expression\", force = \"ks*e + k3*e^3 + cs*e_dot\" }", "", ""}),
    [](const auto& info) { return std::string(info.param.name); });

// A written deflection that disagrees with the points (the tyre's lever arm doubled) is found.
TEST(ForceLaws, CheckFindsAWrongLeverArm) {
  Derivation d = derive_text(quarter_car("", "law = { kind = \"contact\" }", "", "deflection = \"2*zu\"\n"));
  CheckReport r = check(d);
  EXPECT_FALSE(r.identical());
  bool named = false;
  for (const auto& diff : r.differences) named = named || (diff.matrix == "B_F" && diff.column == "tyre.force");
  EXPECT_TRUE(named) << format_check_report(*d.model, r);
}

// Hand statics of the quarter car: the tyre carries (ms + mu) g, the suspension ms g, so
// zu = -(ms + mu) g / kt and zs = zu - ms g / ks (exact up to round-off).
TEST(ForceLaws, QuarterCarStaticsByHand) {
  Derivation d = derive_model_file(data_path("models/quarter_car_liftoff.toml"));
  ASSERT_TRUE(d.nonlinear);
  const double ms = 250, mu = 40, ks = 16000, kt = 160000, g = 9.81;
  const double zu = -(ms + mu) * g / kt, zs = zu - ms * g / ks;
  EXPECT_NEAR(d.nonlinear->statics.q[0], zs, 1e-14);
  EXPECT_NEAR(d.nonlinear->statics.q[1], zu, 1e-14);
  ASSERT_EQ(d.nonlinear->elements.size(), 1u);
  EXPECT_NEAR(d.nonlinear->statics.tension[0], -(ms + mu) * g, 1e-9);
  EXPECT_TRUE(check(d).identical());

  // The runtime model finds the same state, and its tyre output is the load.
  auto program = std::make_shared<const rt::NonlinearProgram>(compile_nonlinear_program(d));
  rt::ForceLawModel model(program);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  std::string why;
  std::vector<double> u(static_cast<size_t>(model.n_inputs()), 0.0);
  ASSERT_TRUE(rt::static_state(model, u.data(), x, why)) << why;
  EXPECT_NEAR(x(0), zs, 1e-12);
  EXPECT_NEAR(x(1), zu, 1e-12);
}

// About its equilibrium the quarter car under gravity with a contact tyre is the linear
// quarter car: M, C, K and the road matrices are equal symbolically.
TEST(ForceLaws, LinearizedAboutEquilibriumIsTheLinearModel) {
  Derivation lin = derive_model_file(data_path("models/quarter_car.toml"));
  Derivation nl = derive_model_file(data_path("models/quarter_car_liftoff.toml"));
  expect_same_matrix(lin, lin.lagrange.M, nl, nl.lagrange.M, "M");
  expect_same_matrix(lin, lin.lagrange.C, nl, nl.lagrange.C, "C");
  expect_same_matrix(lin, lin.lagrange.K, nl, nl.lagrange.K, "K");
  expect_same_matrix(lin, lin.lagrange.B_road, nl, nl.lagrange.B_road, "B_y");
  expect_same_matrix(lin, lin.lagrange.B_road_rate, nl, nl.lagrange.B_road_rate, "B_ydot");
  EXPECT_EQ(nl.lagrange.B_load.cols(), 0u);
  EXPECT_EQ(nl.nonlinear->tangents[0].undefined, "");
}

// Without gravity a contact sits at zero preload: its tangent is undefined there, and named.
TEST(ForceLaws, ContactAtZeroPreloadIsNamed) {
  std::string text = quarter_car("", "law = { kind = \"contact\" }");
  const std::string gravity = "gravity = [0, 0, \"-g\"]\n";
  text.replace(text.find(gravity), gravity.size(), "");
  Derivation d = derive_text(text);
  ASSERT_TRUE(d.nonlinear);
  EXPECT_NE(d.nonlinear->tangents[0].undefined.find("zero preload"), std::string::npos);
}

// The runtime Jacobian against central differences, in contact, lifted and with every law.
TEST_P(EveryLaw, JacobianMatchesFiniteDifferences) {
  const LawCase& c = GetParam();
  Derivation d = derive_text(quarter_car(c.suspension, c.tyre, c.lateral));
  auto program = std::make_shared<const rt::NonlinearProgram>(compile_nonlinear_program(d));
  rt::ForceLawModel model(program);
  const int ns = model.n_states();
  std::vector<double> u(static_cast<size_t>(model.n_inputs()), 0.0);
  // States away from every switching surface: the static state moved a little, and a lifted one.
  for (Eigen::VectorXd x : {Eigen::VectorXd(Eigen::VectorXd::LinSpaced(ns, -0.01, 0.013)),
                            Eigen::VectorXd(Eigen::VectorXd::LinSpaced(ns, 0.05, -0.031))}) {
    Eigen::MatrixXd J(ns, ns), fd(ns, ns);
    ASSERT_EQ(model.jacobian(0, x.data(), u.data(), J.data()), 0);
    for (int j = 0; j < ns; ++j) {
      const double h = 1e-7;
      Eigen::VectorXd xp = x, xm = x, fp(ns), fm(ns);
      xp(j) += h;
      xm(j) -= h;
      model.rhs(0, xp.data(), u.data(), fp.data());
      model.rhs(0, xm.data(), u.data(), fm.data());
      fd.col(j) = (fp - fm) / (2 * h);
    }
    const double scale = J.lpNorm<Eigen::Infinity>();
    EXPECT_LT((J - fd).lpNorm<Eigen::Infinity>(), 1e-6 * scale) << c.name << "\n" << J << "\n\n" << fd;
  }
}

TEST(ForceLaws, StaticsCommandPrintsTheTyreLoad) {
  auto r = testing::run({"statics", data_path("models/quarter_car_liftoff.toml"), "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  double load = 0, zu = 0;
  for (const auto& row : j["rows"]) {
    if (row["kind"] == "contact" && row["name"] == "tyre") load = row["value"];
    if (row["kind"] == "coordinate" && row["name"] == "zu") zu = row["value"];
  }
  EXPECT_NEAR(load, 290 * 9.81, 1e-9);
  EXPECT_NEAR(zu, -290 * 9.81 / 160000, 1e-14);
  auto table = testing::run({"statics", data_path("models/quarter_car_liftoff.toml")});
  EXPECT_NE(table.out.find("contact loads:"), std::string::npos) << table.out;
}

// Errors name the file, line and column of the culprit.
TEST(ForceLaws, BadLawsAreLocated) {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      derive_text(text);
    } catch (const ModelError& e) {
      return e.diagnostic();
    }
    return "";
  };
  const std::string sticky = quarter_car("", "law = { kind = \"sticky\" }");
  const std::string head = sticky.substr(0, sticky.find("law = { kind = \"sticky\""));
  const auto line = 1 + std::count(head.begin(), head.end(), '\n');
  std::string unknown = error_of(sticky);
  EXPECT_NE(unknown.find("unknown kind 'sticky'"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.rfind(fmt::format("qc.toml:{}:16: error:", line), 0), 0u) << unknown;  // at the kind's value
  std::string switched = error_of(quarter_car("", "", "switched_by = \"suspension\""));
  EXPECT_NE(switched.find("must name a spring with a contact law"), std::string::npos) << switched;
  std::string bad_e = error_of(quarter_car("law = { kind = \"expression\", force = \"ks*e + zs\" }", ""));
  EXPECT_NE(bad_e.find("'zs'"), std::string::npos) << bad_e;
  std::string amend = error_of(quarter_car("", "") + "[[amend]]\nelement = \"tyre\"\nlaw = { kind = \"contact\" }\n");
  EXPECT_NE(amend.find("give [model] extends"), std::string::npos) << amend;
}

TEST(ForceLaws, ExtendsOverridesAParameterAndAmends) {
  auto dir = testing::scratch_dir("extends");
  std::filesystem::copy_file(data_path("models/quarter_car.toml"), dir / "quarter_car.toml");
  std::string text = testing::read_file(data_path("models/quarter_car_liftoff.toml"));
  text.replace(text.find("[parameters]\n"), 13, "[parameters]\nkt = 200000.0\n");
  testing::write_file(dir / "variant.toml", text);
  Model m = load_model((dir / "variant.toml").string());
  EXPECT_EQ(m.name, "quarter_car_liftoff");
  bool found = false;
  for (const auto& p : m.parameters)
    if (p.name == "kt") found = p.exact_value == "200000.0" || p.exact_value == "200000";
  EXPECT_TRUE(found);
  Derivation d = derive_model(m);
  EXPECT_NEAR(d.nonlinear->statics.q[1], -290 * 9.81 / 200000, 1e-14);
  // A device is not a model file: refused before reading (it would never end).
  testing::write_file(dir / "dev.toml", "[model]\nextends = \"/dev/zero\"\nname = \"d\"\n");
  try {
    load_model((dir / "dev.toml").string());
    FAIL() << "/dev/zero was read";
  } catch (const ModelError& e) {
    EXPECT_NE(e.diagnostic().find("dev.toml:2:11: error: '/dev/zero' that this model extends is not a model file"), std::string::npos)
        << e.diagnostic();
  }
  // A cycle of extensions is refused, not followed.
  testing::write_file(dir / "a.toml", "[model]\nextends = \"b.toml\"\nname = \"a\"\n");
  testing::write_file(dir / "b.toml", "[model]\nextends = \"a.toml\"\nname = \"b\"\n");
  try {
    load_model((dir / "a.toml").string());
    FAIL() << "a cycle was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("nests more than"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eomc

namespace eomc {
namespace {

// The tractor with gravity and lift-off tyres: both routes agree with all 18 nonlinear springs,
// the tyres carry the whole weight (sum of the Table V masses times g), and about that
// equilibrium the model is tractor.toml's exactly (every tyre in contact: tangent = spring rate).
TEST(TractorLiftoff, StaticsCarryTheWeightAndLinearizationIsTheThesisModel) {
  Derivation nl = derive_model_file(std::string(EOMC_SOURCE_DIR) + "/models/tractor_liftoff.toml");
  ASSERT_TRUE(nl.nonlinear);
  EXPECT_EQ(nl.nonlinear->elements.size(), 18u);
  CheckReport r = check(nl, 1);
  EXPECT_TRUE(r.identical()) << format_check_report(*nl.model, r);
  double load = 0;
  for (size_t k = 0; k < nl.nonlinear->elements.size(); ++k)
    if (nl.nonlinear->elements[k].kind == rt::ForceLaw::Kind::contact) {
      EXPECT_LT(nl.nonlinear->statics.tension[k], 0) << nl.nonlinear->elements[k].name << " is not pressed onto the road";
      load -= nl.nonlinear->statics.tension[k];
    }
  const double mass = 2 * 1.83 + 4 * 11.33 + 128 + 5.1;  // Table V, slug
  EXPECT_NEAR(load, mass * 32.174, 1e-9 * mass * 32.174);

  Derivation lin = derive_model_file(std::string(EOMC_SOURCE_DIR) + "/models/tractor.toml");
  expect_same_matrix(lin, lin.lagrange.M, nl, nl.lagrange.M, "M");
  expect_same_matrix(lin, lin.lagrange.C, nl, nl.lagrange.C, "C");
  expect_same_matrix(lin, lin.lagrange.K, nl, nl.lagrange.K, "K");
  expect_same_matrix(lin, lin.lagrange.B_road, nl, nl.lagrange.B_road, "B_y");
  expect_same_matrix(lin, lin.lagrange.B_road_rate, nl, nl.lagrange.B_road_rate, "B_ydot");
  expect_same_matrix(lin, lin.lagrange.B_load, nl, nl.lagrange.B_load, "B_F");
}

}  // namespace
}  // namespace eomc

namespace eomc {
namespace {

// A scenario for the lift-off quarter car: a half-sine bump of height h under the tyre.
std::string bump_scenario(double h, const std::string& method, bool linearized) {
  return fmt::format(R"S([scenario]
duration = 1.0
step = 0.0005
method = "{}"
rtol = 1e-10
atol = 1e-12
output_every = 4
outputs = ["zs", "zu", "tyre"]
linearized = {}

[inputs]
zr = {{ expr = "{}*sin(2*Pi*t/0.1)", from = 0.0, to = 0.05 }}
)S",
                     method, linearized ? "true" : "false", h);
}

std::vector<CaseRun> run_bump(double h, const std::string& method, bool linearized, bool compile = false) {
  Model m = load_model(data_path("models/quarter_car_liftoff.toml"));
  Scenario sc = load_scenario_from_string(bump_scenario(h, method, linearized), "bump.toml", m);
  SimulateRequest req;
  req.model_path = data_path("models/quarter_car_liftoff.toml");
  req.compile = compile;
  std::ostringstream err;
  return run_scenario(req, m, sc, err);
}

// The small-bump limit: while the tyre stays in contact the nonlinear model is the linear one
// about its equilibrium, so both runs agree to the integrators' tolerance (both dopri5 at
// rtol 1e-10), coordinates as deviations and tyre forces in total.
TEST(ForceLawSimulation, SmallBumpEqualsTheLinearRun) {
  auto nl = run_bump(0.005, "dopri5", false);
  auto lin = run_bump(0.005, "dopri5", true);
  ASSERT_EQ(nl.size(), 1u);
  ASSERT_TRUE(nl[0].nonlinear);
  EXPECT_TRUE(nl[0].loss_intervals.empty());
  ASSERT_EQ(nl[0].rows.size(), lin[0].rows.size());
  double worst_z = 0, worst_f = 0, peak = 0;
  for (size_t i = 0; i < nl[0].rows.size(); ++i) {
    ASSERT_NEAR(nl[0].rows[i][0], lin[0].rows[i][0], 1e-12);
    worst_z = std::max({worst_z, std::fabs(nl[0].rows[i][1] - lin[0].rows[i][1]), std::fabs(nl[0].rows[i][2] - lin[0].rows[i][2])});
    worst_f = std::max(worst_f, std::fabs(nl[0].rows[i][3] - lin[0].rows[i][3]));
    peak = std::max(peak, std::fabs(lin[0].rows[i][2]));
  }
  EXPECT_GT(peak, 1e-3);  // the bump moved the wheel
  EXPECT_LT(worst_z, 1e-8 * 0.005 * 100);
  EXPECT_LT(worst_f, 1e-6 * 290 * 9.81);
  EXPECT_EQ(nl[0].rows[0][4], 1.0);  // tyre.in_contact
}

// A high bump throws the wheel off the road: the nonlinear tyre force never pulls (it is the
// ground's push, >= 0) and the run reports the loss interval; the linear model pulls on the road.
TEST(ForceLawSimulation, HighBumpLiftsTheWheelWhereTheLinearModelPulls) {
  auto nl = run_bump(0.08, "dopri5", false);
  auto lin = run_bump(0.08, "dopri5", true);
  ASSERT_FALSE(nl[0].loss_intervals.empty());
  double min_nl = 1e300, min_lin = 1e300;
  for (const auto& r : nl[0].rows) min_nl = std::min(min_nl, r[3]);
  for (const auto& r : lin[0].rows) min_lin = std::min(min_lin, r[3]);
  // "tyre" is the force on the wheel along +Z (up): the road's push, never negative in contact.
  EXPECT_GE(min_nl, -1e-9);
  EXPECT_LT(min_lin, -100.0);
  // At every located event the penetration is zero: the wheel is at the road's height.
  for (const auto& e : nl[0].events) EXPECT_TRUE(e.located);
  // The plot trace has every step, more points than the output samples.
  EXPECT_GT(nl[0].trace.size(), nl[0].rows.size() / 4);
  // The fixed-step methods step across the events and say so.
  auto rk = run_bump(0.08, "rk4", false);
  ASSERT_FALSE(rk[0].events.empty());
  for (const auto& e : rk[0].events) EXPECT_FALSE(e.located);
  EXPECT_NEAR(rk[0].loss_intervals[0].t_begin, nl[0].loss_intervals[0].t_begin, 0.0005 + 1e-9);
  // CVODE locates them as dopri5 does.
  auto bdf = run_bump(0.08, "cvode", false);
  ASSERT_EQ(bdf[0].loss_intervals.size(), nl[0].loss_intervals.size());
  EXPECT_NEAR(bdf[0].loss_intervals[0].t_begin, nl[0].loss_intervals[0].t_begin, 1e-5);
  EXPECT_NEAR(bdf[0].loss_intervals[0].t_end, nl[0].loss_intervals[0].t_end, 1e-4);
}

// The emitted solver (System for the routes' own system, NonlinearSystem closing it by the
// laws), compiled on the fly, integrates the same run as the interpreted model: the same
// events, and states equal to round-off (the emitted rhs sums the same terms in its own order).
TEST(ForceLawSimulation, EmittedSolverMatchesTheInterpretedModel) {
  auto interpreted = run_bump(0.08, "dopri5", false);
  auto emitted = run_bump(0.08, "dopri5", false, true);
  ASSERT_NE(emitted[0].method.find("emitted"), std::string::npos) << emitted[0].method;
  ASSERT_EQ(emitted[0].loss_intervals.size(), interpreted[0].loss_intervals.size());
  for (size_t k = 0; k < emitted[0].loss_intervals.size(); ++k) {
    EXPECT_NEAR(emitted[0].loss_intervals[k].t_begin, interpreted[0].loss_intervals[k].t_begin, 1e-9);
    EXPECT_NEAR(emitted[0].loss_intervals[k].t_end, interpreted[0].loss_intervals[k].t_end, 1e-9);
  }
  ASSERT_EQ(emitted[0].rows.size(), interpreted[0].rows.size());
  for (size_t i = 0; i < emitted[0].rows.size(); ++i)
    for (size_t j = 1; j < 3; ++j) EXPECT_NEAR(emitted[0].rows[i][j], interpreted[0].rows[i][j], 1e-9) << i << "," << j;
}

// The tractor over twice the thesis's bump (models/tractor_liftoff/bump.toml): the left rear
// wheels' bump throws the right rear inner (K43) and left rear outer (K73) wheels off the road.
// Their tyre forces (on the wheel along +Z, down: the road's push is negative) never pull in the
// lift-off model, while the linear model pulls them down onto the road with over 900 lb.
TEST(TractorLiftoff, TwiceTheBumpLiftsTwoRearWheels) {
  const std::string model = std::string(EOMC_SOURCE_DIR) + "/models/tractor_liftoff.toml";
  const std::string scenario = std::string(EOMC_SOURCE_DIR) + "/models/tractor_liftoff/bump.toml";
  auto max_of = [](const CaseRun& r, const std::string& column) {
    size_t j = static_cast<size_t>(std::find(r.columns.begin(), r.columns.end(), column) - r.columns.begin()) + 1;
    double m = -1e300;
    for (const auto& row : r.rows) m = std::max(m, row[j]);
    return m;
  };
  std::ostringstream err;
  SimulateRequest req;
  req.model_path = model;
  req.scenario_path = scenario;
  req.only_case = "h2";
  auto nl = run_scenario(req, err);
  req.only_case = "h2_linear";
  auto lin = run_scenario(req, err);
  std::set<std::string> lifted;
  for (const auto& l : nl[0].loss_intervals) lifted.insert(nl[0].event_names[static_cast<size_t>(l.event)]);
  EXPECT_EQ(lifted, (std::set<std::string>{"K43 contact", "K73 contact"}));
  for (const char* tyre : {"K43", "K73"}) {
    EXPECT_LE(max_of(nl[0], tyre), 1e-9) << tyre;
    EXPECT_GT(max_of(lin[0], tyre), 900.0) << tyre;
  }
}

}  // namespace
}  // namespace eomc
