// The linear part closed by the force laws; the Jacobian is exact, branch by branch.
#include "eomc/force_law_model.hpp"

#include <cmath>

#include <fmt/format.h>

namespace eomc::rt {

ForceLawModel::ForceLawModel(std::shared_ptr<const NonlinearProgram> program, std::vector<double> values)
    : program_(std::move(program)), values_(std::move(values)) {
  if (values_.empty()) values_ = program_->linear.defaults;
  linear_ = std::make_shared<InterpretedModel>(std::shared_ptr<const ModelProgram>(program_, &program_->linear), values_);
  name_everything();
  update_laws();
}

ForceLawModel::ForceLawModel(std::shared_ptr<GeneratedModel> linear, std::shared_ptr<const NonlinearProgram> program)
    : program_(std::move(program)), linear_(std::move(linear)), values_(program_->linear.defaults) {
  name_everything();
  update_laws();
}

void ForceLawModel::name_everything() {
  n_ = linear_->n_coordinates();
  ny_ = program_->H.cols;
  for (int i = 0; i < n_; ++i) state_names_.push_back(linear_->coordinate_name(i));
  for (int i = 0; i < n_; ++i) state_names_.push_back(std::string(linear_->coordinate_name(i)) + "_dot");
  for (int i = 0; i < linear_->n_outputs(); ++i) output_names_.push_back(linear_->output_name(i));
  for (const LawProgram& l : program_->laws) {
    output_names_.push_back(l.name + ".tension");
    ForceLaw law;
    law.kind = l.kind;
    law.compression_side = l.compression_side;
    law.tension_side = l.tension_side;
    for (const char* what : law_switching_names(law)) event_names_.push_back(l.name + " " + what);
  }
}

void ForceLawModel::set_parameters(const std::vector<double>& values) {
  const auto& names = program_->linear.parameters;
  for (size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (values[i] != values_[i]) linear_->set_parameter(names[i], values[i]);
  values_ = values;
  update_laws();
}

bool ForceLawModel::set_parameter(std::string_view name, double value) {
  const auto& names = program_->linear.parameters;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) {
      values_[i] = value;
      linear_->set_parameter(name, value);
      update_laws();
      return true;
    }
  return false;
}

void ForceLawModel::update_laws() {
  const NonlinearProgram& p = *program_;
  std::vector<double> vars = values_;
  for (const auto& d : p.linear.derived) vars.push_back(d.evaluate(0.0, vars.data()));
  laws_.clear();
  for (const LawProgram& l : p.laws) {
    ForceLaw law;
    law.kind = l.kind;
    law.compression_side = l.compression_side;
    law.tension_side = l.tension_side;
    auto value = [&](const ExpressionProgram& e) { return e.code.empty() ? 0.0 : e.evaluate(0.0, vars.data()); };
    law.k = value(l.k);
    law.c = value(l.c);
    law.clearance = value(l.clearance);
    law.bound = value(l.bound);
    law.rebound = value(l.rebound);
    for (const auto& a : l.coefficients) law.coefficients.push_back(value(a));
    law.force = l.force;
    law.d_de = l.d_de;
    law.d_dedot = l.d_dedot;
    law.switched_by = l.switched_by;
    laws_.push_back(std::move(law));
  }
  const Eigen::MatrixXd G_all = p.G.evaluate(vars);
  G_.resize(G_all.rows(), n_);
  for (int j = 0; j < n_; ++j) G_.col(j) = G_all.col(p.linear.dynamic[static_cast<size_t>(j)]);
  H_ = p.H.evaluate(vars);
  variables_ = vars;
  variables_.resize(vars.size() + 2);
}

void ForceLawModel::elongations(const double* x, const double* u, Eigen::VectorXd& e, Eigen::VectorXd& edot) const {
  Eigen::Map<const Eigen::VectorXd> q(x, n_), v(x + n_, n_), y(u, ny_), ydot(u + ny_, ny_);
  e = G_ * q + H_ * y;
  edot = G_ * v + H_ * ydot;
}

std::vector<LawValue> ForceLawModel::tensions(const double* x, const double* u) const {
  Eigen::VectorXd e, edot;
  elongations(x, u, e, edot);
  std::vector<LawValue> out(laws_.size());
  for (size_t k = 0; k < laws_.size(); ++k) out[k] = evaluate_law(laws_[k], e(static_cast<Eigen::Index>(k)), edot(static_cast<Eigen::Index>(k)), variables_);
  // A switched spring carries nothing while its contact is lifted.
  for (size_t k = 0; k < laws_.size(); ++k)
    if (laws_[k].switched_by >= 0 && !in_contact(e(laws_[k].switched_by))) out[k] = LawValue{};
  return out;
}

void ForceLawModel::full_inputs(const double* x, const double* u, Eigen::VectorXd& uf, std::vector<LawValue>* values) const {
  const int ni = program_->n_inputs;
  uf.resize(linear_->n_inputs());
  for (int i = 0; i < ni; ++i) uf(i) = u[i];
  int col = ni;
  if (program_->gravity) uf(col++) = 1.0;
  std::vector<LawValue> T = tensions(x, u);
  for (size_t k = 0; k < T.size(); ++k) uf(col + static_cast<int>(k)) = T[k].T;
  if (values) *values = std::move(T);
}

int ForceLawModel::rhs(double t, const double* x, const double* u, double* dx) const {
  Eigen::VectorXd uf;
  full_inputs(x, u, uf, nullptr);
  return linear_->rhs(t, x, uf.data(), dx);
}

int ForceLawModel::jacobian(double, const double* x, const double* u, double* J) const {
  Eigen::VectorXd uf;
  std::vector<LawValue> T;
  full_inputs(x, u, uf, &T);
  const int ns = 2 * n_;
  Eigen::Map<Eigen::MatrixXd> jac(J, ns, ns);
  jac = linear_->A();
  const int first = program_->n_inputs + (program_->gravity ? 1 : 0);
  for (size_t k = 0; k < T.size(); ++k) {
    // dT/dx = dT/de [g, 0] + dT/de' [0, g]
    Eigen::VectorXd b = linear_->B().col(first + static_cast<int>(k));
    jac.leftCols(n_) += b * (T[k].dT_de * G_.row(static_cast<Eigen::Index>(k)));
    jac.rightCols(n_) += b * (T[k].dT_dedot * G_.row(static_cast<Eigen::Index>(k)));
  }
  return jac.allFinite() ? 0 : -1;
}

void ForceLawModel::outputs(double, const double* x, const double* u, double* out) const {
  Eigen::VectorXd uf;
  std::vector<LawValue> T;
  full_inputs(x, u, uf, &T);
  linear_->outputs(x, uf.data(), out);
  for (size_t k = 0; k < T.size(); ++k) out[linear_->n_outputs() + static_cast<int>(k)] = T[k].T;
}

void ForceLawModel::events(double, const double* x, const double* u, double* g) const {
  Eigen::VectorXd e, edot;
  elongations(x, u, e, edot);
  size_t i = 0;
  for (size_t k = 0; k < laws_.size(); ++k)
    i += static_cast<size_t>(law_switching_functions(laws_[k], e(static_cast<Eigen::Index>(k)), edot(static_cast<Eigen::Index>(k)), g + i));
}

bool static_state(const NonlinearModel& model, const double* u, Eigen::VectorXd& x, std::string& why) {
  const int ns = model.n_states();
  Eigen::VectorXd f(ns);
  Eigen::MatrixXd J(ns, ns);
  for (int it = 0; it < 60; ++it) {
    if (model.rhs(0, x.data(), u, f.data()) != 0 || model.jacobian(0, x.data(), u, J.data()) != 0) {
      why = "the right-hand side failed at a trial state";
      return false;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
    Eigen::VectorXd dx;
    if (lu.isInvertible()) {
      dx = lu.solve(-f);
    } else {
      // Directions nothing holds (a coordinate without a spring): the least-norm step keeps them
      // where they are, an equilibrium only when nothing loads them.
      const Eigen::MatrixXd left_kernel = J.transpose().fullPivLu().kernel();  // f must be orthogonal to it
      if ((left_kernel.transpose() * f).lpNorm<Eigen::Infinity>() > 1e-9 * std::max(1.0, f.lpNorm<Eigen::Infinity>())) {
        why = "the Jacobian is singular at a trial state and the forces load its free direction (a free body, or every contact lifted)";
        return false;
      }
      dx = J.completeOrthogonalDecomposition().solve(-f);
    }
    x += dx;
    if (dx.lpNorm<Eigen::Infinity>() <= 1e-13 * std::max(1.0, x.lpNorm<Eigen::Infinity>())) {
      model.rhs(0, x.data(), u, f.data());
      return true;
    }
  }
  why = fmt::format("Newton's method did not converge in 60 iterations (residual {:.3g})", f.lpNorm<Eigen::Infinity>());
  return false;
}

}  // namespace eomc::rt
