// What every emitted linear solver shares, compiled once into the runtime: its constant matrices
// set up from the tables in its source (derived parameters, M, C, K and the input matrices, the
// state space, the interaction forces). The emitted source then parses no Eigen and compiles in
// about a second.
#pragma once

#include "eomc/generated_model.hpp"
#include "eomc/instruction.hpp"

namespace eomc::rt {

// One setup program: matrix 0 is derived parameter `row` (in order); 1..8 are the entry
// (row, col) of M, C, K, B_y, B_ydot, B_F, E, H. Its code is [first, end) of the tables' code.
struct SetupEntry {
  int matrix, row, col, first, end;
};

// The constant data of an emitted solver's source; the programs read v = [plain parameters;
// derived parameters].
struct SetupTables {
  const Instruction* code;
  const SetupEntry* entries;
  int n_entries, max_depth;
  int n_parameters, n_derived;
  int n_matrices;             // 6, or 8 with the interaction system E z = H w
  const int (*shapes)[2];     // rows and columns of each matrix
  const int* dynamic;         // coordinates kept in the state, and those condensed statically
  int n_dynamic;
  const int* condensed;
  int n_condensed;
  const int (*g)[2];          // (row, column) of G behind each of rhs()'s coefficients; {-1, -1}: padding
  int n_g;
  const int (*z)[2];          // (row, column) of the interaction-force matrix behind each output coefficient
  int n_z;
};

class EmittedLinearModel : public GeneratedModel {
 public:
  EmittedLinearModel();
  EmittedLinearModel(const EmittedLinearModel& other);
  EmittedLinearModel& operator=(const EmittedLinearModel& other);
  ~EmittedLinearModel() override;

  const Eigen::MatrixXd& A() const override;
  const Eigen::MatrixXd& B() const override;

 protected:
  // Runs the tables at the plain parameters `p` (n_parameters of them): the state matrices, G's
  // coefficients into g (n_g) and the output matrix's into z (n_z).
  void set_up(const SetupTables& t, const double* p, double* g, double* z);

 private:
  struct Matrices;
  Matrices* matrices_;  // owned (a pointer, so that this header needs no Eigen)
};

}  // namespace eomc::rt
