// The interface every emitted model implements: the runtime's view of generated code.
#pragma once

#include <string_view>

#include "eomc/matrix_fwd.hpp"  // A() and B(): include <Eigen/Core> to use them

namespace eomc::rt {

// x = [q; q'] (2n states), u = [y; y'; F] (inputs), outputs = interaction forces and moments.
class GeneratedModel {
 public:
  virtual ~GeneratedModel() = default;
  virtual const char* model_name() const = 0;
  virtual int n_coordinates() const = 0;
  virtual int n_inputs() const = 0;
  virtual int n_outputs() const = 0;
  virtual const char* coordinate_name(int i) const = 0;
  virtual const char* input_name(int i) const = 0;
  virtual const char* output_name(int i) const = 0;
  // x' = f(t, x, u); returns 0 (the CVODE convention: > 0 recoverable, < 0 stop).
  virtual int rhs(double t, const double* x, const double* u, double* dx) const = 0;
  // The interaction forces and moments of the Newton-Euler route at (x, u).
  virtual void outputs(const double* x, const double* u, double* out) const = 0;
  // Constant state matrices: x' = A x + B u.
  virtual const Eigen::MatrixXd& A() const = 0;
  virtual const Eigen::MatrixXd& B() const = 0;
  // Sets a plain parameter by name and recomputes the constant matrices; false if unknown.
  virtual bool set_parameter(std::string_view name, double value) = 0;
};

}  // namespace eomc::rt
