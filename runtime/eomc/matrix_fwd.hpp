// Eigen::MatrixXd declared, not defined: headers that only name the type (the generated-model
// interface, emitted solvers) need not parse Eigen, which is most of an emitted solver's compile
// time. Code that uses a matrix includes <Eigen/Core> (or Eigen/Dense) itself.
#pragma once

namespace Eigen {
// Eigen's own declaration (Eigen/src/Core/util/ForwardDeclarations.h) adds the default arguments.
template <typename Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
class Matrix;
// As Eigen defines it (column-major, dynamic): a program built with EIGEN_DEFAULT_TO_ROW_MAJOR
// fails to compile here instead of linking two different types.
typedef Matrix<double, -1, -1, 0, -1, -1> MatrixXd;
}  // namespace Eigen
