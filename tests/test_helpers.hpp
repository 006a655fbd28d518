// Shared helpers for eomc's tests: running the CLI in-process and writing scratch model files.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include "cli.hpp"

namespace eomc::testing {

struct CliResult {
  int code;
  std::string out, err;
};

inline CliResult run(std::vector<std::string> args) {
  args.insert(args.begin(), "eomc");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  int code = eomc::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A fresh scratch directory per test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("eomc-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

inline std::string data_path(const std::string& rel) { return std::string(EOMC_TEST_DATA) + "/" + rel; }
inline std::string source_path(const std::string& rel) { return std::string(EOMC_SOURCE_DIR) + "/" + rel; }

// Exact symbolic equality of two expressions, with both printed on failure.
inline ::testing::AssertionResult same(const GiNaC::ex& a, const GiNaC::ex& b) {
  if ((a - b).expand().normal().is_zero()) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os << a << "  !=  " << b;
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace eomc::testing
