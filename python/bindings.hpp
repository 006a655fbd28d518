// What the binding files share: `set` dicts as exact overrides, the derivation without the GIL,
// and one expose function per library header the module mirrors (python/<stage>/expose_<file>.cpp
// includes only <stage>/<file>.hpp and what it needs below).
#pragma once

#include <map>
#include <string>

#include <Eigen/Dense>
#include <ginac/ginac.h>
#include <pybind11/pybind11.h>

#include "derive/pipeline.hpp"
#include "model/model_ir.hpp"

namespace eomc::python {

namespace py = pybind11;

using Overrides = std::map<std::string, GiNaC::numeric>;

// `set` ({name: number}) as exact overrides: a float by its shortest decimal text (repr), as the
// command reads `--set NAME=VALUE`. A name that is not a plain parameter of the model: KeyError.
Overrides overrides_for(const Model& model, const py::dict& set);
Overrides overrides_for(const std::string& path, const py::dict& set);

// The derivation without the GIL (it touches no Python object), so other threads run meanwhile.
Derivation derive_without_gil(Model model, const Overrides& o);

void expose_model_error(py::module_& m);  // model/model_error.hpp: eomc.ModelError
void expose_pipeline(py::module_& m);     // derive/pipeline.hpp: eomc.derive
void expose_check(py::module_& m);        // check/check_derivation.hpp: eomc.check
void expose_modes(py::module_& m);        // analysis/modes.hpp: eomc.modes
void expose_simulation(py::module_& m);   // analysis/simulation.hpp: eomc.simulate
void expose_view(py::module_& m);         // view/view_html.hpp: eomc.view

}  // namespace eomc::python
