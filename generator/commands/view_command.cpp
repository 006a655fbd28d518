// eomc view: the model's scene with its modes or runs as one self-contained HTML page (view/).
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands/subcommands.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"
#include "view/view_html.hpp"

namespace eomc {

namespace {

struct ViewOptions {
  ViewRequest request;
  std::vector<std::string> sets;
  std::string output_dir;
};

// view.html (the modes) or view_<scenario>.html (its runs) in -o DIR, default out/<model>.
int view_command(const ViewOptions& o, std::ostream& out, std::ostream& err) {
  ViewRequest req = o.request;
  req.overrides = parse_overrides(o.sets);
  const bool modes = req.scenario_path.empty() || req.modes;
  if (req.skip_check && !modes) warn_unchecked(err);  // run_modes gives the warning itself
  const std::string html = render_view(req, err);
  const std::filesystem::path dir = o.output_dir.empty() ? default_output_dir(req.model_path) : o.output_dir;
  const std::string name =
      req.scenario_path.empty() ? "view.html" : fmt::format("view_{}.html", std::filesystem::path(req.scenario_path).stem().string());
  write_files_atomically({{dir / name, html}});  // whole or not at all, also on SIGINT/SIGTERM
  out << fmt::format("eomc view: wrote {} ({} kB; three.js {} inlined, opens with no network)\n", (dir / name).string(),
                     (html.size() + 512) / 1024, three_version());
  return exit_ok;
}

}  // namespace

Subcommand add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  ViewRequest& r = o->request;
  CLI::App* view = app.add_subcommand("view", "an interactive 3D view of the model, its modes and its runs, as one HTML file");
  view->add_option("model", r.model_path, "model file (TOML)")->required();
  view->add_option("scenario", r.scenario_path, "scenario file: its runs, one per case, animated (without one: the modes)");
  view->add_flag("--modes", r.modes, "with a scenario: the modes of each case as well");
  view->add_option("-o,--output", o->output_dir, "write view.html (view_<scenario>.html) into this directory (default out/<model>)");
  view->add_option("--set", o->sets, "override a parameter: NAME=VALUE (repeatable)");
  view->add_option("--zero-tolerance", r.zero_tolerance, "zero modes: |w^2| <= tolerance x max |w^2| (default 1e-10)");
  view->add_flag("--skip-check", r.skip_check, "do not compare the two routes first");
  view->footer(
      "Open the file in a browser (no network needed). Drag to orbit, right-drag to pan, wheel to zoom, hover for names.\n"
      "The URL hash fixes a frame: #mode=2&t=0.25&paused&ex=3 (t in periods), #case=soft&t=0.4&paused&plot=x10 (t in s).");
  return {view, [o](std::ostream& out, std::ostream& err) { return view_command(*o, out, err); }};
}

}  // namespace eomc
