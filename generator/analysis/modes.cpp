// Modal analysis of a derivation: the runtime's eigensolution, energy shares by body, named zero modes.
#include "analysis/modes.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "check/sanity_checks.hpp"
#include "analysis/scenario.hpp"
#include "derive/solve.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"

namespace eomc {

ModesReport analyse_modes(const Derivation& d, double zero_tolerance) {
  return analyse_modes(d, d.solved, d.symbols->parameter_values(), zero_tolerance);
}

ModesReport analyse_modes(const Derivation& d, const SolvedSystem& solved, const GiNaC::exmap& values, double zero_tolerance) {
  ModesReport r;
  r.modes = rt::modal_analysis(to_eigen(solved.M), to_eigen(solved.C), to_eigen(solved.K), zero_tolerance);
  r.coordinates = solved.coordinates;
  // The body mass matrices are over all the model's coordinates; the mode shapes only over the
  // dynamic ones (massless coordinates condensed, and they carry no mass): pick those rows.
  std::vector<unsigned> dynamic;
  std::vector<std::string> all = d.symbols->coordinate_names();
  for (const auto& c : solved.coordinates)
    dynamic.push_back(static_cast<unsigned>(std::find(all.begin(), all.end(), c) - all.begin()));
  std::vector<Eigen::MatrixXd> parts;
  for (const auto& p : d.newton.parts) {
    if (p.kind != "body") continue;
    r.bodies.push_back(p.name);
    GiNaC::matrix m(static_cast<unsigned>(dynamic.size()), static_cast<unsigned>(dynamic.size()));
    const LinearSystem share = p.contribution();
    for (unsigned i = 0; i < m.rows(); ++i)
      for (unsigned j = 0; j < m.cols(); ++j) m(i, j) = share.M(dynamic[i], dynamic[j]).subs(values).evalf();
    parts.push_back(to_eigen(m));
  }
  for (const auto& mode : r.modes.undamped) r.energy.push_back(rt::energy_shares(mode.shape, parts));
  Eigen::MatrixXd zero(static_cast<Eigen::Index>(r.coordinates.size()), r.modes.zero_modes);
  for (int k = 0, c = 0; k < static_cast<int>(r.modes.undamped.size()); ++k)
    if (r.modes.undamped[k].zero_mode) zero.col(c++) = r.modes.undamped[k].shape;
  r.zero_names = name_zero_modes(d, solved, values, to_eigen(solved.K), zero);
  return r;
}

ModesRun run_modes(const ModesRequest& req, std::ostream& err) {
  ModesRun run{load_model(req.model_path), {}};
  const Model& base = run.model;
  const auto cases = parameter_cases(req.scenario_path, base, req.overrides);
  if (req.skip_check) err << "eomc: warning: --skip-check: the two routes were not compared\n";
  for (const auto& [name, overrides] : cases) {
    Derivation d = derive_model(base, overrides);
    require_linear_system(d);
    std::ostringstream warnings;
    report_sanity_warnings(d, warnings, req.zero_tolerance);
    if (!warnings.str().empty()) err << (name.empty() ? "" : fmt::format("eomc modes [{}]:\n", name)) << warnings.str();
    if (!req.skip_check) require_identical_routes(d, 2);
    ModesReport r = analyse_modes(d, req.zero_tolerance);
    r.case_name = name;
    run.cases.push_back(std::move(r));
  }
  return run;
}

}  // namespace eomc
