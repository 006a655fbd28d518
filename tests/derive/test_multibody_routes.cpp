// Large motion: both routes against textbook mass matrices and generalized forces, the proof on
// every model in tests/data/models/large (and a planted error found and named), and the reader's
// located refusals.
#include <gtest/gtest.h>

#include <tuple>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "check/multibody_check.hpp"
#include "derive/pipeline.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc;
using namespace eomc::testing;
using GiNaC::cos;
using GiNaC::ex;
using GiNaC::sin;

// Zero after reduction by s^2 + c^2 = 1: the two expressions are the same function.
::testing::AssertionResult same_trig(const TrigForms& trig, const ex& a, const ex& b) {
  ex c;
  if (!trig.canonical(a - b, c) || !c.normal().is_zero()) {
    std::ostringstream os;
    os << a << "  !=  " << b;
    return ::testing::AssertionFailure() << os.str();
  }
  return ::testing::AssertionSuccess();
}

// The addition formulas, since the canonical form reads sin and cos of single coordinates.
ex sin_of_sum(const ex& a, const ex& b) { return sin(a) * cos(b) + cos(a) * sin(b); }
ex cos_of_difference(const ex& a, const ex& b) { return cos(a) * cos(b) + sin(a) * sin(b); }

Derivation large(const std::string& name) { return derive_model_file(data_path("models/large/" + name + ".toml")); }

TEST(MultibodyRoutes, DoublePendulumOfBarsHasTheTextbookMassMatrix) {
  // Two uniform bars, relative angles: M11 = m1 l1^2/3 + m2 (l1^2 + l2^2/3 + l1 l2 cos th2),
  // M12 = m2 (l2^2/3 + l1 l2 cos th2 / 2), M22 = m2 l2^2/3 (e.g. Spong, Hutchinson and
  // Vidyasagar, Robot Modeling and Control, the two-link planar arm with I = m l^2/12, lc = l/2).
  Derivation d = large("double_pendulum_spring");
  const SymbolTable& s = *d.symbols;
  ex m1 = s.named("m1"), m2 = s.named("m2"), l1 = s.named("l1"), l2 = s.named("l2"), g = s.named("g");
  ex th1 = s.named("th1"), th2 = s.named("th2");
  const TrigForms& trig = *d.multibody->trig;
  for (const MultibodySystem* sys : {&d.multibody->lagrange, &d.multibody->newton.system}) {
    SCOPED_TRACE(sys->route);
    EXPECT_TRUE(same_trig(trig, sys->M(0, 0), m1 * l1 * l1 / 3 + m2 * (l1 * l1 + l2 * l2 / 3 + l1 * l2 * cos(th2))));
    EXPECT_TRUE(same_trig(trig, sys->M(0, 1), m2 * (l2 * l2 / 3 + l1 * l2 * cos(th2) / 2)));
    EXPECT_TRUE(same_trig(trig, sys->M(1, 0), sys->M(0, 1)));
    EXPECT_TRUE(same_trig(trig, sys->M(1, 1), m2 * l2 * l2 / 3));
    // Gravity: -dV/dq with V = -g (m1 l1/2 cos th1 + m2 (l1 cos th1 + l2/2 (cos(th1) * cos(th2) - sin(th1) * sin(th2)))).
    EXPECT_TRUE(same_trig(trig, sys->gravity(0, 0), -g * (m1 * l1 / 2 * sin(th1) + m2 * (l1 * sin(th1) + l2 / 2 * sin_of_sum(th1, th2)))));
    EXPECT_TRUE(same_trig(trig, sys->gravity(1, 0), -g * m2 * l2 / 2 * sin_of_sum(th1, th2)));
    // Velocity terms: h = m2 l1 l2/2 sin th2; f1 = h (2 th1' th2' + th2'^2), f2 = -h th1'^2.
    ex h = m2 * l1 * l2 / 2 * sin(th2), w1 = s.v(0), w2 = s.v(1);
    EXPECT_TRUE(same_trig(trig, sys->velocity(0, 0), h * (2 * w1 * w2 + w2 * w2)));
    EXPECT_TRUE(same_trig(trig, sys->velocity(1, 0), -h * w1 * w1));
    // The push F along X at the tip: Q = F dx_tip/dq, x_tip = l1 sin th1 + l2 sin_of_sum(th1, th2).
    ex F = s.named("F");
    EXPECT_TRUE(same_trig(trig, sys->loads.at(0).column(0, 0), F * (l1 * cos(th1) + l2 * (cos(th1) * cos(th2) - sin(th1) * sin(th2)))));
    EXPECT_TRUE(same_trig(trig, sys->loads.at(0).column(1, 0), F * l2 * (cos(th1) * cos(th2) - sin(th1) * sin(th2))));
  }
}

