// Physical sanity checks of a derived model at its parameter values: negative stiffness or damping, K indefinite, mechanisms.
#include "check/sanity_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "check/zero_modes.hpp"
#include "derive/solve.hpp"
#include "model/evaluate.hpp"
#include "model/symbols.hpp"

namespace eomc {

std::string SanityWarning::diagnostic() const {
  if (loc.line > 0) return fmt::format("{}:{}:{}: warning: {}", loc.file, loc.line, loc.column, message);
  return fmt::format("{}: warning: {}", loc.file, message);
}

std::string largest_components(const std::vector<std::string>& names, const Eigen::VectorXd& shape, size_t count) {
  const Eigen::VectorXd v = shape.norm() > 0 ? Eigen::VectorXd(shape / shape.norm()) : shape;
  std::vector<size_t> idx(static_cast<size_t>(v.size()));
  std::iota(idx.begin(), idx.end(), size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return std::fabs(v[static_cast<Eigen::Index>(a)]) > std::fabs(v[static_cast<Eigen::Index>(b)]); });
  double big = idx.empty() ? 0 : std::fabs(v[static_cast<Eigen::Index>(idx[0])]);
  // The sign convention of a shape: its largest component positive.
  double sign = !idx.empty() && v[static_cast<Eigen::Index>(idx[0])] < 0 ? -1 : 1;
  std::string out;
  for (size_t k = 0; k < std::min(count, idx.size()); ++k) {
    double c = sign * v[static_cast<Eigen::Index>(idx[k])];
    if (std::fabs(c) < 1e-3 * big) break;
    out += fmt::format("{}{} {:+.3f}", k ? ", " : "", names[idx[k]], c);
  }
  return out;
}

namespace {

// Stiffnesses and dampings of the elements, each with what it is.
void negative_elements(const Derivation& d, std::vector<SanityWarning>& out) {
  const SymbolTable& sym = *d.symbols;
  const GiNaC::exmap values = sym.parameter_values();
  for (const auto& e : d.model->elements) {
    if (e.negative) continue;
    std::string w = fmt::format("element '{}'", e.name);
    auto check = [&](const std::optional<ExprText>& x, const std::string& what, const char* meaning) {
      if (!x) return;
      GiNaC::ex v = evaluate_at(sym.parse(*x, scope_parameters, w + " " + what), values, *x, w + " " + what).evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) return;
      double value = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
      if (value < 0)
        out.push_back({x->loc, fmt::format("{} {} '{}' is {:g} at the parameter values: a negative {}; if intended, state why "
                                           "with negative = \"...\" in the element",
                                           w, what, x->text, value, meaning)});
    };
    // A negative EI or JG of a section is an error before this (model/evaluate.hpp,
    // require_possible_values); a rate or a damping may be negative on purpose.
    if (auto s = std::get_if<Spring>(&e.kind)) {
      check(s->stiffness, "stiffness", "spring rate");
      check(s->damping, "damping", "damping");
      if (s->law && s->law->kind == LawKind::asymmetric_damping) {  // the law's damping in bound and in rebound
        check(s->law->bound, "law bound", "damping");
        check(s->law->rebound, "law rebound", "damping");
      }
    } else if (auto t = std::get_if<Torsion>(&e.kind)) {
      check(t->stiffness, "stiffness", "torsional spring rate");
      check(t->damping, "damping", "damping");
    }
  }
}

