// Bad input: each mistake gives one line "file:line:col: error: ..." naming the culprit,
// a non-zero exit code and no output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fmt/format.h>

#include "model/model_error.hpp"
#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

struct BadInput {
  const char* name;
  const char* replace;      // text in the quarter-car model to replace
  const char* with;         // its replacement
  const char* culprit;      // where the diagnostic must point (first occurrence after replacement)
  int culprit_offset;       // columns into the culprit
  const char* message;      // substring the message must contain
  int exit_code;
};

// Line and column (1-based) of the first occurrence of `what` in `text`.
std::pair<int, int> locate(const std::string& text, const std::string& what) {
  size_t pos = text.find(what);
  EXPECT_NE(pos, std::string::npos) << what;
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  size_t line_start = text.rfind('\n', pos);
  int col = static_cast<int>(pos - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
  return {line, col};
}

void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, OneLineDiagnosticNonZeroExitNoOutput) {
  const BadInput& c = GetParam();
  std::string text = read_file(data_path("models/quarter_car.toml"));
  size_t pos = text.find(c.replace);
  ASSERT_NE(pos, std::string::npos) << c.replace;
  text.replace(pos, std::string(c.replace).size(), c.with);
  auto dir = scratch_dir(std::string("bad-") + c.name);
  std::string model = write_file(dir / "model.toml", text);
  std::string output = (dir / "out.txt").string();

  for (const char* format : {"appendix-c", "json", "latex"}) {
    CliResult r = run({"print", model, "--format", format, "-o", output});
    EXPECT_EQ(r.code, c.exit_code) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(std::filesystem::exists(output)) << "a failed run must leave no output file";
    EXPECT_FALSE(std::filesystem::exists(output + ".eomc-tmp"));
    auto [line, col] = locate(text, c.culprit);
    std::string prefix = fmt::format("{}:{}:{}: error: ", model, line, col + c.culprit_offset);
    EXPECT_EQ(r.err.substr(0, prefix.size()), prefix) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
  // Without -o, nothing reaches standard output either.
  CliResult r = run({"print", model});
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.code, c.exit_code);
}

const BadInput cases[] = {
    {"malformed_toml", "[inputs]", "[inputs", "[inputs", 7, "malformed TOML", eomc::exit_model_error},
    {"unknown_symbol", "stiffness = \"kt\"", "stiffness = \"kt*kk\"", "kt*kk", 3, "unknown symbol 'kk' in element 'tyre' stiffness", eomc::exit_model_error},
    {"duplicate_name", "zu = \"unsprung", "ks = \"unsprung", "ks = \"unsprung", 0, "duplicate name 'ks': already defined at line", eomc::exit_model_error},
    {"missing_value", "ms = { value = 250.0, unit", "ms = { unit", "ms = { unit", 0, "parameter 'ms' has no value", eomc::exit_model_error},
    {"nonlinear_deflection", "direction = \"Z\"\nstiffness = \"kt\"", "direction = \"Z\"\nstiffness = \"kt\"\ndeflection = \"zu*zs\"", "zu*zs", 0, "in element 'tyre' deflection: a product of coordinates makes the energy non-quadratic", eomc::exit_model_error},
    {"nonlinear_velocity", "translation = [0, 0, \"zs\"]", "translation = [0, 0, \"zs + zs^2/10\"]", "zs + zs^2", 0, "nonlinear term '1/10*zs^2' in body 'body' translation along Z", eomc::exit_model_error},
    {"function_of_coordinate", "translation = [0, 0, \"zu\"]", "translation = [0, 0, \"sin(zu)\"]", "sin(zu)", 0, "nonlinear term 'sin(zu)'", eomc::exit_model_error},
    {"constant_term", "translation = [0, 0, \"zs\"]", "translation = [0, 0, \"zs + 0.1\"]", "zs + 0.1", 0, "constant term '1/10'", eomc::exit_model_error},
    {"negative_mass", "ms = { value = 250.0", "ms = { value = -250.0", "\"ms\"", 1, "body 'body' has mass -250", eomc::exit_model_error},
    {"missing_coordinate", "translation = [0, 0, \"zu\"]", "translation = [0, 0, \"zu + zq\"]", "zu + zq", 5, "unknown symbol 'zq' in body 'wheel' translation along Z", eomc::exit_model_error},
    {"coordinate_in_parameter_slot", "stiffness = \"ks\"", "stiffness = \"ks + zs\"", "ks + zs", 5, "'zs' is a coordinate; element 'suspension' stiffness may only use parameters", eomc::exit_model_error},
    {"unknown_key", "damping = \"cs\"", "dampng = \"cs\"", "dampng", 0, "unknown key 'dampng' in element 'suspension'", eomc::exit_model_error},
    {"unknown_point", "ends = [\"wheel.top\", \"body.seat\"]", "ends = [\"wheel.hub\", \"body.seat\"]", "wheel.hub", 0, "body 'wheel' has no point 'hub'", eomc::exit_model_error},
    {"singular_mass", "zu = \"unsprung mass displacement, up\"", "zu = \"unsprung mass displacement, up\"\nzq = \"a coordinate no body moves with\"", "zq =", 0, "the mass matrix is singular: coordinate(s) zq carry no mass", eomc::exit_model_error},
    {"written_rate", "stiffness = \"kt\"", "stiffness = \"kt\"\ndeflection = \"zu + zu_dot\"", "zu + zu_dot", 5, "'zu_dot' in element 'tyre' deflection: rates are derived by eomc", eomc::exit_model_error},
    {"massless_in_a_body", "zu = \"unsprung mass displacement, up\"", "zu = { description = \"unsprung\", massless = true }", "\"zu\"]", 1, "massless coordinate 'zu' appears in the motion of body 'wheel'", eomc::exit_model_error},
};

INSTANTIATE_TEST_SUITE_P(QuarterCarMutations, BadInputTest, ::testing::ValuesIn(cases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BadInput, MissingModelFileIsAnIoError) {
  CliResult r = run({"print", "/nonexistent/model.toml"});
  EXPECT_EQ(r.code, eomc::exit_io_error);
  EXPECT_EQ(r.err, "/nonexistent/model.toml: error: cannot open the model file\n");
}

TEST(BadInput, UnknownFormatIsAUsageError) {
  CliResult r = run({"print", data_path("models/quarter_car.toml"), "--format", "pdf"});
  EXPECT_EQ(r.code, eomc::exit_usage);
  EXPECT_EQ(r.out, "");
}

TEST(BadInput, BondsWithoutConnectionsOrEquationsAreAnError) {
  std::string text = read_file(data_path("models/quarter_car.toml")) + "\n[bonds]\n";
  auto dir = scratch_dir("bonds");
  std::string model = write_file(dir / "model.toml", text);
  CliResult r = run({"print", model});
  EXPECT_EQ(r.code, eomc::exit_model_error);
  EXPECT_NE(r.err.find("[bonds] is given but the model has no connection or bond equation"), std::string::npos) << r.err;
}

}  // namespace