TEST(MultibodyRoutes, PendulumOnACartHasTheClosedFormMassMatrixAndWeights) {
  // Absolute angles from the downward vertical, point bobs on massless links:
  // M_xx = m0 + sum m, M_x,i = (sum_{k>=i} m_k) l_i cos th_i, M_ij = (sum_{k>=max(i,j)} m_k) l_i l_j cos(th_i - th_j),
  // gravity_i = -(sum_{k>=i} m_k) g l_i sin th_i.
  Derivation d = large("pendulum_cart_n3");
  const SymbolTable& s = *d.symbols;
  const TrigForms& trig = *d.multibody->trig;
  auto m = [&](int i) { return ex(s.named(fmt::format("m{}", i))); };
  auto l = [&](int i) { return ex(s.named(fmt::format("l{}", i))); };
  auto th = [&](int i) { return ex(s.named(fmt::format("th{}", i))); };
  auto tail = [&](int i) { return i == 1 ? m(1) + m(2) + m(3) : i == 2 ? m(2) + m(3) : m(3); };
  for (const MultibodySystem* sys : {&d.multibody->lagrange, &d.multibody->newton.system}) {
    SCOPED_TRACE(sys->route);
    EXPECT_TRUE(same_trig(trig, sys->M(0, 0), m(0) + m(1) + m(2) + m(3)));
    for (int i = 1; i <= 3; ++i) {
      EXPECT_TRUE(same_trig(trig, sys->M(0, i), tail(i) * l(i) * cos(th(i))));
      EXPECT_TRUE(same_trig(trig, sys->gravity(i, 0), -tail(i) * s.named("g") * l(i) * sin(th(i))));
      for (int j = 1; j <= 3; ++j) EXPECT_TRUE(same_trig(trig, sys->M(i, j), tail(std::max(i, j)) * l(i) * l(j) * cos_of_difference(th(i), th(j))));
    }
    EXPECT_TRUE(same_trig(trig, sys->loads.at(0).column(0, 0), s.named("F")));
  }
}

TEST(MultibodyRoutes, FreeBodyMassMatrixAtReferenceIsMassAndPrincipalMoments) {
  // 3 translations, then yaw (Z), pitch (Y'), roll (X''): at zero angles omega = (roll', pitch', yaw').
  Derivation d = large("free_body");
  const SymbolTable& s = *d.symbols;
  GiNaC::exmap zero;
  for (const auto& q : s.coordinates()) zero[q] = 0;
  const GiNaC::matrix& M = d.multibody->lagrange.M;
  ex expected[6] = {s.named("m"), s.named("m"), s.named("m"), s.named("J3"), s.named("J2"), s.named("J1")};
  for (unsigned i = 0; i < 6; ++i)
    for (unsigned j = 0; j < 6; ++j) EXPECT_TRUE(same(d.multibody->trig->from_sc(M(i, j)).subs(zero), i == j ? expected[i] : ex(0))) << i << "," << j;
}

class MultibodyProof : public ::testing::TestWithParam<const char*> {};

