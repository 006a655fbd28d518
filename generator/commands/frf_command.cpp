// eomc frf: the frequency responses of analysis/frequency_response as a table, CSV, JSON and a Bode plot.
#include <cmath>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/frequency_response.hpp"
#include "commands/subcommands.hpp"
#include "eomc/svg_plot.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"
#include "output/print_equations.hpp"

namespace eomc {

namespace {

std::string pair_name(const rt::FrequencyModel& m, Eigen::Index o, Eigen::Index i) {
  return m.outputs[static_cast<size_t>(o)] + "/" + m.inputs[static_cast<size_t>(i)];
}

std::string frf_csv(const FrfCase& c) {
  std::string out = "frequency_hz";
  for (Eigen::Index o = 0; o < c.model.Ox.rows(); ++o)
    for (Eigen::Index i = 0; i < c.model.B0.cols(); ++i) {
      std::string p = pair_name(c.model, o, i);
      out += fmt::format(",{0}:mag,{0}:phase_deg,{0}:re,{0}:im", p);
    }
  out += "\n";
  for (const auto& pt : c.points) {
    if (pt.singular) continue;
    out += fmt::format("{:.10g}", pt.frequency_hz);
    for (Eigen::Index o = 0; o < pt.H.rows(); ++o)
      for (Eigen::Index i = 0; i < pt.H.cols(); ++i) {
        rt::Polar p = rt::polar(pt.H(o, i));
        out += fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g}", p.magnitude, p.phase_deg, p.re, p.im);
      }
    out += "\n";
  }
  return out;
}

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", v[i]);
  return "[" + s + "]";
}

std::string frf_json(const Model& model, const FrfCase& c) {
  std::vector<double> f, singular;
  for (const auto& pt : c.points) (pt.singular ? singular : f).push_back(pt.frequency_hz);
  std::string out = fmt::format(
      "{{\n  \"model\": {},\n  \"case\": {},\n  \"inputs\": {},\n  \"outputs\": {},\n  \"natural_frequencies_hz\": {},\n"
      "  \"singular_frequencies_hz\": {},\n  \"frequencies_hz\": {},\n  \"responses\": [\n",
      json_string(model.name), json_string(c.name), json_names(c.model.inputs), json_names(c.model.outputs), numbers(c.natural_hz),
      numbers(singular), numbers(f));
  const Eigen::Index p = c.model.Ox.rows(), m = c.model.B0.cols();
  for (Eigen::Index o = 0; o < p; ++o)
    for (Eigen::Index i = 0; i < m; ++i) {
      std::vector<double> re, im;
      for (const auto& pt : c.points)
        if (!pt.singular) re.push_back(pt.H(o, i).real()), im.push_back(pt.H(o, i).imag());
      out += fmt::format("    {{\"output\": {}, \"input\": {}, \"re\": {}, \"im\": {}}}{}\n", json_string(c.model.outputs[static_cast<size_t>(o)]),
                         json_string(c.model.inputs[static_cast<size_t>(i)]), numbers(re), numbers(im), o + 1 == p && i + 1 == m ? "" : ",");
    }
  return out + "  ]\n}\n";
}

std::string frf_svg(const Model& model, const FrfCase& c, bool linear) {
  rt::Figure fig;
  fig.title = fmt::format("{}{}: frequency response (dashed: undamped natural frequencies)", model.name, c.name.empty() ? "" : " [" + c.name + "]");
  rt::Panel mag, phase;
  mag.title = linear ? "magnitude" : "magnitude (dB re 1 model unit per unit input)";
  mag.x_label = phase.x_label = "f (Hz)";
  mag.y_label = linear ? "|H|" : "20 log10 |H| (dB)";
  mag.log_x = phase.log_x = true;
  mag.log_y = linear;
  phase.title = "phase";
  phase.y_label = "phase (deg)";
  mag.x_markers = phase.x_markers = c.natural_hz;
  static const char* dashes[] = {"", "6,3", "2,2", "8,3,2,3"};
  int k = 0;
  for (Eigen::Index o = 0; o < c.model.Ox.rows(); ++o)
    for (Eigen::Index i = 0; i < c.model.B0.cols(); ++i, ++k) {
      rt::Series sm{pair_name(c.model, o, i), {}, {}, dashes[(k / 8) % 4]}, sp = sm;
      for (const auto& pt : c.points) {
        if (pt.singular) {  // a gap in the line
          sm.x.push_back(pt.frequency_hz), sm.y.push_back(std::nan(""));
          sp.x.push_back(pt.frequency_hz), sp.y.push_back(std::nan(""));
          continue;
        }
        rt::Polar p = rt::polar(pt.H(o, i));
        sm.x.push_back(pt.frequency_hz);
        sm.y.push_back(linear ? p.magnitude : (p.magnitude > 0 ? 20 * std::log10(p.magnitude) : std::nan("")));
        sp.x.push_back(pt.frequency_hz);
        sp.y.push_back(p.phase_deg);
      }
      mag.series.push_back(std::move(sm));
      phase.series.push_back(std::move(sp));
    }
  fig.panels = {mag, phase};
  return rt::render_svg(fig);
}


