// The setup of an emitted linear solver from its tables: programs, state space, interaction forces.
#include "eomc/emitted_linear_model.hpp"

#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "eomc/expression_program.hpp"
#include "eomc/state_space.hpp"

namespace eomc::rt {

static_assert(std::is_same_v<Eigen::MatrixXd, Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>>,
              "eomc/matrix_fwd.hpp declares Eigen::MatrixXd as Eigen defines it");

struct EmittedLinearModel::Matrices {
  Eigen::MatrixXd A, B;
};

EmittedLinearModel::EmittedLinearModel() : matrices_(new Matrices) {}
EmittedLinearModel::EmittedLinearModel(const EmittedLinearModel& other) : GeneratedModel(other), matrices_(new Matrices(*other.matrices_)) {}
EmittedLinearModel& EmittedLinearModel::operator=(const EmittedLinearModel& other) {
  if (this != &other) *matrices_ = *other.matrices_;
  return *this;
}
EmittedLinearModel::~EmittedLinearModel() { delete matrices_; }

const Eigen::MatrixXd& EmittedLinearModel::A() const { return matrices_->A; }
const Eigen::MatrixXd& EmittedLinearModel::B() const { return matrices_->B; }

void EmittedLinearModel::set_up(const SetupTables& t, const double* p, double* g, double* z) {
  std::vector<double> v(p, p + t.n_parameters);
  v.resize(static_cast<size_t>(t.n_parameters + t.n_derived));
  auto run = [&](const SetupEntry& e) { return evaluate_instructions(t.code + e.first, t.code + e.end, 0.0, v.data(), t.max_depth); };
  for (int k = 0; k < t.n_entries; ++k)
    if (t.entries[k].matrix == 0) v[static_cast<size_t>(t.n_parameters + t.entries[k].row)] = run(t.entries[k]);  // in order
  std::vector<Eigen::MatrixXd> mats;
  for (int k = 0; k < t.n_matrices; ++k) mats.push_back(Eigen::MatrixXd::Zero(t.shapes[k][0], t.shapes[k][1]));
  for (int k = 0; k < t.n_entries; ++k) {
    const SetupEntry& e = t.entries[k];
    if (e.matrix > 0 && e.matrix <= t.n_matrices) mats[static_cast<size_t>(e.matrix - 1)](e.row, e.col) = run(e);
  }
  const StateSpace s = state_space(mats[0], mats[1], mats[2], mats[3], mats[4], mats[5], std::vector<int>(t.dynamic, t.dynamic + t.n_dynamic),
                                   std::vector<int>(t.condensed, t.condensed + t.n_condensed));
  matrices_->A = s.A;
  matrices_->B = s.B;
  for (int k = 0; k < t.n_g; ++k) g[k] = t.g[k][0] >= 0 ? s.G(t.g[k][0], t.g[k][1]) : 0.0;  // padding stays zero
  if (t.n_matrices == 8 && t.n_z > 0) {
    // Interaction forces: E z = H w (thesis eqs 97-98), solved once per parameter change.
    const Eigen::MatrixXd Z = solve_interaction_system(mats[6], mats[7]);
    for (int k = 0; k < t.n_z; ++k) z[k] = Z(t.z[k][0], t.z[k][1]);
  }
}

}  // namespace eomc::rt
