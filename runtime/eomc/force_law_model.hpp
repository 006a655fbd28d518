// A small-motion model with nonlinear springs, as an rt::NonlinearModel. Its linear part is the
// derivation's system with the weight and every nonlinear spring's tension T as load columns
// after the load inputs (an rt::GeneratedModel: interpreted here, emitted alike); the force laws
// close it: T_k = law_k(e_k, e_k'), e_k = g_k q + h_k y.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "eomc/force_law.hpp"
#include "eomc/model_program.hpp"
#include "eomc/nonlinear_model.hpp"

namespace eomc::rt {

// A nonlinear spring as programs of the model's variables (plain, then derived parameters).
struct LawProgram {
  std::string name;
  ForceLaw::Kind kind = ForceLaw::Kind::linear;
  bool compression_side = true, tension_side = true;
  ExpressionProgram k, c, clearance, bound, rebound;
  std::vector<ExpressionProgram> coefficients;
  ExpressionProgram force, d_de, d_dedot;  // expression laws: of the variables, then e, e_dot
  int switched_by = -1;
};

// Built by the generator (output/model_program.hpp) from a checked derivation, and emitted as
// tables beside an emitted solver of the linear part.
struct NonlinearProgram {
  // The linear part as a program (inputs [y; y'; F; gravity (if any); T_1 ... T_m]); an emitted
  // solver uses only its parameters, defaults, derived and dynamic (its own code is the rest).
  ModelProgram linear;
  int n_inputs = 0;     // of the linear part's inputs, the model's own [y; y'; F]
  bool gravity = false;
  std::vector<LawProgram> laws;
  MatrixProgram G, H;   // elongations: m x (all coordinates), m x (road inputs)
};

class ForceLawModel : public NonlinearModel {
 public:
  // The interpreted model: the program's linear part evaluated by rt::InterpretedModel, with the
  // plain parameters given (NonlinearProgram::linear.parameters order; empty: defaults).
  explicit ForceLawModel(std::shared_ptr<const NonlinearProgram> program, std::vector<double> values = {});
  // An emitted solver of the linear part closed by the program's laws (parameters: defaults).
  ForceLawModel(std::shared_ptr<GeneratedModel> linear, std::shared_ptr<const NonlinearProgram> program);

  const char* model_name() const override { return program_->linear.name.c_str(); }
  int n_states() const override { return 2 * n_; }
  int n_inputs() const override { return program_->n_inputs; }
  int n_outputs() const override { return linear_->n_outputs() + static_cast<int>(laws_.size()); }
  const char* state_name(int i) const override { return state_names_[static_cast<size_t>(i)].c_str(); }
  const char* input_name(int i) const override { return linear_->input_name(i); }
  const char* output_name(int i) const override { return output_names_[static_cast<size_t>(i)].c_str(); }
  int rhs(double t, const double* x, const double* u, double* dx) const override;
  int jacobian(double t, const double* x, const double* u, double* J) const override;
  void outputs(double t, const double* x, const double* u, double* out) const override;
  int n_events() const override { return static_cast<int>(event_names_.size()); }
  const char* event_name(int k) const override { return event_names_[static_cast<size_t>(k)].c_str(); }
  void events(double t, const double* x, const double* u, double* g) const override;

  void set_parameters(const std::vector<double>& values);
  bool set_parameter(std::string_view name, double value);
  const GeneratedModel& linear_part() const { return *linear_; }
  const std::vector<ForceLaw>& laws() const { return laws_; }
  // Element k's elongation and rate at (x, u), and its tension with the switches applied.
  void elongations(const double* x, const double* u, Eigen::VectorXd& e, Eigen::VectorXd& edot) const;
  std::vector<LawValue> tensions(const double* x, const double* u) const;

 private:
  void full_inputs(const double* x, const double* u, Eigen::VectorXd& uf, std::vector<LawValue>* values) const;

  std::shared_ptr<const NonlinearProgram> program_;
  void update_laws();
  void name_everything();

  std::shared_ptr<GeneratedModel> linear_;
  std::vector<double> values_;  // plain parameters
  int n_ = 0, ny_ = 0;
  std::vector<ForceLaw> laws_;
  Eigen::MatrixXd G_, H_;  // over the dynamic coordinates and the road inputs
  mutable std::vector<double> variables_;  // the model's variables and e, e_dot (expression laws)
  std::vector<std::string> state_names_, output_names_, event_names_;
};

// The static equilibrium of a nonlinear model at inputs u (held constant): x with x' = 0, by
// Newton's method on the exact Jacobian from x0. Returns false (with `why`) when it fails.
bool static_state(const NonlinearModel& model, const double* u, Eigen::VectorXd& x, std::string& why);

}  // namespace eomc::rt
