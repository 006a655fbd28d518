// The extension eomc._eomc: derive, check, modes, simulate, statics, frf, psd, sweep, study and
// emit as functions returning dicts of NumPy arrays, one binding file per library header
// (python/<stage>/expose_<file>.cpp); library errors raise the eomc.Error classes. The package
// eomc (python/eomc/__init__.py) gives them signatures, docstrings and result classes.
#include <fmt/format.h>
#include <ginac/version.h>

#include "bindings.hpp"

PYBIND11_MODULE(_eomc, m) {
  namespace ep = eomc::python;
  m.doc() = "eomc's extension: the analysis library's functions; use the package eomc, which wraps their results";
  m.attr("__version__") = EOMC_VERSION;
  m.attr("ginac_version") = fmt::format("{}.{}.{}", GINACLIB_MAJOR_VERSION, GINACLIB_MINOR_VERSION, GINACLIB_MICRO_VERSION);
  ep::expose_model_error(m);
  ep::expose_pipeline(m);
  ep::expose_check(m);
  ep::expose_modes(m);
  ep::expose_simulation(m);
  ep::expose_statics(m);
  ep::expose_frequency_response(m);
  ep::expose_psd(m);
  ep::expose_sweep(m);
  ep::expose_study(m);
  ep::expose_emit(m);
  ep::expose_view(m);
}
