// Expression tapes from GiNaC and the emitted large-motion solver: the tape equals GiNaC's evalf
// entry by entry, shares sin and cos of each angle, comes out the same twice; the emitted solver
// (compiled on the fly) equals the interpreted model; its text is the same bytes twice; names
// that are not C++ identifiers are refused.
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "analysis/compile_model.hpp"
#include "eomc/multibody_model.hpp"
#include "model/model_error.hpp"
#include "multibody_test_models.hpp"
#include "output/emit_multibody.hpp"
#include "output/multibody_program.hpp"

namespace {

using eomc::MultibodyEquations;

std::vector<MultibodyEquations> models() {
  return {eomc::test::simple_pendulum(), eomc::test::double_pendulum(), eomc::test::pendulum_on_cart(), eomc::test::n_link_pendulum_on_cart(3)};
}

// What the dynamics tape's outputs are, as GiNaC expressions: M's lower triangle, f, the
// outputs, then dr/dq and dr/dq' differentiated here from the whole residual.
std::vector<GiNaC::ex> expected_outputs(const MultibodyEquations& eq) {
  std::vector<GiNaC::ex> e;
  const size_t n = eq.q.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j <= i; ++j) e.push_back(eq.M(i, j));
  for (size_t i = 0; i < n; ++i) e.push_back(eq.f(i, 0));
  for (const auto& o : eq.outputs) e.push_back(o.value);
  for (const auto* z : {&eq.q, &eq.qd})
    for (size_t j = 0; j < n; ++j)
      for (size_t i = 0; i < n; ++i) {
        GiNaC::ex r = -eq.f(i, 0);
        for (size_t k = 0; k < n; ++k) r += eq.M(i, k) * eq.qdd[k];
        e.push_back(r.diff((*z)[j]));
      }
  return e;
}

// Random values of every variable in the program's layout (parameters at the model's values);
// the derived parameters from their definitions.
std::vector<double> random_variables(const MultibodyEquations& eq, const eomc::rt::MultibodyProgram& p, std::mt19937& rng, GiNaC::exmap& subs) {
  std::uniform_real_distribution<double> U(-2, 2);
  std::vector<double> v(static_cast<size_t>(p.n_variables()));
  auto vars = eomc::multibody_variables(eq);
  for (size_t i = 0; i < eq.parameters.size(); ++i) subs[eq.parameters[i]] = eq.parameter_values[i];
  for (const auto& [s, def] : eq.derived) subs[s] = def.subs(subs).evalf();
  for (const auto& [s, i] : vars) {
    if (subs.count(s)) v[static_cast<size_t>(i)] = GiNaC::ex_to<GiNaC::numeric>(subs[s].evalf()).to_double();
    else {
      v[static_cast<size_t>(i)] = U(rng);
      subs[s] = v[static_cast<size_t>(i)];
    }
  }
  return v;
}

// Every tape output against GiNaC's evalf of the same expression at random points: 1e-14
// relative (to max(|value|, 1): the models' entries are of order one, and a sin(a - b) read
// from the addition formulas is exact to the rounding of its terms).
TEST(ExpressionTape, EqualsGiNaCEvalf) {
  std::mt19937 rng(7);
  for (const auto& eq : models()) {
    const eomc::rt::MultibodyProgram p = eomc::multibody_program(eq);
    ASSERT_EQ(p.validate(), "");
    const auto expected = expected_outputs(eq);
    ASSERT_EQ(expected.size(), p.dynamics.outputs.size());
    for (int point = 0; point < 5; ++point) {
      GiNaC::exmap subs;
      const std::vector<double> v = random_variables(eq, p, rng, subs);
      std::vector<double> reg(static_cast<size_t>(p.dynamics.n_slots()));
      p.dynamics.evaluate(v.data(), reg.data());
      for (size_t k = 0; k < expected.size(); ++k) {
        const double exact = GiNaC::ex_to<GiNaC::numeric>(expected[k].subs(subs).evalf()).to_double();
        const double tape = reg[static_cast<size_t>(p.dynamics.outputs[k])];
        EXPECT_LE(std::fabs(tape - exact) / std::max(std::fabs(exact), 1.0), 1e-14) << eq.model_name << " output " << k << ": " << expected[k];
      }
    }
  }
}

