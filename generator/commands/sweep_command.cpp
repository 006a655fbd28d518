// eomc modes --sweep: the sweep of analysis/sweep as sweep.csv and sweep.svg.
#include "commands/sweep_command.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "analysis/ranks.hpp"
#include "eomc/svg_plot.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"

namespace eomc {

namespace {

std::string sweep_csv(const SweepRequest& req, const std::vector<SweepPoint>& points) {
  std::string out = "point";
  for (const auto& a : req.axes) out += "," + a.name;
  for (int j = 0; j < req.modes; ++j) out += fmt::format(",f{}", j + 1);
  out += "\n";
  for (size_t k = 0; k < points.size(); ++k) {
    out += fmt::format("{}", k + 1);
    for (double v : points[k].values) out += fmt::format(",{}", v);  // shortest text that reads back exactly
    for (int j = 0; j < req.modes; ++j)
      out += j < static_cast<int>(points[k].frequencies.size()) ? fmt::format(",{:.10g}", points[k].frequencies[j]) : std::string(",");
    out += "\n";
  }
  return out;
}

std::string sweep_svg(const SweepRequest& req, const Model& model, const std::vector<SweepPoint>& points) {
  rt::Figure fig;
  std::string others;
  for (size_t i = 1; i < req.axes.size(); ++i) others += (others.empty() ? " (with " : ", ") + req.axes[i].name;
  if (!others.empty()) others += ")";
  fig.title = fmt::format("{}: natural frequencies against {}{}", model.name, req.axes[0].name, others);
  rt::Panel panel;
  const Parameter* p = nullptr;
  for (const auto& q : model.parameters)
    if (q.name == req.axes[0].name) p = &q;
  panel.title = fmt::format("lowest {} elastic modes{}", req.modes, req.min_hz > 0 ? fmt::format(" at or above {:g} Hz", req.min_hz) : "");
  panel.x_label = fmt::format("{}{}", req.axes[0].name, p && !p->unit.empty() ? " (" + p->unit + ")" : "");
  panel.y_label = "f (Hz)";
  static const char* dashes[] = {"", "6,3", "2,2", "8,3,2,3"};
  for (int j = 0; j < req.modes; ++j) {
    rt::Series s{fmt::format("f{}", j + 1), {}, {}, dashes[(j / 8) % 4]};
    for (const auto& pt : points) {
      if (j >= static_cast<int>(pt.frequencies.size())) continue;
      s.x.push_back(pt.values[0]);
      s.y.push_back(pt.frequencies[j]);
    }
    panel.series.push_back(std::move(s));
  }
  fig.panels.push_back(std::move(panel));
  return rt::render_svg(fig);
}

}  // namespace

int sweep_command(const SweepRequest& req, const std::string& output_dir, std::ostream& out, std::ostream& err) {
  SweepResult r;
  try {
    r = run_sweep(req, err);
  } catch (const ExitQuietly& e) {
    return e.code;  // another rank reports the failing point
  }
  const Ranks& ranks = Ranks::world();
  if (!ranks.root()) return exit_ok;
  const Model& base = r.model;
  const int n = static_cast<int>(r.points.size());
  std::filesystem::path dir = output_dir;
  write_files_atomically({{dir / "sweep.csv", sweep_csv(req, r.points)}, {dir / "sweep.svg", sweep_svg(req, base, r.points)}});
  out << fmt::format("eomc modes {}: {} sweep points{}, {} topologies derived, in {:.1f} s ({:.2f} s per point) -> {}, {}\n", base.file,
                     n, ranks.size() > 1 ? fmt::format(" on {} ranks", ranks.size()) : "", r.topologies, r.seconds, r.seconds / n,
                     (dir / "sweep.csv").string(), (dir / "sweep.svg").string());
  return exit_ok;
}

}  // namespace eomc