TEST_P(MultibodyProof, RoutesAreIdenticalEntryByEntry) {
  Derivation d = large(GetParam());
  MultibodyCheckReport r = check_multibody(d, 2);
  EXPECT_TRUE(r.identical()) << format_multibody_report(*d.model, r);
  const size_t n = d.symbols->n_coordinates();
  EXPECT_EQ(r.entries, n * n + n * (2 + d.model->elements.size() + d.model->loads.size()));
  EXPECT_EQ(r.proved_at[1] + r.proved_at[2] + r.proved_at[3], r.entries);
  EXPECT_LT(r.max_acceleration_difference, 1e-12);
  EXPECT_EQ(r.states, 2u);
}

INSTANTIATE_TEST_SUITE_P(Models, MultibodyProof,
                         ::testing::Values("pendulum", "pendulum_cart_n3", "double_pendulum_spring", "spherical_pendulum", "free_body"));

TEST(MultibodyProof, APlantedErrorIsFoundAndNamed) {
  Derivation d = large("double_pendulum_spring");
  const MultibodyDerivation& mb = *d.multibody;
  // A wrong inertia term in M[th1, th2] of the Newton-Euler route.
  MultibodySystem wrong = mb.newton.system;
  wrong.M(0, 1) = wrong.M(0, 1) + d.symbols->named("m2") * GiNaC::pow(d.symbols->named("l2"), 2) / 100;
  MultibodyCheckReport r = check_multibody_routes(*d.symbols, *mb.trig, mb.lagrange, wrong, 2);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].part, "M");
  EXPECT_EQ(r.differences[0].row, "th1");
  EXPECT_EQ(r.differences[0].column, "th2");
  EXPECT_GT(r.max_acceleration_difference, 1e-6);  // and the solved accelerations show it
  // A spring column with the wrong lever: named with its line in the model file.
  wrong = mb.newton.system;
  wrong.elements[0].column(1, 0) = wrong.elements[0].column(0, 0);
  r = check_multibody_routes(*d.symbols, *mb.trig, mb.lagrange, wrong, 2);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].part, "element 'tie'");
  EXPECT_EQ(r.differences[0].row, "th2");
  const std::string text = read_file(data_path("models/large/double_pendulum_spring.toml"));
  EXPECT_EQ(fmt::format("{}:{}", r.differences[0].loc.line, r.differences[0].loc.column), line_col(text, "\"tie\"", 0));
  std::string report = format_multibody_report(*d.model, r);
  EXPECT_NE(report.find("DIFFER in 1 of"), std::string::npos) << report;
}

TEST(MultibodyProof, PastTheSizeBudgetEntriesAreProvedAtRandomRationalPoints) {
  // A budget of one term sends every nonzero difference's entry to level 2: exact evaluation at
  // random rational points (angles on the unit circle), which still finds a planted error.
  Derivation d = large("spherical_pendulum");
  const MultibodyDerivation& mb = *d.multibody;
  MultibodyCheckReport r = check_multibody_routes(*d.symbols, *mb.trig, mb.lagrange, mb.newton.system, 2, 1);
  EXPECT_TRUE(r.identical()) << format_multibody_report(*d.model, r);
  EXPECT_GT(r.proved_at[2], 5u);
  EXPECT_EQ(r.proved_at[1] + r.proved_at[2] + r.proved_at[3], r.entries);
  MultibodySystem wrong = mb.newton.system;
  wrong.gravity(1, 0) = wrong.gravity(1, 0) * (1 + GiNaC::pow(GiNaC::sin(d.symbols->named("theta")), 2) / 1000000);
  r = check_multibody_routes(*d.symbols, *mb.trig, mb.lagrange, wrong, 2, 1);
  ASSERT_EQ(r.differences.size(), 1u);
  EXPECT_EQ(r.differences[0].part, "gravity");
  EXPECT_EQ(r.differences[0].row, "phi");
}

