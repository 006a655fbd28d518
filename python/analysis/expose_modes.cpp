// eomc.modes: analysis/modes.hpp, the modal analysis as NumPy arrays.
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "analysis/modes.hpp"
#include "model/load_model.hpp"

namespace eomc::python {

namespace {

py::dict modes(const std::filesystem::path& path, const py::dict& set, double zero_tolerance) {
  Model model = load_model(path.string());
  Overrides o = overrides_for(model, set);
  Derivation d = derive_without_gil(std::move(model), o);
  ModesReport m = analyse_modes(d, zero_tolerance);
  const auto& u = m.modes.undamped;
  const Eigen::Index n = static_cast<Eigen::Index>(m.coordinates.size()), k = static_cast<Eigen::Index>(u.size());
  Eigen::VectorXd freq(k), omega2(k);
  Eigen::MatrixXd shapes(n, k);
  std::vector<bool> zero;
  for (Eigen::Index j = 0; j < k; ++j) {
    freq[j] = u[static_cast<size_t>(j)].frequency_hz;
    omega2[j] = u[static_cast<size_t>(j)].eigenvalue;
    shapes.col(j) = u[static_cast<size_t>(j)].shape;
    zero.push_back(u[static_cast<size_t>(j)].zero_mode);
  }
  const auto& dm = m.modes.damped;
  Eigen::VectorXd natural(static_cast<Eigen::Index>(dm.size())), damped(natural.size()), zeta(natural.size());
  Eigen::VectorXcd lambda(natural.size());
  for (size_t j = 0; j < dm.size(); ++j) {
    natural[static_cast<Eigen::Index>(j)] = dm[j].natural_hz;
    damped[static_cast<Eigen::Index>(j)] = dm[j].damped_hz;
    zeta[static_cast<Eigen::Index>(j)] = dm[j].damping_ratio;
    lambda[static_cast<Eigen::Index>(j)] = dm[j].eigenvalue;
  }
  py::dict r;
  r["coordinates"] = m.coordinates;
  r["frequencies_hz"] = freq;
  r["omega_squared"] = omega2;
  r["shapes"] = shapes;  // mass-normalized, one column per mode, ascending frequency
  r["zero_mode"] = zero;
  r["zero_modes"] = m.modes.zero_modes;
  r["zero_mode_names"] = m.zero_names.rigid;
  r["stiffness_free"] = m.zero_names.stiffness_free;
  r["damped_eigenvalues"] = lambda;
  r["natural_hz"] = natural;
  r["damped_hz"] = damped;
  r["damping_ratios"] = zeta;
  r["energy_bodies"] = m.bodies;
  r["energy_shares"] = m.energy;  // per undamped mode, per body
  r["residual"] = m.modes.residual;
  return r;
}

}  // namespace

void expose_modes(py::module_& m) {
  m.def("modes", &modes, py::arg("path"), py::arg("set") = py::dict(), py::arg("zero_tolerance") = 1e-10,
        "natural frequencies, mass-normalized shapes, zero modes, damped eigenvalues and damping ratios");
}

}  // namespace eomc::python
