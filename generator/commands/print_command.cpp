// eomc print: the derived equations as the thesis's Appendix C listing, LaTeX, Markdown or JSON,
// or the Newton-Euler route's interaction forces.
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "check/sanity_checks.hpp"
#include "commands/subcommands.hpp"
#include "derive/pipeline.hpp"
#include "output/print_multibody.hpp"
#include "derive/solve.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"
#include "output/print_equations.hpp"

namespace eomc {

namespace {

struct PrintOptions {
  std::string model_path, format = "appendix-c", output;
  std::vector<std::string> sets;
  bool skip_check = false, forces = false;
};

std::string render(const PrintOptions& o, std::ostream& err) {
  if (o.forces && o.format != "appendix-c" && o.format != "json")
    throw usage_error("--format", fmt::format("--forces prints the listing (appendix-c) or json, not {}", o.format));
  Derivation d = derive_model_file(o.model_path, parse_overrides(o.sets));
  report_sanity_warnings(d, err);
  if (o.skip_check)
    err << "eomc: warning: --skip-check: the Lagrange and Newton-Euler routes were not compared; these equations are unverified\n";
  else
    require_identical_routes(d, 3);
  if (d.multibody) {
    if (o.forces) throw unsupported({d.model->file, 0, 0}, "--forces for a large-motion model (its joint reactions are outputs of simulate)");
    if (o.format == "appendix-c") return multibody_listing(*d.model, *d.multibody);
    if (o.format == "latex") return multibody_latex(*d.model, *d.multibody);
    if (o.format == "markdown") return multibody_markdown(*d.model, *d.multibody);
    if (o.format == "json") return multibody_json(*d.model, *d.multibody);
  }
  if (o.forces) {
    if (!d.newton.full_system)
      throw unsupported({d.model->file, 0, 0}, "--forces for a model with massless coordinates, springs without points or bonds");
    SolvedInteractions z = solve_interactions(*d.symbols, d.newton.interactions, d.symbols->parameter_values());
    GiNaC::matrix rows(z.n_interactions, z.Z.cols());
    for (unsigned i = 0; i < z.n_interactions; ++i)
      for (unsigned j = 0; j < z.Z.cols(); ++j) rows(i, j) = z.Z(i, j);
    std::vector<std::string> names(z.unknowns.begin(), z.unknowns.begin() + static_cast<long>(z.n_interactions));
    if (o.format == "json") return json_interactions(*d.model, d.solved, names, rows);
    return interaction_listing(d.solved, names, rows);
  }
  if (o.format == "appendix-c") return appendix_c_listing(d.solved);
  if (o.format == "latex") return latex_matrices(*d.model, d.lagrange, d.bonds.get());
  if (o.format == "markdown") return markdown_matrices(*d.model, d.lagrange, d.symbols->parameter_values(), d.bonds.get());
  if (o.format == "json") return json_matrices(*d.model, d.solved, d.bonds.get());
  internal_bug("unhandled format " + o.format);
}

}  // namespace

Subcommand add_print_command(CLI::App& app) {
  auto o = std::make_shared<PrintOptions>();
  CLI::App* print = app.add_subcommand("print", "derive a model's equations of motion and print them");
  print->add_option("model", o->model_path, "model file (TOML)")->required();
  print->add_option("-f,--format", o->format, "appendix-c (default), latex, markdown or json")
      ->check(CLI::IsMember({"appendix-c", "latex", "markdown", "json"}));
  print->add_flag("--forces", o->forces, "list the interaction forces and moments of the Newton-Euler route instead");
  print->add_option("-o,--output", o->output, "write to this file instead of standard output");
  print->add_option("--set", o->sets, "override a parameter: NAME=VALUE (repeatable)");
  print->add_flag("--skip-check", o->skip_check, "do not compare the two routes first (the output is then unverified)");
  return {print, [o](std::ostream& out, std::ostream& err) {
            std::string text = render(*o, err);
            if (o->output.empty()) out << text << std::flush;
            else write_file_atomically(o->output, text);
            return exit_ok;
          }};
}

}  // namespace eomc
