// Names in emitted solvers: Params fields and the state::, input::, output:: constants as the model
// names them, the rule for keywords, macros and dots, refused collisions, the identically zero
// outputs listed, and an emitted source that includes no Eigen (what keeps it quick to compile).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fmt/format.h>

#include "analysis/compile_model.hpp"
#include "derive/pipeline.hpp"
#include "derive/solve.hpp"
#include "model/model_error.hpp"
#include "output/emit_cpp.hpp"
#include "output/emitted_names.hpp"
#include "test_helpers.hpp"
#include "tractor/tractor.hpp"

namespace {

using namespace eomc::testing;
namespace tractor = eomc::generated::tractor;

TEST(EmittedNames, TheRuleKeepsPlainNamesAndRenamesKeywordsMacrosAndDots) {
  EXPECT_EQ(eomc::emitted_identifier("k3"), "k3");
  EXPECT_EQ(eomc::emitted_identifier("E_axle"), "E_axle");
  EXPECT_EQ(eomc::emitted_identifier("new"), "new_");
  EXPECT_EQ(eomc::emitted_identifier("and"), "and_");  // an alternative token
  EXPECT_EQ(eomc::emitted_identifier("M_PI"), "M_PI_");
  EXPECT_EQ(eomc::emitted_identifier("errno"), "errno_");
  EXPECT_EQ(eomc::emitted_identifier("axle_left_inner.tip.FX"), "axle_left_inner_tip_FX");
  EXPECT_EQ(eomc::emitted_identifier("1st.FZ"), "n_1st_FZ");
  EXPECT_EQ(eomc::emitted_identifier("Params", {"Params"}), "Params_");
  try {
    eomc::emitted_identifiers({"k.1", "ks", "k_1"}, "outputs", {{"m.toml", 3, 1}});
    FAIL() << "a collision was accepted";
  } catch (const eomc::ModelError& e) {
    EXPECT_EQ(e.diagnostic(), "m.toml:3:1: error: outputs 'k.1' and 'k_1' would both be the C++ name 'k_1' in the emitted solver; rename one");
  }
}

TEST(EmittedNames, TheTractorsConstantsIndexItsNames) {
  EXPECT_EQ(tractor::state::x10, 9);
  EXPECT_EQ(tractor::state::x10_dot, 9 + tractor::System::kCoordinates);
  EXPECT_EQ(tractor::output::K11, 0);
  EXPECT_STREQ(tractor::System::kOutputNames[tractor::output::axle_left_inner_tip_FX], "axle_left_inner.tip.FX");
  EXPECT_STREQ(tractor::System::kOutputNames[tractor::output::front_axle_pivot_MZ], "front_axle_pivot.MZ");
  tractor::System s;
  s.params().EI = 2.0e6;  // the field set_parameter("EI") sets
  EXPECT_TRUE(s.set_parameter("JG", 3.0e6));
  EXPECT_EQ(s.params().JG, 3.0e6);
  EXPECT_EQ(s.params().EI, 2.0e6);
  EXPECT_FALSE(s.set_parameter("P_EI", 1.0));  // the old field name is no parameter
  // Every constant in the header is its name's index, for every state, input and output.
  const std::string header = read_file(source_path("generated/tractor/tractor.hpp"));
  for (int i = 0; i < tractor::System::kOutputs; ++i)
    EXPECT_NE(header.find(fmt::format("inline constexpr int {} = {};", eomc::emitted_identifier(tractor::System::kOutputNames[i]), i)),
              std::string::npos)
        << tractor::System::kOutputNames[i];
  for (int i = 0; i < tractor::System::kInputs; ++i)
    EXPECT_NE(header.find(fmt::format("inline constexpr int {} = {};", tractor::System::kInputNames[i], i)), std::string::npos);
}

// The emitted solver parses no Eigen (the runtime's EmittedLinearModel holds the matrices): its
// header and source include only <array>, <string_view> and the runtime's Eigen-free headers.
TEST(EmittedNames, TheEmittedSolverIncludesNoEigen) {
  for (const char* file : {"generated/tractor/tractor.hpp", "generated/tractor/tractor.cpp", "generated/tram/tram.cpp"}) {
    std::istringstream text(read_file(source_path(file)));
    for (std::string line; std::getline(text, line);) {
      if (line.rfind("#include", 0) != 0) continue;
      EXPECT_TRUE(line == "#include <array>" || line == "#include <string_view>" || line == "#include \"eomc/emitted_linear_model.hpp\"" ||
                  line == "#include \"tractor.hpp\"" || line == "#include \"tram.hpp\"")
          << file << ": " << line;
    }
  }
}

// A quarter car whose parameters are named `mutable` (a keyword the loader does not
// reserve, as it does `new`), `M_PI` and `Params`: the fields get a trailing
// '_', set_parameter takes the model's names, and the solver compiles and runs. Its guides (the
// directions neither body moves in) are listed as identically zero, and are zero.
TEST(EmittedNames, KeywordParametersCompileAndZeroOutputsAreListed) {
  std::string text = read_file(data_path("models/quarter_car.toml"));
  for (auto [from, to] : {std::pair{"ks = 16000.0", "mutable = 16000.0"}, std::pair{"stiffness = \"ks\"", "stiffness = \"mutable\""},
                          std::pair{"cs = 1000.0", "M_PI = 1000.0"}, std::pair{"damping = \"cs\"", "damping = \"M_PI\""},
                          std::pair{"mu = 40.0", "Params = 40.0"}, std::pair{"mass = \"mu\"", "mass = \"Params\""}})
    text.replace(text.find(from), std::string(from).size(), to);
  auto dir = scratch_dir("emitted-names");
  setenv("EOMC_CACHE_DIR", (dir / "cache").c_str(), 1);
  const std::string path = write_file(dir / "quarter_car.toml", text);
  auto d = eomc::derive_model_file(path);
  auto files = eomc::emit_model(d, "quarter_car.toml", text);
  const std::string& h = files[0].text;
  EXPECT_NE(h.find("  double mutable_ = "), std::string::npos) << h;
  EXPECT_NE(h.find("  double M_PI_ = "), std::string::npos);
  EXPECT_NE(h.find("  double Params_ = "), std::string::npos);
  EXPECT_NE(files[1].text.find("{\"mutable\", &Params::mutable_}"), std::string::npos);

  auto z = eomc::solve_interactions(*d.symbols, d.newton.interactions, d.symbols->parameter_values());
  std::vector<int> zero;
  for (unsigned i = 0; i < z.n_interactions; ++i) {
    bool all = true;
    for (unsigned j = 0; j < z.Z.cols(); ++j) all = all && z.Z(i, j).is_zero();
    if (all) zero.push_back(static_cast<int>(i));
  }
  ASSERT_FALSE(zero.empty());
  EXPECT_NE(h.find(fmt::format("static constexpr std::array<int, {}> kZeroOutputs = {{{}}};", zero.size(), fmt::join(zero, ", "))),
            std::string::npos)
      << h;
  EXPECT_NE(h.find(fmt::format("outputs ({} identically zero).", zero.size())), std::string::npos);

  std::ostringstream log;
  auto model = eomc::compile_and_load(d, path, text, log);
  ASSERT_TRUE(model) << log.str();
  ASSERT_TRUE(model->set_parameter("mutable", 32000.0));
  EXPECT_FALSE(model->set_parameter("mutable_", 1.0));
  EXPECT_DOUBLE_EQ(model->A()(2, 0), -32000.0 / 250.0);  // zs'' row: -mutable / ms
  std::vector<double> x = {0.01, -0.02, 0.3, 0.1}, u(static_cast<size_t>(model->n_inputs()), 0.05), out(static_cast<size_t>(model->n_outputs()));
  model->outputs(x.data(), u.data(), out.data());
  for (int i = 0; i < model->n_outputs(); ++i) {
    const bool listed = std::find(zero.begin(), zero.end(), i) != zero.end();
    if (listed) EXPECT_EQ(out[static_cast<size_t>(i)], 0.0) << model->output_name(i);
    else EXPECT_NE(out[static_cast<size_t>(i)], 0.0) << model->output_name(i);
  }
}

TEST(EmittedNames, NamesThatCollideAreRefusedAtTheirLine) {
  std::string text = read_file(data_path("models/quarter_car.toml"));
  text.replace(text.find("ks = 16000.0"), 12, "mutable = 16000.0\nmutable_ = 1.0");
  text.replace(text.find("stiffness = \"ks\""), 16, "stiffness = \"mutable + mutable_\"");
  auto dir = scratch_dir("emitted-names-collide");
  CliResult r = run({"emit", write_file(dir / "quarter_car.toml", text), "-o", (dir / "gen").string()});
  EXPECT_EQ(r.code, eomc::exit_model_error) << r.err;
  EXPECT_NE(r.err.find("quarter_car.toml:9:"), std::string::npos) << r.err;  // mutable_, the second of the two
  EXPECT_NE(r.err.find("error: parameters 'mutable' and 'mutable_' would both be the C++ name 'mutable_' in the emitted solver"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "gen" / "quarter_car.hpp"));
}

}  // namespace