TEST(MultibodyProof, CheckCommandExitsZeroAndPrintGivesJson) {
  CliResult c = run({"check", data_path("models/large/spherical_pendulum.toml")});
  EXPECT_EQ(c.code, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("routes are identical: 15 entries"), std::string::npos) << c.out;
  CliResult p = run({"print", data_path("models/large/pendulum.toml"), "--format", "json"});
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_NE(p.out.find("\"M\": [\n    [\"l^2*m\"]"), std::string::npos) << p.out;
  EXPECT_NE(p.out.find("\"f\": [\"-g*l*m*s_th\"]"), std::string::npos) << p.out;
  auto dir = scratch_dir("multibody-view");
  CliResult view = run({"view", data_path("models/large/pendulum.toml"), "-o", dir.string()});
  EXPECT_EQ(view.code, exit_unsupported) << view.err;  // not a scene that stands still
  EXPECT_FALSE(std::filesystem::exists(dir / "view.html"));
  CliResult statics = run({"statics", data_path("models/large/pendulum.toml")});
  EXPECT_EQ(statics.code, exit_unsupported) << statics.err;
  EXPECT_NE(statics.err.find("large-motion model"), std::string::npos) << statics.err;
}

TEST(MultibodyLinearization, PendulumSwingsAtSqrtGOverLAboutItsEquilibrium) {
  // Linearized about th = 0 (an equilibrium, so exact): m l^2 th'' + m g l th = 0.
  Derivation d = large("pendulum");
  ASSERT_TRUE(d.multibody->equilibrium.at_reference);
  const SymbolTable& s = *d.symbols;
  GiNaC::exmap v = s.parameter_values();
  EXPECT_TRUE(same(d.lagrange.M(0, 0), GiNaC::numeric(1, 4)));  // m l^2 = 1 * 0.5^2
  EXPECT_TRUE(same(d.lagrange.K(0, 0), (s.named("m") * s.named("g") * s.named("l")).subs(v)));
  CliResult c = run({"modes", data_path("models/large/pendulum.toml")});
  ASSERT_EQ(c.code, 0) << c.err;
  // w = sqrt(g/l) = sqrt(19.62) = 4.429447 1/s, f = w/(2 pi) = 0.704975 Hz
  EXPECT_NE(c.out.find(" 0.7050 "), std::string::npos) << c.out;
  EXPECT_NE(c.out.find(" 4.42945 "), std::string::npos) << c.out;
}

TEST(MultibodyLinearization, EqualsItsSmallMotionTwinExactly) {
  // The third route: the large-motion double pendulum (no gravity, its spring unstressed at the
  // reference) linearized about q = 0 against a small-motion model of the same bars and spring,
  // written by hand with linear motions: M, C, K and B_F entry by entry, exact rationals.
  Derivation large_model = large("double_pendulum_linearized");
  Derivation twin = derive_model_file(data_path("models/double_pendulum_twin.toml"));
  ASSERT_TRUE(large_model.multibody->equilibrium.at_reference);
  const GiNaC::exmap values = twin.symbols->parameter_values();
  const LinearSystem& a = large_model.lagrange;
  const LinearSystem& b = twin.lagrange;
  for (const auto& [name, x, y] : {std::tuple{"M", &a.M, &b.M}, std::tuple{"C", &a.C, &b.C}, std::tuple{"K", &a.K, &b.K},
                                   std::tuple{"B_F", &a.B_load, &b.B_load}}) {
    ASSERT_EQ(x->rows(), y->rows());
    ASSERT_EQ(x->cols(), y->cols());
    for (unsigned i = 0; i < x->rows(); ++i)
      for (unsigned j = 0; j < x->cols(); ++j) {
        EXPECT_TRUE(same((*x)(i, j), (*y)(i, j).subs(values))) << name << "[" << i << "," << j << "]";
        EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>((*x)(i, j)) && GiNaC::ex_to<GiNaC::numeric>((*x)(i, j)).is_rational())
            << name << "[" << i << "," << j << "] is not exact: " << (*x)(i, j);
      }
  }
  EXPECT_FALSE(b.K(0, 0).is_zero());  // the spring's stiffness is in both: the comparison can fail
}

