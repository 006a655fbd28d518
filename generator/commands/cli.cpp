// The eomc command line: print, check, emit, simulate, modes (with sweeps), frf and psd, each a thin call
// into the stages below.
#include "commands/cli.hpp"

#include <cstdio>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <ginac/version.h>

#include "check/check_derivation.hpp"
#include "check/sanity_checks.hpp"
#include "commands/frf_command.hpp"
#include "commands/modes_command.hpp"
#include "commands/psd_command.hpp"
#include "commands/simulate_command.hpp"
#include "commands/statics_command.hpp"
#include "commands/study.hpp"
#include "commands/sweep.hpp"
#include "derive/pipeline.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"
#include "output/emit_cpp.hpp"
#include "output/emit_force_laws.hpp"
#include "output/emit_python.hpp"
#include "output/output_files.hpp"
#include "output/print_equations.hpp"

namespace eomc {

namespace {

// Parses "NAME=VALUE" parameter overrides; VALUE is an exact decimal.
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
    if (!ok) throw ModelError({"--set", 0, 0}, fmt::format("expected NAME=NUMBER, got '{}'", s), exit_usage);
  }
  return out;
}

struct Options {
  std::string model_path, format = "appendix-c", output;
  std::vector<std::string> sets;
  bool skip_check = false, forces = false;
  int points = 3;
};

// Runs the two-route check; a disagreement stops the command unless skipped (loudly).
void check_unless_skipped(const Derivation& d, const Options& o, std::ostream& err) {
  if (o.skip_check) {
    err << "eomc: warning: --skip-check: the Lagrange and Newton-Euler routes were not compared; "
           "these equations are unverified\n";
    return;
  }
  require_identical_routes(d, o.points);
}

