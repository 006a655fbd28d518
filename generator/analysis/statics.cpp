// Statics: the derivation's equilibrium, confirmed by the runtime model, and its report rows.
#include "analysis/statics.hpp"

#include <cmath>

#include <fmt/format.h>

#include "check/check_derivation.hpp"
#include "check/sanity_checks.hpp"
#include "model/model_error.hpp"
#include "output/model_program.hpp"

namespace eomc {

Eigen::VectorXd static_state_of(const Derivation& d, const rt::ForceLawModel& model) {
  const int n = model.n_states() / 2;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * n);
  int j = 0;
  for (size_t i = 0; i < d.model->coordinates.size(); ++i)
    if (!d.model->coordinates[i].massless) x(j++) = d.nonlinear->statics.q[i];
  // The runtime's Newton iteration from the derivation's state: both must find the same point.
  Eigen::VectorXd refined = x;
  std::string why;
  std::vector<double> u(static_cast<size_t>(model.n_inputs()), 0.0);
  if (!rt::static_state(model, u.data(), refined, why))
    throw ModelError({d.model->file, 0, 0}, "no static equilibrium: " + why);
  const double scale = std::max(1e-12, x.lpNorm<Eigen::Infinity>());
  if ((refined - x).lpNorm<Eigen::Infinity>() > 1e-8 * scale)
    internal_bug(fmt::format("the static equilibria of the derivation and the runtime model differ by {:.3g}", (refined - x).lpNorm<Eigen::Infinity>()));
  return refined;
}

Equilibrium equilibrium_of(const Derivation& d) {
  Equilibrium e;
  e.model = std::make_unique<rt::ForceLawModel>(std::make_shared<const rt::NonlinearProgram>(compile_nonlinear_program(d)));
  e.x = static_state_of(d, *e.model);
  std::vector<double> u(static_cast<size_t>(e.model->n_inputs()), 0.0);
  e.outputs.resize(static_cast<size_t>(e.model->n_outputs()));
  e.model->outputs(0, e.x.data(), u.data(), e.outputs.data());
  return e;
}

namespace {

std::vector<StaticsRow> statics_rows(const Derivation& d, const Equilibrium& eq) {
  std::vector<StaticsRow> rows;
  const rt::ForceLawModel& model = *eq.model;
  const std::vector<double>& out = eq.outputs;
  const int n = model.n_states() / 2;
  for (int i = 0; i < n; ++i) rows.push_back({"coordinate", model.state_name(i), eq.x(i), "static deflection from the unstressed reference"});
  const int nz = model.linear_part().n_outputs();
  for (int k = 0; k < nz; ++k) {
    std::string name = model.output_name(k);
    if (name.starts_with("guide.")) continue;  // implicit guides: reactions of directions no body uses
    rows.push_back({"force", name, out[static_cast<size_t>(k)], ""});
  }
  for (size_t k = 0; k < d.nonlinear->elements.size(); ++k) {
    const NonlinearElement& el = d.nonlinear->elements[k];
    double T = out[static_cast<size_t>(nz) + k];
    if (el.kind == rt::ForceLaw::Kind::contact)
      rows.push_back({"contact", el.name, -T, fmt::format("load (compression); deflection {:.6g}", -d.nonlinear->statics.elongation[k])});
    else
      rows.push_back({"tension", el.name, T, fmt::format("{} law", el.kind == rt::ForceLaw::Kind::linear ? "switched linear" : law_kind_name(el.spring->law->kind))});
  }
  return rows;
}

}  // namespace

StaticsReport run_statics(const StaticsRequest& req, std::ostream& err) {
  Derivation d = derive_model_file(req.model_path, req.overrides);
  require_small_motion(d, "statics");
  report_sanity_warnings(d, err);  // an unstable equilibrium (K indefinite about it), undefined tangents, neutral directions
  if (req.skip_check) err << "eomc: warning: --skip-check: the two routes were not compared\n";
  else require_identical_routes(d);
  StaticsReport r;
  r.model_name = d.model->name;
  r.gravity = d.model->gravity.has_value();
  r.nonlinear = d.nonlinear != nullptr;
  if (r.nonlinear) r.rows = statics_rows(d, equilibrium_of(d));
  return r;
}

}  // namespace eomc
