// What the subcommands share: the option parsers (--set), the default output folders, the
// skip-check warning, and the form every subcommand takes (subcommands.hpp).
#pragma once

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace CLI {
class App;
}

namespace eomc {

// A parsed subcommand's action: writes its report to `out`, diagnostics to `err`, returns the
// exit code. Nothing runs before the whole command line has parsed.
using CommandAction = std::function<int(std::ostream& out, std::ostream& err)>;

// A subcommand as run_cli sees it: the CLI11 app (to ask whether it parsed) and its action.
struct Subcommand {
  CLI::App* app = nullptr;
  CommandAction run;
};

// "NAME=VALUE" parameter overrides, VALUE an exact decimal; a malformed one is a usage error at --set.
std::map<std::string, GiNaC::numeric> parse_overrides(const std::vector<std::string>& sets);

// out/<model stem>[/<leaf>]: where a command writes when -o is not given.
std::string default_output_dir(const std::string& model_path, const std::string& leaf = "");

// The one warning of --skip-check: the equations or results rest on one route alone.
void warn_unchecked(std::ostream& err);

}  // namespace eomc
