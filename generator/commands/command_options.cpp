// The subcommands' shared option parsers and defaults.
#include "commands/command_options.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "model/symbols.hpp"
#include "model/model_error.hpp"

namespace eomc {

std::map<std::string, GiNaC::numeric> parse_overrides(const std::vector<std::string>& sets) {
  std::map<std::string, GiNaC::numeric> out;
  for (const auto& s : sets) {
    auto eq = s.find('=');
    std::string name = s.substr(0, eq), value = eq == std::string::npos ? "" : s.substr(eq + 1);
    bool ok = eq != std::string::npos && !name.empty() && !value.empty() &&
              value.find_first_not_of("0123456789.eE+-") == std::string::npos;
    if (ok) {
      try {
        out[name] = exact_rational(value);
      } catch (...) {
        ok = false;
      }
    }
    if (!ok) throw usage_error("--set", fmt::format("expected NAME=NUMBER, got '{}'", s));
  }
  return out;
}

std::string default_output_dir(const std::string& model_path, const std::string& leaf) {
  std::filesystem::path dir = std::filesystem::path("out") / std::filesystem::path(model_path).stem();
  if (!leaf.empty()) dir /= leaf;
  return dir.string();
}

void warn_unchecked(std::ostream& err) { err << "eomc: warning: --skip-check: the two routes were not compared\n"; }

}  // namespace eomc