TEST(ExpressionTape, SinAndCosOfEachAngleOnce) {
  for (const auto& eq : {eomc::test::double_pendulum(), eomc::test::n_link_pendulum_on_cart(5)}) {
    const eomc::rt::MultibodyProgram p = eomc::multibody_program(eq);
    int sines = 0, cosines = 0;
    for (const auto& in : p.dynamics.code) {
      sines += in.op == eomc::rt::TapeOp::sin;
      cosines += in.op == eomc::rt::TapeOp::cos;
      if (in.op == eomc::rt::TapeOp::sin || in.op == eomc::rt::TapeOp::cos) {
        EXPECT_EQ(p.dynamics.code[static_cast<size_t>(in.a)].op, eomc::rt::TapeOp::variable) << "sin/cos of a combination in " << eq.model_name;
      }
    }
    int angles = 0;
    for (bool a : eq.is_angle) angles += a;
    EXPECT_EQ(sines, angles) << eq.model_name;
    EXPECT_EQ(cosines, angles) << eq.model_name;
  }
}

// The parameter-only products (m2 l1 l2, the masses' partial sums) are hoisted into section 0.
TEST(ExpressionTape, HoistsWhatReadsOnlyParameters) {
  const eomc::rt::MultibodyProgram p = eomc::multibody_program(eomc::test::n_link_pendulum_on_cart(4));
  const auto& t = p.dynamics;
  ASSERT_EQ(t.n_sections(), 4);
  EXPECT_GT(t.section_end(0), 10);
  for (int i = t.section_begin(1); i < t.n_slots(); ++i) {
    const auto& in = t.code[static_cast<size_t>(i)];
    const int arity = eomc::rt::tape_op_arity(in.op);
    if (arity == 0) continue;
    const bool a_inv = in.a < t.section_end(0);
    const bool b_inv = arity == 1 || in.op == eomc::rt::TapeOp::ipow || in.b < t.section_end(0);
    EXPECT_FALSE(a_inv && b_inv) << "slot " << i << " reads only hoisted slots";
  }
}

TEST(ExpressionTape, SameTapeAndSameBytesTwice) {
  for (const auto& make : {+[] { return eomc::test::double_pendulum(); }, +[] { return eomc::test::n_link_pendulum_on_cart(4); }}) {
    // Fresh symbols each time (other serials, other GiNaC hash order), as in another process.
    const MultibodyEquations a = make(), b = make();
    const auto pa = eomc::multibody_program(a), pb = eomc::multibody_program(b);
    EXPECT_TRUE(pa.dynamics.code == pb.dynamics.code);
    EXPECT_EQ(pa.dynamics.outputs, pb.dynamics.outputs);
    const auto fa = eomc::emit_multibody(a, "models/x.toml", "bytes"), fb = eomc::emit_multibody(b, "models/x.toml", "bytes");
    ASSERT_EQ(fa.size(), 2u);
    for (size_t k = 0; k < fa.size(); ++k) {
      EXPECT_EQ(fa[k].name, fb[k].name);
      EXPECT_TRUE(fa[k].text == fb[k].text) << fa[k].name;
    }
  }
}

TEST(EmitMultibody, RefusesNamesThatAreNotIdentifiers) {
  auto eq = eomc::test::simple_pendulum();
  eq.parameter_names[0] = "int";
  EXPECT_THROW(eomc::emit_multibody(eq, "x", ""), eomc::ModelError);
  eq = eomc::test::simple_pendulum();
  eq.coordinate_names[0] = "th eta";
  EXPECT_THROW(eomc::emit_multibody(eq, "x", ""), eomc::ModelError);
}

TEST(EmitMultibody, EmittedCodeShape) {
  const auto files = eomc::emit_multibody(eomc::test::double_pendulum(), "models/double.toml", "x");
  const std::string& h = files[0].text;
  const std::string& c = files[1].text;
  EXPECT_NE(h.find("struct Params {\n  double m1 = 1.2;"), std::string::npos) << h;
  EXPECT_NE(h.find("constexpr int state_theta2_dot = 3;"), std::string::npos);
  EXPECT_NE(h.find("constexpr int output_energy_total = 2;"), std::string::npos);
  // sin and cos of each angle once in the dynamics, cos(theta1 - theta2) from them.
  const size_t begin = c.find("evaluate_dynamics"), end = c.find("evaluate_outputs");
  const std::string dyn = c.substr(begin, end - begin);
  auto count = [&](const std::string& what) {
    size_t k = 0;
    for (size_t at = dyn.find(what); at != std::string::npos; at = dyn.find(what, at + 1)) ++k;
    return k;
  };
  EXPECT_EQ(count("std::sin("), 2u) << dyn;
  EXPECT_EQ(count("std::cos("), 2u) << dyn;
}

