// eomc simulate: the runs of analysis/simulation as a CSV per case, the events of nonlinear
// runs, a plot and the peak stresses; with --draw/--sweep a study (study_command).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/simulation.hpp"
#include "analysis/study.hpp"
#include "commands/stress_report.hpp"
#include "commands/study_command.hpp"
#include "commands/subcommands.hpp"
#include "eomc/svg_plot.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"

namespace eomc {

namespace {

// Runs every case, then writes <dir>/<case>.csv (and the events and loss CSVs of a nonlinear
// run), <dir>/plot.svg and stresses.json, only when every case succeeded.
int write_runs(const SimulateRequest& req, const std::string& output_dir, std::ostream& out, std::ostream& err) {
  Model base = load_model(req.model_path);
  Scenario sc = load_scenario(req.scenario_path, base);
  std::vector<CaseRun> runs = run_scenario(req, base, sc, err);
  std::filesystem::path dir = output_dir;  // created by the file writer
  // Render everything first, write at the end: a failure leaves no partial set of files.
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (const auto& run : runs) {
    // No NaN or Inf reaches a file: the first one names its case, column and time.
    for (const auto& row : run.rows)
      for (size_t i = 0; i < row.size(); ++i)
        if (!std::isfinite(row[i]))
          throw ModelError({sc.file, 0, 0},
                           fmt::format("case '{}': {} is {} at t = {:g} (an input or the solution is not finite there); nothing written",
                                       run.name, i == 0 ? std::string("the time") : "column '" + run.columns[i - 1] + "'",
                                       std::isnan(row[i]) ? "NaN" : "infinite", row[0]),
                           exit_run_failed);
    std::string csv = "t";
    for (const auto& c : run.columns) csv += "," + c;
    csv += "\n";
    for (const auto& row : run.rows) {
      for (size_t i = 0; i < row.size(); ++i) csv += fmt::format("{}{:.10g}", i ? "," : "", row[i]);
      csv += "\n";
    }
    files.push_back({dir / (run.name + ".csv"), csv});
    if (run.nonlinear) {
      // Every switching event, and each contact's loss intervals: located (adaptive, CVODE) or
      // the step that crossed it (fixed step).
      std::string ev = "event,time,direction,located,step_start,t_estimate\n";
      for (const auto& e : run.events)
        ev += fmt::format("{},{:.12g},{},{},{:.12g},{:.12g}\n", run.event_names[static_cast<size_t>(e.event)], e.t,
                          e.rising ? "engage" : "release", e.located ? "yes" : "no", e.step_start, e.t_estimate);
      files.push_back({dir / (run.name + "_events.csv"), ev});
      std::string loss = "contact,lifted_from,lifted_to,duration\n";
      for (const auto& l : run.loss_intervals)
        if (run.event_names[static_cast<size_t>(l.event)].ends_with(" contact"))
          loss += fmt::format("{},{:.12g},{:.12g},{:.12g}\n", run.event_names[static_cast<size_t>(l.event)], l.t_begin, l.t_end,
                            l.t_end - l.t_begin);
      files.push_back({dir / (run.name + "_loss.csv"), loss});
    }
  }
  if (!sc.plot.empty()) {
    rt::Figure fig;
    fig.title = sc.title.empty() ? base.name : sc.title;
    static const char* dashes[] = {"", "6,3", "2,2", "8,3,2,3"};
    for (const auto& coord : sc.plot) {
      rt::Panel panel;
      const Coordinate* c = nullptr;
      for (const auto& cc : base.coordinates)
        if (cc.name == coord) c = &cc;
      panel.title = fmt::format("{}: {}", coord, c ? c->description : "");
      panel.x_label = "t (s)";
      panel.y_label = fmt::format("{} ({})", coord, c && !c->unit.empty() ? c->unit : "model units");
      for (size_t k = 0; k < runs.size(); ++k) {
        const auto& run = runs[k];
        auto col = std::find(run.columns.begin(), run.columns.end(), coord);
        if (col == run.columns.end())
          throw ModelError({sc.file, sc.loc.line, sc.loc.column}, fmt::format("plot '{}' is not among the outputs", coord));
        size_t j = static_cast<size_t>(col - run.columns.begin()) + 1;
        rt::Series series{run.name, {}, {}, dashes[k % 4]};
        // Every integration step where the run kept them (nonlinear and fixed-step runs), not
        // only the output samples: a smooth response shows no kinks between them.
        auto tc = std::find(run.coordinates.begin(), run.coordinates.end(), coord);
        const bool steps = !run.trace.empty() && tc != run.coordinates.end();
        const size_t jt = static_cast<size_t>(tc - run.coordinates.begin()) + 1;
        for (const auto& row : steps ? run.trace : run.rows) {
          series.x.push_back(row[0]);
          series.y.push_back(row[steps ? jt : j]);
        }
        panel.series.push_back(std::move(series));
      }
      fig.panels.push_back(std::move(panel));
    }
    files.push_back({dir / "plot.svg", rt::render_svg(fig)});
  }
  const bool stresses = !runs.empty() && !runs.front().peak_stresses.empty();
  if (stresses) {
    std::vector<CasePeakStresses> peaks;
    for (const auto& run : runs) peaks.push_back({run.name, run.peak_stresses});
    files.push_back({dir / "stresses.json", peak_stresses_json(base.name, runs.front().stress_unit, peaks)});
  }
  write_files_atomically(files);  // all or nothing, also on SIGINT/SIGTERM
  for (const auto& run : runs) {
    out << fmt::format("case {}: {} steps by {}, {} samples -> {}\n", run.name, run.result.steps, run.method,
                       run.rows.size(), (dir / (run.name + ".csv")).string());
    for (const auto& p : run.peak_stresses) out << "  " << peak_stress_line(p, run.stress_unit) << "\n";
    if (!run.nonlinear) continue;
    bool lifted = false;
    for (const auto& l : run.loss_intervals) {
      if (!run.event_names[static_cast<size_t>(l.event)].ends_with(" contact")) continue;
      lifted = true;
      out << fmt::format("  {} lifted from t = {:.6f} to {:.6f} s ({:.1f} ms)\n", run.event_names[static_cast<size_t>(l.event)], l.t_begin,
                         l.t_end, 1e3 * (l.t_end - l.t_begin));
    }
    if (!lifted) out << "  every contact held\n";
    long unlocated = std::count_if(run.events.begin(), run.events.end(), [](const rt::ContactEvent& e) { return !e.located; });
    if (unlocated > 0)
      out << fmt::format("  {} events not located but stepped across (their times are the crossing steps' ends, in {}_events.csv; "
                         "dopri5 and cvode locate the others)\n", unlocated, run.name);
  }
  if (stresses) out << stress_summary_text(runs.front().stress_unit, runs.front().peak_stresses, (dir / "stresses.json").string());
  if (!sc.plot.empty()) out << "plot: " << (dir / "plot.svg").string() << "\n";
  out << (req.compile ? "solver: the emitted C++, compiled on the fly\n" : "solver: the derived matrices in process (add --compile for the emitted C++)\n");
  return exit_ok;
}

struct SimulateOptions {
  SimulateRequest request;
  std::vector<std::string> sets, draws, sweeps, statistics;
  std::string output_dir;
  double step = 0;            // --step, when given (counted by the parser)
  bool step_given = false;
  StudyRequest study;  // its samples, seed and threads; the rest from the options above
};

int simulate_command(const SimulateOptions& o, std::ostream& out, std::ostream& err) {
  SimulateRequest sim = o.request;
  sim.overrides = parse_overrides(o.sets);
  if (o.step_given) sim.step = o.step;  // checked by the analysis, with the duration
  const std::string stem = std::filesystem::path(sim.scenario_path).stem().string();
  if (!o.draws.empty() || !o.sweeps.empty() || o.study.samples > 0) {
    if (sim.compile) throw usage_error("--compile", "a study evaluates the model program in process; --compile is for single runs");
    if (sim.stresses) throw usage_error("--stresses", "stresses are outputs of single runs, not study statistics");
    StudyRequest study = o.study;
    for (const auto& d : o.draws) study.draws.push_back(parse_draw(d));
    for (const auto& s : o.sweeps) study.sweep.push_back(parse_sweep_axis(s));
    for (const auto& s : o.statistics) study.statistics.push_back(parse_statistic(s));
    study.simulate = sim;
    return study_command(study, o.output_dir.empty() ? default_output_dir(sim.model_path, stem + "_study") : o.output_dir, out, err);
  }
  sim.progress = isatty(fileno(stderr)) != 0;
  if (sim.skip_check) warn_unchecked(err);
  return write_runs(sim, o.output_dir.empty() ? default_output_dir(sim.model_path, stem) : o.output_dir, out, err);
}

}  // namespace

Subcommand add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  SimulateRequest& sim = o->request;
  CLI::App* simulate = app.add_subcommand("simulate", "integrate a model over a scenario: CSV per case and an SVG plot");
  simulate->add_option("model", sim.model_path, "model file (TOML)")->required();
  simulate->add_option("scenario", sim.scenario_path, "scenario file (TOML)")->required();
  simulate->add_option("-o,--output", o->output_dir, "output directory (default out/<model>/<scenario>)");
  simulate->add_option("--set", o->sets, "override a parameter in every case: NAME=VALUE (repeatable)");
  simulate->add_option("--method", sim.method,
                       "override the method: rkg, rk4, dopri5, exponential (linear models), cvode (models with force laws or gravity)");
  simulate->add_option("--step", o->step, "override the step (s): positive, at most the duration")
      ->each([o](const std::string&) { o->step_given = true; });
  simulate->add_flag("--skip-check", sim.skip_check, "do not compare the two routes first");
  simulate->add_flag("--compile", sim.compile, "integrate the emitted C++ solver, compiled on the fly and cached by content hash");
  simulate->add_flag("--stresses", sim.stresses,
                     "add bending, torsion and von Mises stress columns per beam section end and print each section's peak");
  // Studies (analysis/study.hpp): one case over many parameter points, derived once per topology.
  simulate->add_option("--case", sim.only_case, "run only this case (a study runs one case: this one, default the first)");
  simulate->add_option("--draw", o->draws, "Monte Carlo: draw a parameter per sample, NAME=uniform:LOW:HIGH, NAME=normal:MEAN:SD or "
                                           "NAME=lognormal:MU:SIGMA (repeatable)");
  simulate->add_option("--samples", o->study.samples, "Monte Carlo: number of samples");
  simulate->add_option("--seed", o->study.seed, "Monte Carlo: seed (default 1); a sample's values depend only on the seed and its index");
  simulate->add_option("--sweep", o->sweeps, "a grid study: NAME=FROM:TO:N (repeat to sweep several together, same N)");
  simulate->add_option("--stat", o->statistics, "a study's result per point: peak:OUTPUT, rms:OUTPUT (over every step) or f1 (repeatable)");
  simulate->add_option("--threads", o->study.threads, "threads for a study (default: every core)");
  return {simulate, [o](std::ostream& out, std::ostream& err) { return simulate_command(*o, out, err); }};
}

}  // namespace eomc
