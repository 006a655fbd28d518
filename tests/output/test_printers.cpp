// The printed forms: JSON for programs (names of every row and column), LaTeX and Markdown.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_helpers.hpp"

namespace {

using namespace eomc::testing;

TEST(JsonFormat, TractorMatricesAreNamedAndSolved) {
  CliResult r = run({"print", source_path("models/tractor.toml"), "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model"], "tractor");
  ASSERT_EQ(j["coordinates"].size(), 29u);
  EXPECT_EQ(j["coordinates"][9], "x10");
  EXPECT_EQ(j["road_inputs"][8], "y33");
  EXPECT_EQ(j["load_inputs"][0], "FDB1");
  // G has the thesis's 97 columns (eq 148): 29 x, 29 x', 18 y, 18 y', 3 FDB.
  const auto& G = j["G"];
  ASSERT_EQ(G["rows"].size(), 29u);
  ASSERT_EQ(G["columns"].size(), 97u);
  EXPECT_EQ(G["rows"][9], "x10_ddot");
  EXPECT_EQ(G["columns"][29], "x1_dot");
  EXPECT_EQ(G["columns"][58], "y11");
  EXPECT_EQ(G["columns"][76], "y11_dot");
  EXPECT_EQ(G["columns"][94], "FDB1");
  // x10'' row: KA1/M3 on x3 = 12*1.33e6/2^3/11.33 and K33/M3 on y33 = 20500/11.33.
  EXPECT_NEAR(G["values"][9][2].get<double>(), 1995000.0 / 11.33, 1e-8);
  EXPECT_NEAR(G["values"][9][58 + 8].get<double>(), 20500.0 / 11.33, 1e-10);
  // M is given with its names and is symmetric; M(x1,x1) = M1+M2+M5+M6 (eq 113).
  const auto& M = j["M"];
  EXPECT_EQ(M["rows"], j["coordinates"]);
  EXPECT_DOUBLE_EQ(M["values"][0][0].get<double>(), 1.83 + 1.83 + 128 + 5.1);
  for (size_t a = 0; a < 29; ++a)
    for (size_t b = 0; b < 29; ++b) EXPECT_EQ(M["values"][a][b], M["values"][b][a]);
  EXPECT_EQ(j["B_load"]["columns"].size(), 3u);
  // Drawbar: Q4 = -FDB2*DB3 - FDB3*YBAR (eq 111, 112d corrected) = -0.67*FDB2.
  EXPECT_DOUBLE_EQ(j["B_load"]["values"][3][1].get<double>(), -0.67);
}

TEST(LatexFormat, QuarterCarEntriesAreTheNonzeroOnes) {
  CliResult r = run({"print", data_path("models/quarter_car.toml"), "--format", "latex"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\\documentclass{article}"), std::string::npos);
  EXPECT_NE(r.out.find("M(\\mathrm{zs},\\,\\mathrm{zs}) &= \\mathit{ms} \\\\"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("C(\\mathrm{zs},\\,\\mathrm{zu}) &= - \\mathit{cs} \\\\"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("B_{y}(\\mathrm{zu},\\,\\mathrm{zr}) &= \\mathit{kt} \\\\"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("M(\\mathrm{zs},\\,\\mathrm{zu})"), std::string::npos) << "zero entries are not printed";
  EXPECT_NE(r.out.find("\\end{document}"), std::string::npos);
}

TEST(MarkdownFormat, TractorShowsSymbolicEntries) {
  CliResult r = run({"print", source_path("models/tractor.toml"), "--format", "markdown"});
  ASSERT_EQ(r.code, 0) << r.err;
  // eq 122 / TRB C(10,10): K(x10,x10) = K33 + KA1 + KA2 with KA1 = 12EI/L53^3, KA2 = 12EI/L37^3.
  size_t k_section = r.out.find("## K:");
  ASSERT_NE(k_section, std::string::npos);
  std::string entry = line_starting(r.out, "| x10 | x10 | `", k_section);
  ASSERT_FALSE(entry.empty());
  EXPECT_NE(entry.find("K33"), std::string::npos) << entry;
  EXPECT_NE(entry.find("L53^(-3)"), std::string::npos) << entry;  // factor order follows GiNaC hashing
  EXPECT_NE(entry.find("L37^(-3)"), std::string::npos) << entry;
}

TEST(OutputFile, WrittenAtomicallyAndIdenticalToStdout) {
  auto dir = scratch_dir("output-file");
  std::string out = (dir / "tractor.txt").string();
  CliResult to_file = run({"print", source_path("models/tractor.toml"), "-o", out});
  ASSERT_EQ(to_file.code, 0) << to_file.err;
  EXPECT_EQ(to_file.out, "");
  CliResult to_stdout = run({"print", source_path("models/tractor.toml")});
  EXPECT_EQ(read_file(out), to_stdout.out) << "the numeric listing is the same on every run";
  EXPECT_FALSE(std::filesystem::exists(out + ".eomc-tmp"));
}

}  // namespace
