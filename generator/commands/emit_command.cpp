// eomc emit: the model's specialized C++ solver (and its Python module), written only where a
// file changed.
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "check/sanity_checks.hpp"
#include "commands/subcommands.hpp"
#include "derive/pipeline.hpp"
#include "model/model_error.hpp"
#include "output/emit_cpp.hpp"
#include "output/emit_force_laws.hpp"
#include "output/emit_multibody.hpp"
#include "output/emit_python.hpp"
#include "output/output_files.hpp"

namespace eomc {

namespace {

struct EmitOptions {
  std::string model_path, output_dir;
  bool skip_check = false, python = false;
};

int emit_command(const EmitOptions& o, std::ostream& out, std::ostream& err) {
  Derivation d = derive_model_file(o.model_path);
  report_sanity_warnings(d, err);
  if (o.skip_check)
    err << "eomc: warning: --skip-check: the Lagrange and Newton-Euler routes were not compared; these equations are unverified\n";
  else
    require_identical_routes(d, 3);
  std::vector<EmittedFile> files;
  if (d.multibody) {
    // Large motion: M(q), f, the outputs and the residual's partials as straight-line code.
    if (o.python) throw unsupported({o.model_path, 0, 0}, "--python for a large-motion model");
    files = emit_multibody(d.multibody->equations, o.model_path, d.model->source_text);
  } else if (d.nonlinear) {
    // Gravity or force laws: the routes' own system closed by the laws (NonlinearSystem).
    if (o.python) throw unsupported({o.model_path, 0, 0}, "--python for a model with gravity or force laws");
    files = emit_nonlinear_model(d, o.model_path, d.model->source_text);
  } else {
    files = emit_model(d, o.model_path, d.model->source_text);
    if (o.python) files.push_back(emit_python_module(d, o.model_path, d.model->source_text));
  }
  int changed = write_if_changed(o.output_dir, files);
  out << fmt::format("eomc emit: {} -> {} ({} file(s) changed)\n", o.model_path, o.output_dir, changed);
  return exit_ok;
}

}  // namespace

Subcommand add_emit_command(CLI::App& app) {
  auto o = std::make_shared<EmitOptions>();
  CLI::App* emit = app.add_subcommand("emit", "emit the model's specialized C++ solver (header and source)");
  emit->add_option("model", o->model_path, "model file (TOML)")->required();
  emit->add_option("-o,--output", o->output_dir, "output directory, e.g. generated/<model>")->required();
  emit->add_flag("--skip-check", o->skip_check, "do not compare the two routes first");
  emit->add_flag("--python", o->python, "also emit <model>_python.cpp, a pybind11 module around the solver");
  return {emit, [o](std::ostream& out, std::ostream& err) { return emit_command(*o, out, err); }};
}

}  // namespace eomc