TEST(MultibodyLinearization, DoublePendulumWithASpringFindsItsEquilibriumByNewton) {
  Derivation d = large("double_pendulum_spring");
  const MultibodyEquilibrium& e = d.multibody->equilibrium;
  ASSERT_FALSE(e.at_reference);
  // f(q*, 0, 0) = 0 to round-off, at the model's values.
  GiNaC::exmap m = d.symbols->parameter_values();
  for (size_t i = 0; i < 2; ++i) m[d.symbols->x(i)] = e.q[i], m[d.symbols->v(i)] = 0;
  m[d.symbols->named("F")] = 0;
  for (unsigned i = 0; i < 2; ++i) {
    GiNaC::ex r = d.multibody->equations.f(i, 0).subs(m).evalf();
    EXPECT_LT(std::fabs(GiNaC::ex_to<GiNaC::numeric>(r).to_double()), 1e-10) << r;
  }
}

// The reader's refusals, each at its line and column.
struct BadJoint {
  const char* name;
  const char* replace;
  const char* with;
  const char* culprit;
  const char* message;
};

void PrintTo(const BadJoint& b, std::ostream* os) { *os << b.name; }

class BadJointTest : public ::testing::TestWithParam<BadJoint> {};

TEST_P(BadJointTest, LocatedError) {
  const BadJoint& c = GetParam();
  std::string text = read_file(data_path("models/large/double_pendulum_spring.toml"));
  size_t at = text.find(c.replace);
  ASSERT_NE(at, std::string::npos) << c.replace;
  text.replace(at, std::string(c.replace).size(), c.with);
  auto dir = scratch_dir(std::string("badjoint-") + c.name);
  std::string path = write_file(dir / "m.toml", text);
  try {
    derive_model_file(path);
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    EXPECT_EQ(fmt::format("{}:{}", e.where().line, e.where().column), line_col(text, c.culprit)) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Reader, BadJointTest,
    ::testing::Values(
        BadJoint{"two_parents", "points = [\"upper.bottom\", \"lower.top\"]\naxis = \"Z\"\ncoordinates = [\"th2\"]",
                 "points = [\"ground\", \"upper.top\"]\naxis = \"Z\"\ncoordinates = [\"th2\"]", "\"elbow\"", "already the child of joint 'shoulder'"},
        BadJoint{"unknown_kind", "kind = \"revolute\"\npoints = [\"ground\"", "kind = \"hinge\"\npoints = [\"ground\"", "\"hinge\"", "unknown kind 'hinge'"},
        BadJoint{"unused_coordinate", "coordinates = [\"th2\"]", "coordinates = [\"th1\"]", "th1\"]\n\n[[elements]]", "already moves a joint"},
        BadJoint{"bare_ground_spring", "ends = [\"ground.anchor\"", "ends = [\"ground\"", "ground\", \"lower.tip\"]", "named [ground] point"},
        BadJoint{"unknown_ground_point", "ends = [\"ground.anchor\"", "ends = [\"ground.post\"", "ground.post", "the ground has no point 'post'"},
        BadJoint{"apart_at_reference", "position = [0, \"-l1 - l2/2\", 0]", "position = [0.1, \"-l1 - l2/2\", 0]", "\"elbow\"", "apart along X"},
        BadJoint{"tilted_axis_in_plane", "axis = \"Z\"\ncoordinates = [\"th2\"]", "axis = \"X\"\ncoordinates = [\"th2\"]", "\"X\"\ncoordinates = [\"th2\"]",
                 "rotation is about the plane's normal"},
        BadJoint{"small_motion_key", "mass = \"m2\"", "mass = \"m2\"\ntranslation = [0, 0, 0]", "[0, 0, 0]", "for small-motion models"}));

TEST(MultibodyReader, QuaternionRotationIsRefusedWithTheWayOut) {
  std::string text = read_file(data_path("models/large/spherical_pendulum.toml"));
  text.replace(text.find("rotation = \"ZXY\""), 16, "rotation = \"quaternion\"");
  auto dir = scratch_dir("quaternion");
  try {
    load_model(write_file(dir / "m.toml", text));
    ADD_FAILURE() << "accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("give an Euler sequence such as rotation = \"ZYX\""), std::string::npos) << e.what();
    EXPECT_EQ(fmt::format("{}:{}", e.where().line, e.where().column), line_col(text, "\"quaternion\""));
  }
}

}  // namespace