void modal_checks(const Derivation& d, double zero_tolerance, std::vector<SanityWarning>& out) {
  const Eigen::MatrixXd M = to_eigen(d.solved.M), K = to_eigen(d.solved.K);
  if (M.rows() == 0) return;
  {
    // The values alone first (several times cheaper for a large model): the shapes are needed
    // only when a mode is zero or negative, and the values are the same either way.
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> values(K, M, Eigen::EigenvaluesOnly);
    if (values.info() != Eigen::Success) return;
    const Eigen::VectorXd& w2 = values.eigenvalues();
    const double scale = w2.cwiseAbs().maxCoeff();
    bool flagged = false;
    for (Eigen::Index j = 0; j < w2.size(); ++j) flagged = flagged || w2[j] < 0 || std::fabs(w2[j]) <= zero_tolerance * scale;
    if (!flagged) return;
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(K, M);
  if (ges.info() != Eigen::Success) return;
  const Eigen::VectorXd& w2 = ges.eigenvalues();
  const double scale = w2.cwiseAbs().maxCoeff();
  const SourceLoc whole{d.model->file, 0, 0};
  std::vector<Eigen::Index> zero;
  for (Eigen::Index j = 0; j < w2.size(); ++j) {
    if (std::fabs(w2[j]) <= zero_tolerance * scale) {
      zero.push_back(j);
    } else if (w2[j] < 0) {
      out.push_back({whole, fmt::format("K is indefinite at the parameter values: a mode with w^2 = {:.6g} 1/s^2 grows without bound "
                                        "(statically unstable), largest coordinates {}",
                                        w2[j], largest_components(d.solved.coordinates, ges.eigenvectors().col(j)))});
    }
  }
  if (zero.empty()) return;
  Eigen::MatrixXd shapes(M.rows(), static_cast<Eigen::Index>(zero.size()));
  for (size_t k = 0; k < zero.size(); ++k) shapes.col(static_cast<Eigen::Index>(k)) = ges.eigenvectors().col(zero[k]);
  ZeroModeNames names = name_zero_modes(d, d.solved, d.symbols->parameter_values(), K, shapes);
  if (!names.known || names.unexplained == 0) return;
  std::string which;
  for (Eigen::Index k = 0; k < names.mechanisms.cols(); ++k)
    which += fmt::format("{}[{}]", k ? "; " : "", largest_components(d.solved.coordinates, names.mechanisms.col(k)));
  out.push_back({whole, fmt::format("mechanism: {} zero mode(s) that no element holds, beyond the {} rigid-body motion(s) the supports "
                                    "leave free and the {} stiffness-free coordinate(s): {}",
                                    names.unexplained, names.rigid.size(), names.stiffness_free.size(), which)});
}

// A force law whose tangent does not exist at the static equilibrium, named with the branch the
// linearization used; and the directions the equilibrium holds at their reference because
// nothing loads or holds them (neutral).
void equilibrium_notes(const Derivation& d, std::vector<SanityWarning>& out) {
  if (!d.nonlinear) return;
  const auto& els = d.nonlinear->elements;
  for (size_t k = 0; k < els.size() && k < d.nonlinear->tangents.size(); ++k)
    if (!d.nonlinear->tangents[k].undefined.empty())
      out.push_back({els[k].loc, fmt::format("spring '{}' at the static equilibrium: its tangent is undefined, {}", els[k].name,
                                             d.nonlinear->tangents[k].undefined)});
  if (!d.nonlinear->statics.neutral.empty())
    out.push_back({{d.model->file, 0, 0},
                   fmt::format("static equilibrium: {} held at the reference: neither gravity nor any element loads or holds {} (neutral)",
                               fmt::join(d.nonlinear->statics.neutral, ", "), d.nonlinear->statics.neutral.size() == 1 ? "it" : "them")});
}

}  // namespace

std::vector<SanityWarning> sanity_checks(const Derivation& d, double zero_tolerance) {
  std::vector<SanityWarning> out;
  negative_elements(d, out);
  modal_checks(d, zero_tolerance, out);
  equilibrium_notes(d, out);
  return out;
}

}  // namespace eomc

namespace eomc {

void report_sanity_warnings(const Derivation& d, std::ostream& err, double zero_tolerance) {
  if (d.multibody) return;  // the checks read the linear system
  for (const auto& w : sanity_checks(d, zero_tolerance)) err << w.diagnostic() << "\n";
}

}  // namespace eomc