struct FrfOptions {
  FrfRequest request;
  std::vector<std::string> sets;
  std::string output_dir;
  bool linear = false;  // Bode magnitude linear instead of dB
};

// Prints the peak of every pair, writes DIR/frf[_case].csv, .json and .svg, only after every
// case succeeded. Singular frequencies are left out of the files (named on stderr and in the JSON).
int frf_command(const FrfOptions& o, std::ostream& out, std::ostream& err) {
  FrfRequest req = o.request;
  req.overrides = parse_overrides(o.sets);
  const FrfRun run = run_frf(req, err);
  const Model& base = run.model;
  const std::vector<FrfCase>& cases = run.cases;
  const std::filesystem::path dir = o.output_dir.empty() ? default_output_dir(req.model_path, "frf") : o.output_dir;
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  std::string text;
  for (const FrfCase& c : cases) {
    const size_t n_points = c.points.size();
    text += fmt::format("eomc frf {}{}: {} coordinates, {} frequencies from {} to {} Hz ({} spacing)\n", base.file,
                        c.name.empty() ? "" : " [" + c.name + "]", c.coordinates, n_points, req.from, req.to, req.log ? "log" : "linear");
    text += fmt::format("  {:<32}  {:>14}  {:>12}\n", "output/input", "peak |H|", "at f (Hz)");
    for (Eigen::Index r = 0; r < c.model.Ox.rows(); ++r)
      for (Eigen::Index i = 0; i < c.model.B0.cols(); ++i) {
        double peak = -1, at = 0;
        for (const auto& pt : c.points)
          if (!pt.singular && std::abs(pt.H(r, i)) > peak) peak = std::abs(pt.H(r, i)), at = pt.frequency_hz;
        text += peak < 0 ? fmt::format("  {:<32}  {:>14}\n", pair_name(c.model, r, i), "(all singular)")
                         : fmt::format("  {:<32}  {:>14.6g}  {:>12.4f}\n", pair_name(c.model, r, i), peak, at);
      }
    std::string stem = c.name.empty() ? "frf" : "frf_" + c.name;
    files.push_back({dir / (stem + ".csv"), frf_csv(c)});
    files.push_back({dir / (stem + ".json"), frf_json(base, c)});
    files.push_back({dir / (stem + ".svg"), frf_svg(base, c, o.linear)});
  }
  for (const auto& [path, t] : files) write_file_atomically(path, t);
  out << text;
  for (const auto& f : files) out << "wrote " << f.first.string() << "\n";
  out << std::flush;
  return exit_ok;
}

}  // namespace

Subcommand add_frf_command(CLI::App& app) {
  auto o = std::make_shared<FrfOptions>();
  FrfRequest& r = o->request;
  CLI::App* frf = app.add_subcommand("frf", "frequency responses H(jw) from inputs to outputs: CSV, JSON and a Bode plot (SVG)");
  frf->add_option("model", r.model_path, "model file (TOML)")->required();
  frf->add_option("scenario", r.scenario_path, "scenario file: one response per case (optional)");
  frf->add_option("--input", r.inputs, "a road input (displacement with its rate) or a load (repeatable)")->required();
  frf->add_option("--output", r.outputs,
                  "x (coordinate), x' (velocity), x'' (acceleration), an interaction force, or a road input (repeatable)")
      ->required();
  frf->add_option("--from", r.from, "lowest frequency (Hz, > 0)")->required();
  frf->add_option("--to", r.to, "highest frequency (Hz)")->required();
  frf->add_option("--points", r.points, "number of frequencies, ends included (default 200)");
  frf->add_flag("--log", r.log, "space the frequencies equally in log f");
  frf->add_flag("--linear", o->linear, "Bode magnitude linear (log axis) instead of dB");
  frf->add_option("-o,--output-dir", o->output_dir, "output directory (default out/<model>/frf)");
  frf->add_option("--set", o->sets, "override a parameter: NAME=VALUE (repeatable)");
  frf->add_flag("--skip-check", r.skip_check, "do not compare the two routes first");
  return {frf, [o](std::ostream& out, std::ostream& err) { return frf_command(*o, out, err); }};
}

}  // namespace eomc