std::string render_print(const Options& o, std::ostream& err) {
  if (o.forces && o.format != "appendix-c" && o.format != "json")
    throw ModelError({"--format", 0, 0}, fmt::format("--forces prints the listing (appendix-c) or json, not {}", o.format), exit_usage);
  Derivation d = derive_model_file(o.model_path, parse_overrides(o.sets));
  report_sanity_warnings(d, err);
  check_unless_skipped(d, o, err);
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

// The check report goes to `out`; the exit code says whether the routes agree.
int run_check(const Options& o, std::ostream& out, std::ostream& err) {
  Derivation d = derive_model_file(o.model_path, parse_overrides(o.sets));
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

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"eomc: equations-of-motion compiler for linear lumped-mass vibration models"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("eomc {} (GiNaC {}.{}.{})", EOMC_VERSION, GINACLIB_MAJOR_VERSION,
                                                GINACLIB_MINOR_VERSION, GINACLIB_MICRO_VERSION));
  Options o;
  CLI::App* print = app.add_subcommand("print", "derive a model's equations of motion and print them");
  print->add_option("model", o.model_path, "model file (TOML)")->required();
  print->add_option("-f,--format", o.format, "appendix-c (default), latex, markdown or json")
      ->check(CLI::IsMember({"appendix-c", "latex", "markdown", "json"}));
  print->add_flag("--forces", o.forces, "list the interaction forces and moments of the Newton-Euler route instead");
  print->add_option("-o,--output", o.output, "write to this file instead of standard output");
  print->add_option("--set", o.sets, "override a parameter: NAME=VALUE (repeatable)");
  print->add_flag("--skip-check", o.skip_check, "do not compare the two routes first (the output is then unverified)");
  CLI::App* check_cmd = app.add_subcommand("check", "prove that the Lagrange and Newton-Euler routes give the same equations");
  check_cmd->add_option("model", o.model_path, "model file (TOML)")->required();
  check_cmd->add_option("--set", o.sets, "override a parameter: NAME=VALUE (repeatable)");
  check_cmd->add_option("--points", o.points, "random rational parameter points for comparing G (default 3)")
      ->check(CLI::Range(1, 100));

  std::string emit_dir;
  CLI::App* emit = app.add_subcommand("emit", "emit the model's specialized C++ solver (header and source)");
  emit->add_option("model", o.model_path, "model file (TOML)")->required();
  emit->add_option("-o,--output", emit_dir, "output directory, e.g. generated/<model>")->required();
  emit->add_flag("--skip-check", o.skip_check, "do not compare the two routes first");
  bool emit_python = false;
  emit->add_flag("--python", emit_python, "also emit <model>_python.cpp, a pybind11 module around the solver");

  SimulateRequest sim;
  std::vector<std::string> sim_sets;
  CLI::App* simulate = app.add_subcommand("simulate", "integrate a model over a scenario: CSV per case and an SVG plot");
  simulate->add_option("model", sim.model_path, "model file (TOML)")->required();
  simulate->add_option("scenario", sim.scenario_path, "scenario file (TOML)")->required();
  simulate->add_option("-o,--output", sim.output_dir, "output directory (default out/<model>/<scenario>)");
  simulate->add_option("--set", sim_sets, "override a parameter in every case: NAME=VALUE (repeatable)");
  simulate->add_option("--method", sim.method, "override the method: rkg, rk4, dopri5, exponential");
  simulate->add_option("--step", sim.step, "override the step (s)");
  simulate->add_flag("--skip-check", sim.skip_check, "do not compare the two routes first");
  simulate->add_flag("--compile", sim.compile, "integrate the emitted C++ solver, compiled on the fly and cached by content hash");
  simulate->add_flag("--stresses", sim.stresses,
                     "add bending, torsion and von Mises stress columns per beam section end and print each section's peak");
  // Studies (study.hpp): one case over many parameter points, derived once per topology.
  StudyRequest study;
  std::vector<std::string> draws, sim_sweeps, stats;
  simulate->add_option("--case", sim.only_case, "run only this case (a study runs one case: this one, default the first)");
  simulate->add_option("--draw", draws, "Monte Carlo: draw a parameter per sample, NAME=uniform:LOW:HIGH, NAME=normal:MEAN:SD or "
                                        "NAME=lognormal:MU:SIGMA (repeatable)");
  simulate->add_option("--samples", study.samples, "Monte Carlo: number of samples");
  simulate->add_option("--seed", study.seed, "Monte Carlo: seed (default 1); a sample's values depend only on the seed and its index");
  simulate->add_option("--sweep", sim_sweeps, "a grid study: NAME=FROM:TO:N (repeat to sweep several together, same N)");
  simulate->add_option("--stat", stats, "a study's result per point: peak:OUTPUT, rms:OUTPUT (over every step) or f1 (repeatable)");
  simulate->add_option("--threads", study.threads, "threads for a study (default: every core)");

  ModesRequest modes_req;
  std::vector<std::string> modes_sets;
  CLI::App* modes = app.add_subcommand("modes", "natural frequencies, damping ratios, mode shapes and energy shares");
  modes->add_option("model", modes_req.model_path, "model file (TOML)")->required();
  modes->add_option("scenario", modes_req.scenario_path, "scenario file: one analysis per case (optional)");
  modes->add_option("-o,--output", modes_req.output_dir, "also write modes*.csv and modes*.json into this directory");
  modes->add_option("--set", modes_sets, "override a parameter: NAME=VALUE (repeatable)");
  modes->add_option("--zero-tolerance", modes_req.zero_tolerance, "zero modes: |w^2| <= tolerance x max |w^2| (default 1e-10)");
  modes->add_flag("--skip-check", modes_req.skip_check, "do not compare the two routes first");
  // The sweep (sweep.hpp): e.g. the shuttle's frequencies against the Booster level (Figure 6).
  std::vector<std::string> sweeps;
  SweepRequest sweep_req;
  modes->add_option("--sweep", sweeps,
                    "sweep a parameter: NAME=FROM:TO:N (N values, ends included; repeat to sweep several together, same N); "
                    "writes sweep.csv and sweep.svg into -o DIR (default out/<model>), progress on stderr");
  modes->add_option("--sweep-modes", sweep_req.modes, "frequencies per sweep point: the lowest elastic ones (default 8)");
  modes->add_option("--sweep-min-hz", sweep_req.min_hz, "leave out modes below this frequency, e.g. 5 for the shuttle's 1-3 Hz slosh modes (default 0)");
  modes->footer(
      "Sweep example (the shuttle report's Figure 6: Orbiter full, both Booster tanks from empty to full):\n"
      "  eomc modes models/shuttle.toml --set level5=0.983 --set level7=0.983 \\\n"
      "      --sweep level1=0:0.983:21 --sweep level3=0:0.983:21 --sweep-min-hz 5 -o out/shuttle\n"
      "Each topology (the items its 'when' conditions keep) is derived once and checked by both routes unless --skip-check; "
      "every point is evaluated exactly from it. A failing point stops the sweep, names the point and writes no file.");

  FrfRequest frf_req;
  std::vector<std::string> frf_sets;
  CLI::App* frf = app.add_subcommand("frf", "frequency responses H(jw) from inputs to outputs: CSV, JSON and a Bode plot (SVG)");
  frf->add_option("model", frf_req.model_path, "model file (TOML)")->required();
  frf->add_option("scenario", frf_req.scenario_path, "scenario file: one response per case (optional)");
  frf->add_option("--input", frf_req.inputs, "a road input (displacement with its rate) or a load (repeatable)")->required();
  frf->add_option("--output", frf_req.outputs,
                  "x (coordinate), x' (velocity), x'' (acceleration), an interaction force, or a road input (repeatable)")
      ->required();
  frf->add_option("--from", frf_req.from, "lowest frequency (Hz, > 0)")->required();
  frf->add_option("--to", frf_req.to, "highest frequency (Hz)")->required();
  frf->add_option("--points", frf_req.points, "number of frequencies, ends included (default 200)");
  frf->add_flag("--log", frf_req.log, "space the frequencies equally in log f");
  frf->add_flag("--linear", frf_req.linear, "Bode magnitude linear (log axis) instead of dB");
  frf->add_option("-o,--output-dir", frf_req.output_dir, "output directory (default out/<model>/frf)");
  frf->add_option("--set", frf_sets, "override a parameter: NAME=VALUE (repeatable)");
  frf->add_flag("--skip-check", frf_req.skip_check, "do not compare the two routes first");

  PsdRequest psd_req;
  std::vector<std::string> psd_sets;
  CLI::App* psd = app.add_subcommand("psd", "response PSDs and RMS over a random road (ISO 8608 or a table), ISO 2631-1 ride comfort");
  psd->add_option("model", psd_req.model_path, "model file (TOML)")->required();
  psd->add_option("road", psd_req.road_path, "road file (TOML): the PSD, the tracks and the wheels")->required();
  psd->add_option("--speed", psd_req.speed, "vehicle speed (model length unit per second, > 0)")->required();
  psd->add_option("--output", psd_req.outputs, "x, x', x'', an interaction force or a road input (repeatable)");
  psd->add_option("--comfort", psd_req.comfort, "ISO 2631-1 weighted RMS of an acceleration: NAME''=AXIS, AXIS z (Wk) or x, y (Wd) (repeatable)");
  psd->add_option("--from", psd_req.from, "lower end of the band (Hz, default 0.5)");
  psd->add_option("--to", psd_req.to, "upper end of the band (Hz, default 50)");
  psd->add_option("--points", psd_req.points, "log-spaced frequencies over the band (default 1000)");
  psd->add_option("-o,--output-dir", psd_req.output_dir, "output directory (default out/<model>/psd)");
  psd->add_option("--set", psd_sets, "override a parameter: NAME=VALUE (repeatable)");
  psd->add_flag("--skip-check", psd_req.skip_check, "do not compare the two routes first");

  StaticsRequest statics_req;
  std::vector<std::string> statics_sets;
  CLI::App* statics = app.add_subcommand("statics", "static equilibrium under gravity: deflections, element forces, contact loads");
  statics->add_option("model", statics_req.model_path, "model file (TOML)")->required();
  statics->add_option("--format", statics_req.format, "table (default), csv or json");
  statics->add_option("-o,--output", statics_req.output, "write to this file instead of standard output");
  statics->add_option("--set", statics_sets, "override a parameter: NAME=VALUE (repeatable)");
  statics->add_flag("--skip-check", statics_req.skip_check, "do not compare the two routes first");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::ostringstream o2, er;
    int code = app.exit(e, o2, er);
    out << o2.str();
    err << er.str();
    return code == 0 ? exit_ok : exit_usage;
  }

  try {
    if (check_cmd->parsed()) return run_check(o, out, err);
    if (emit->parsed()) {
      Derivation d = derive_model_file(o.model_path);
      report_sanity_warnings(d, err);
      check_unless_skipped(d, o, err);
      std::vector<EmittedFile> files;
      if (d.nonlinear) {
        // Gravity or force laws: the routes' own system closed by the laws (NonlinearSystem).
        if (emit_python) throw unsupported({o.model_path, 0, 0}, "--python for a model with gravity or force laws");
        files = emit_nonlinear_model(d, o.model_path, d.model->source_text);
      } else {
        files = emit_model(d, o.model_path, d.model->source_text);
        if (emit_python) files.push_back(emit_python_module(d, o.model_path, d.model->source_text));
      }
      int changed = write_if_changed(emit_dir, files);
      out << fmt::format("eomc emit: {} -> {} ({} file(s) changed)\n", o.model_path, emit_dir, changed);
      return exit_ok;
    }
    if (modes->parsed() && !sweeps.empty()) {
      if (!modes_req.scenario_path.empty())
        throw ModelError({"--sweep", 0, 0}, "--sweep and a scenario file cannot be combined", exit_usage);
      sweep_req.model_path = modes_req.model_path;
      sweep_req.output_dir = !modes_req.output_dir.empty()
                                 ? modes_req.output_dir
                                 : (std::filesystem::path("out") / std::filesystem::path(modes_req.model_path).stem()).string();
      sweep_req.overrides = parse_overrides(modes_sets);
      for (const auto& s : sweeps) sweep_req.axes.push_back(parse_sweep_axis(s));
      sweep_req.zero_tolerance = modes_req.zero_tolerance;
      sweep_req.skip_check = modes_req.skip_check;
      return sweep_command(sweep_req, out, err);
    }
    if (modes->parsed()) {
      modes_req.overrides = parse_overrides(modes_sets);
      return modes_command(modes_req, out, err);
    }
    if (frf->parsed()) {
      frf_req.overrides = parse_overrides(frf_sets);
      if (frf_req.output_dir.empty())
        frf_req.output_dir = (std::filesystem::path("out") / std::filesystem::path(frf_req.model_path).stem() / "frf").string();
      return frf_command(frf_req, out, err);
    }
    if (statics->parsed()) {
      statics_req.overrides = parse_overrides(statics_sets);
      return run_statics(statics_req, out, err);
    }
    if (psd->parsed()) {
      psd_req.overrides = parse_overrides(psd_sets);
      if (psd_req.outputs.empty() && psd_req.comfort.empty())
        throw ModelError({"--output", 0, 0}, "name at least one --output or --comfort", exit_usage);
      if (psd_req.output_dir.empty())
        psd_req.output_dir = (std::filesystem::path("out") / std::filesystem::path(psd_req.model_path).stem() / "psd").string();
      return psd_command(psd_req, out, err);
    }
    if (simulate->parsed()) {
      sim.overrides = parse_overrides(sim_sets);
      if (!draws.empty() || !sim_sweeps.empty() || study.samples > 0) {
        if (sim.compile) throw ModelError({"--compile", 0, 0}, "a study evaluates the model program in process; --compile is for single runs", exit_usage);
        if (sim.stresses) throw ModelError({"--stresses", 0, 0}, "stresses are outputs of single runs, not study statistics", exit_usage);
        for (const auto& d : draws) study.draws.push_back(parse_draw(d));
        for (const auto& s : sim_sweeps) study.sweep.push_back(parse_sweep_axis(s));
        for (const auto& s : stats) study.statistics.push_back(parse_statistic(s));
        if (sim.output_dir.empty())
          sim.output_dir = (std::filesystem::path("out") / std::filesystem::path(sim.model_path).stem() /
                            (std::filesystem::path(sim.scenario_path).stem().string() + "_study")).string();
        study.simulate = sim;
        return study_command(study, out, err);
      }
      if (sim.output_dir.empty())
        sim.output_dir = (std::filesystem::path("out") / std::filesystem::path(sim.model_path).stem() /
                          std::filesystem::path(sim.scenario_path).stem()).string();
      sim.progress = isatty(fileno(stderr)) != 0;
      if (sim.skip_check) err << "eomc: warning: --skip-check: the two routes were not compared\n";
      return simulate_command(sim, out, err);
    }
    std::string text = render_print(o, err);
    if (o.output.empty()) out << text << std::flush;
    else write_file_atomically(o.output, text);
    return exit_ok;
  } catch (const ModelError& e) {
    err << e.diagnostic() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    err << "eomc bug: unexpected exception: " << e.what() << "\n";
    return exit_internal;
  }
}

}  // namespace eomc