// The emitted solver compiled on the fly and loaded: rhs, Jacobian and outputs equal the
// interpreted model's to 1e-12 relative (to max(|value|, 1)), before and after a parameter is set.
// The 16-link cart has more than 512 partials: its Jacobian is emitted in pieces.
TEST(EmitMultibody, CompiledSolverEqualsTheInterpretedModel) {
  const auto dir = std::filesystem::path(EOMC_TEST_SCRATCH) / "multibody-compiled";
  setenv("EOMC_CACHE_DIR", (dir / "cache").c_str(), 1);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-2, 2);
  std::vector<MultibodyEquations> compiled = models();
  compiled.push_back(eomc::test::n_link_pendulum_on_cart(16));
  for (const auto& eq : compiled) {
    std::ostringstream log;
    std::shared_ptr<eomc::rt::MultibodyModel> emitted = eomc::compile_and_load_multibody(eq, "tests/" + eq.model_name, eq.model_name, log);
    ASSERT_TRUE(emitted);
    eomc::rt::MultibodyModel interpreted(std::make_shared<eomc::rt::MultibodyProgram>(eomc::multibody_program(eq)));
    ASSERT_EQ(emitted->n_states(), interpreted.n_states());
    ASSERT_EQ(emitted->n_outputs(), interpreted.n_outputs());
    EXPECT_STREQ(emitted->model_name(), interpreted.model_name());
    for (int round = 0; round < 2; ++round) {
      if (round == 1) {
        const std::string name = eq.parameter_names.back();
        ASSERT_TRUE(emitted->set_parameter(name, 1.7));
        ASSERT_TRUE(interpreted.set_parameter(name, 1.7));
      }
      const int ns = interpreted.n_states(), no = interpreted.n_outputs();
      for (int k = 0; k < 5; ++k) {
        std::vector<double> x(static_cast<size_t>(ns)), u(static_cast<size_t>(interpreted.n_inputs()) + 1);
        for (auto& v : x) v = U(rng);
        for (auto& v : u) v = U(rng);
        std::vector<double> a(static_cast<size_t>(ns)), b(a), Ja(static_cast<size_t>(ns * ns)), Jb(Ja), oa(static_cast<size_t>(no) + 1), ob(oa);
        ASSERT_EQ(emitted->rhs(0.3, x.data(), u.data(), a.data()), 0);
        ASSERT_EQ(interpreted.rhs(0.3, x.data(), u.data(), b.data()), 0);
        ASSERT_EQ(emitted->jacobian(0.3, x.data(), u.data(), Ja.data()), 0);
        ASSERT_EQ(interpreted.jacobian(0.3, x.data(), u.data(), Jb.data()), 0);
        emitted->outputs(0.3, x.data(), u.data(), oa.data());
        interpreted.outputs(0.3, x.data(), u.data(), ob.data());
        auto near = [](double p, double q) { return std::fabs(p - q) <= 1e-12 * std::max({std::fabs(p), std::fabs(q), 1.0}); };
        for (int i = 0; i < ns; ++i) EXPECT_PRED2(near, a[static_cast<size_t>(i)], b[static_cast<size_t>(i)]) << eq.model_name << " dx " << i;
        for (int i = 0; i < ns * ns; ++i) EXPECT_PRED2(near, Ja[static_cast<size_t>(i)], Jb[static_cast<size_t>(i)]) << eq.model_name << " J " << i;
        for (int i = 0; i < no; ++i) EXPECT_PRED2(near, oa[static_cast<size_t>(i)], ob[static_cast<size_t>(i)]) << eq.model_name << " out " << i;
      }
    }
  }
  unsetenv("EOMC_CACHE_DIR");
}

}  // namespace
