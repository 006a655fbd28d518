// Shared helpers for eomc's tests: running the CLI in-process and writing scratch model files.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <ginac/ginac.h>
#include <gtest/gtest.h>

#include "commands/cli.hpp"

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

// One CSV line split at commas outside double quotes ("" is a quote inside).
inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// Rows of a CSV file with '#' comments and a header line, as maps from column name.
inline std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << path;
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::string> header;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto fields = split_csv(line);
    if (header.empty()) {
      header = fields;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

// The first line of `text` at or after `from` that starts with `prefix` (empty when none).
inline std::string line_starting(const std::string& text, const std::string& prefix, size_t from = 0) {
  size_t at = text.find(prefix, from);
  while (at != std::string::npos && at > 0 && text[at - 1] != '\n') at = text.find(prefix, at + 1);
  return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
}

// "line:col" (1-based) of the first occurrence of `what` in `text`, `offset` columns into it.
inline std::string line_col(const std::string& text, const std::string& what, int offset = 0) {
  size_t pos = text.find(what);
  EXPECT_NE(pos, std::string::npos) << what;
  if (pos == std::string::npos) return "?";
  int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  size_t line_start = text.rfind('\n', pos);
  int col = static_cast<int>(pos - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
  return fmt::format("{}:{}", line, col + offset);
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
