// What the binding files share: `set` dicts as exact overrides, numbers as their exact text, the
// derivation without the GIL, and one expose function per library header the extension eomc._eomc
// mirrors (python/<stage>/expose_<file>.cpp includes only <stage>/<file>.hpp and what it needs
// below). The package eomc (python/eomc/) wraps what they return in its result classes.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <ginac/ginac.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "derive/pipeline.hpp"
#include "model/model_ir.hpp"

namespace eomc {
struct SweepAxis;  // analysis/sweep.hpp
}

namespace eomc::python {

namespace py = pybind11;

using Overrides = std::map<std::string, GiNaC::numeric>;

// A number's exact decimal text (int, float, NumPy integer and floating scalars, decimal strings),
// as the command line would be given it; `what` ("set['ks']") names it in the TypeError otherwise.
std::string number_text(const py::handle& value, const std::string& what);

// `set` ({name: number}) as exact overrides: a float by its shortest decimal text (repr), as the
// command reads `--set NAME=VALUE`. A name that is not a plain parameter of the model: KeyError.
Overrides overrides_for(const Model& model, const py::dict& set);
Overrides overrides_for(const std::string& path, const py::dict& set);

// A vector of doubles as a 1-D NumPy array (a copy: the report it comes from goes away).
inline py::array_t<double> array_of(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// {name: (from, to, points)} as swept axes (eomc.sweep, and eomc.study's grid; expose_sweep.cpp).
std::vector<SweepAxis> sweep_axes(const py::dict& axes);

// The library's warnings (the lines of its `err` stream that say "warning:": --skip-check, a
// singular frequency, a sanity check) as Python UserWarnings; progress lines are dropped.
// Warnings turned into errors (-W error) raise.
void warn(const std::string& err_text);

// The derivation without the GIL (it touches no Python object), so other threads run meanwhile.
Derivation derive_without_gil(Model model, const Overrides& o);

void expose_model_error(py::module_& m);  // model/model_error.hpp: eomc.ModelError
void expose_pipeline(py::module_& m);     // derive/pipeline.hpp: eomc.derive
void expose_check(py::module_& m);        // check/check_derivation.hpp: eomc.check
void expose_modes(py::module_& m);        // analysis/modes.hpp: eomc.modes
void expose_simulation(py::module_& m);   // analysis/simulation.hpp: eomc.simulate
void expose_statics(py::module_& m);      // analysis/statics.hpp: eomc.statics
void expose_frequency_response(py::module_& m);  // analysis/frequency_response.hpp: eomc.frf
void expose_psd(py::module_& m);          // analysis/psd.hpp: eomc.psd
void expose_sweep(py::module_& m);        // analysis/sweep.hpp: eomc.sweep
void expose_study(py::module_& m);        // analysis/study.hpp: eomc.study
void expose_emit(py::module_& m);         // output/emit_cpp.hpp, emit_python.hpp: eomc.emit
void expose_view(py::module_& m);         // view/view_html.hpp: eomc.view

}  // namespace eomc::python
