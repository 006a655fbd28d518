// eomc simulate --samples / --sweep: the study of analysis/study as samples.csv, summary.csv and histogram.svg.
#include "commands/study_command.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "analysis/ranks.hpp"
#include "eomc/svg_plot.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"

namespace eomc {

namespace {

std::string samples_csv(const StudyResult& r) {
  std::string out = "point";
  for (const auto& n : r.parameter_names) out += "," + n;
  for (const auto& l : r.statistic_labels) out += "," + l;
  out += "\n";
  for (size_t k = 0; k < r.parameters.size(); ++k) {
    out += fmt::format("{}", k + 1);
    for (double v : r.parameters[k]) out += fmt::format(",{}", v);  // shortest text that reads back exactly
    for (double v : r.statistics[k]) out += fmt::format(",{:.10g}", v);
    out += "\n";
  }
  return out;
}

std::string summary_csv(const StudyResult& r) {
  std::string out = "statistic,mean,std,min,p5,p50,p95,max\n";
  for (size_t s = 0; s < r.summaries.size(); ++s) {
    const rt::Summary& m = r.summaries[s];
    out += fmt::format("{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", r.statistic_labels[s], m.mean, m.std, m.min, m.p5,
                       m.p50, m.p95, m.max);
  }
  return out;
}

// One histogram panel per statistic, 20 equal bins between its extremes, drawn as steps.
std::string histogram_svg(const Model& model, const StudyResult& r) {
  rt::Figure fig;
  fig.title = fmt::format("{} [{}]: {} points", model.name, r.case_name, r.parameters.size());
  for (size_t s = 0; s < r.summaries.size(); ++s) {
    const rt::Summary& m = r.summaries[s];
    const int bins = 20;
    double lo = m.min, hi = m.max > m.min ? m.max : m.min + 1;
    std::vector<int> count(bins, 0);
    for (const auto& row : r.statistics)
      count[static_cast<size_t>(std::clamp(static_cast<int>((row[s] - lo) / (hi - lo) * bins), 0, bins - 1))]++;
    rt::Panel panel;
    panel.title = fmt::format("{}: mean {:.4g}, std {:.3g}, p5 {:.4g}, p95 {:.4g}", r.statistic_labels[s], m.mean, m.std, m.p5, m.p95);
    panel.x_label = r.statistic_labels[s];
    panel.y_label = "points";
    rt::Series steps{"count", {}, {}, ""};
    for (int b = 0; b < bins; ++b) {
      double x0 = lo + (hi - lo) * b / bins, x1 = lo + (hi - lo) * (b + 1) / bins;
      steps.x.insert(steps.x.end(), {x0, x1});
      steps.y.insert(steps.y.end(), {static_cast<double>(count[static_cast<size_t>(b)]), static_cast<double>(count[static_cast<size_t>(b)])});
    }
    panel.series.push_back(std::move(steps));
    fig.panels.push_back(std::move(panel));
  }
  return rt::render_svg(fig);
}

}  // namespace

int study_command(const StudyRequest& req, const std::string& output_dir, std::ostream& out, std::ostream& err) {
  StudyResult r;
  try {
    r = run_study(req, err);
  } catch (const ExitQuietly& e) {
    return e.code;
  }
  if (!Ranks::world().root()) return exit_ok;  // rank 0 writes
  Model base = load_model(req.simulate.model_path);
  std::filesystem::path dir = output_dir;
  // Rendered first, written at the end: a failure leaves no partial set of files.
  std::vector<std::pair<std::filesystem::path, std::string>> files = {
      {dir / "samples.csv", samples_csv(r)}, {dir / "summary.csv", summary_csv(r)}, {dir / "histogram.svg", histogram_svg(base, r)}};
  for (const auto& [path, text] : files) write_file_atomically(path, text);
  out << fmt::format("eomc study {} [{}]: {} points\n", base.file, r.case_name, r.parameters.size());
  out << fmt::format("{:<28} {:>14} {:>12} {:>14} {:>14} {:>14}\n", "statistic", "mean", "std", "p5", "p50", "p95");
  for (size_t s = 0; s < r.summaries.size(); ++s) {
    const rt::Summary& m = r.summaries[s];
    out << fmt::format("{:<28} {:>14.6g} {:>12.4g} {:>14.6g} {:>14.6g} {:>14.6g}\n", r.statistic_labels[s], m.mean, m.std, m.p5, m.p50, m.p95);
  }
  out << fmt::format("-> {}, {}, {}\n", (dir / "samples.csv").string(), (dir / "summary.csv").string(), (dir / "histogram.svg").string());
  return exit_ok;
}

}  // namespace eomc
