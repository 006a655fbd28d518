// The peak section stresses of simulate runs as text and JSON.
#pragma once

#include <string>
#include <vector>

#include "analysis/section_stresses.hpp"

namespace eomc {

// "peak von Mises of axle: 1.2e+06 lb/ft^2 (8333 psi) at the root, t = 0.32 s (sigma_b ..., tau ...)".
std::string peak_stress_line(const PeakStress& p, const StressUnit& unit);

// The lines after the peaks: the unit, what a peak is over, the von Mises combination, the JSON
// file, and each stated 'assumed' reason once with its sections.
std::string stress_summary_text(const StressUnit& unit, const std::vector<PeakStress>& peaks, const std::string& json_path);

// The peaks of every case as JSON: {"model", "unit", "also", "combination", "cases": [{"case",
// "sections": [{"element", "end", "t", "von_mises", "sigma_b", "tau", [also values], "assumed"}]}]}.
struct CasePeakStresses {
  std::string case_name;
  std::vector<PeakStress> peaks;
};
std::string peak_stresses_json(const std::string& model_name, const StressUnit& unit, const std::vector<CasePeakStresses>& cases);

}  // namespace eomc
