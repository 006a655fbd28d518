// The peak section stresses of simulate runs as text and JSON.
#include "commands/stress_report.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "output/print_equations.hpp"

namespace eomc {

std::string peak_stress_line(const PeakStress& p, const StressUnit& unit) {
  std::string also = unit.also.empty() ? "" : fmt::format(" ({:.6g} {})", p.von_mises * unit.also_per_unit, unit.also);
  return fmt::format("peak von Mises of {}: {:.6g} {}{} at the {}, t = {:.6g} s (sigma_b {:.6g}, tau {:.6g})", p.element, p.von_mises,
                     unit.name, also, p.end, p.t, p.sigma_b, p.tau);
}

std::string stress_summary_text(const StressUnit& unit, const std::vector<PeakStress>& peaks, const std::string& json_path) {
  std::string out = fmt::format("stresses in {}, peaks over the CSV rows (output_every = 1 for every step); von Mises = "
                                "sqrt((sigma_b + |sigma_axial|)^2 + 3 tau^2) at the outer fibre, transverse shear neglected -> {}\n",
                                unit.name, json_path);
  std::vector<std::pair<std::string, std::string>> assumed;  // reason, its sections
  for (const auto& p : peaks) {
    if (!p.assumed) continue;
    auto it = std::find_if(assumed.begin(), assumed.end(), [&](const auto& a) { return a.first == *p.assumed; });
    if (it == assumed.end()) assumed.push_back({*p.assumed, "'" + p.element + "'"});
    else it->second += ", '" + p.element + "'";
  }
  for (const auto& [reason, sections] : assumed) out += fmt::format("  section of {} assumed: {}\n", sections, reason);
  return out;
}

std::string peak_stresses_json(const std::string& model_name, const StressUnit& unit, const std::vector<CasePeakStresses>& cases) {
  std::string out = fmt::format(
      "{{\n  \"model\": {},\n  \"unit\": {},\n  \"also\": {},\n  \"also_per_unit\": {:.17g},\n"
      "  \"combination\": {},\n  \"cases\": [\n",
      json_string(model_name), json_string(unit.name), json_string(unit.also), unit.also_per_unit,
      json_string("von_mises = sqrt((sigma_b + |sigma_axial|)^2 + 3 tau^2) at the outer fibre where bending and axial stress add; "
                  "transverse shear neglected; peak over the CSV rows"));
  for (size_t k = 0; k < cases.size(); ++k) {
    out += fmt::format("    {{\"case\": {}, \"sections\": [\n", json_string(cases[k].case_name));
    const auto& peaks = cases[k].peaks;
    for (size_t i = 0; i < peaks.size(); ++i) {
      const PeakStress& p = peaks[i];
      out += fmt::format("      {{\"element\": {}, \"end\": {}, \"t\": {:.17g}, \"von_mises\": {:.17g}, \"sigma_b\": {:.17g}, "
                         "\"tau\": {:.17g}",
                         json_string(p.element), json_string(p.end), p.t, p.von_mises, p.sigma_b, p.tau);
      if (!unit.also.empty()) out += fmt::format(", \"von_mises_also\": {:.17g}", p.von_mises * unit.also_per_unit);
      if (p.assumed) out += fmt::format(", \"assumed\": {}", json_string(*p.assumed));
      out += i + 1 < peaks.size() ? "},\n" : "}\n";
    }
    out += k + 1 < cases.size() ? "    ]},\n" : "    ]}\n";
  }
  return out + "  ]\n}\n";
}

}  // namespace eomc
