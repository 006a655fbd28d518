// eomc check: the Lagrange and Newton-Euler routes compared entry by entry (and the bonds'
// congruences); the exit code says whether they agree.
#include <memory>

#include <CLI/CLI.hpp>

#include "check/check_derivation.hpp"
#include "check/route_check.hpp"
#include "check/sanity_checks.hpp"
#include "commands/subcommands.hpp"
#include "derive/pipeline.hpp"
#include "model/model_error.hpp"

namespace eomc {

namespace {

struct CheckOptions {
  std::string model_path;
  std::vector<std::string> sets;
  int points = 3;
};

// The check report goes to `out`.
int check_command(const CheckOptions& o, std::ostream& out, std::ostream& err) {
  Derivation d = derive_model_file(o.model_path, parse_overrides(o.sets));
  if (d.multibody) {
    MultibodyCheckReport r = check_multibody(d, o.points);
    out << format_multibody_report(*d.model, r) << std::flush;
    return r.identical() ? exit_ok : exit_check_failed;
  }
  report_sanity_warnings(d, err);
  CheckReport r = check(d, o.points);
  out << format_check_report(*d.model, r);
  bool bonds_agree = true;
  if (d.bonds) {
    std::string report;
    bonds_agree = check_bonds(d, report);
    out << report;
  }
  out << std::flush;
  return r.identical() && bonds_agree ? exit_ok : exit_check_failed;
}

}  // namespace

Subcommand add_check_command(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* check_cmd = app.add_subcommand("check", "prove that the Lagrange and Newton-Euler routes give the same equations");
  check_cmd->add_option("model", o->model_path, "model file (TOML)")->required();
  check_cmd->add_option("--set", o->sets, "override a parameter: NAME=VALUE (repeatable)");
  check_cmd->add_option("--points", o->points, "random rational parameter points for comparing G (default 3)")
      ->check(CLI::Range(1, 100));
  return {check_cmd, [o](std::ostream& out, std::ostream& err) { return check_command(*o, out, err); }};
}

}  // namespace eomc
