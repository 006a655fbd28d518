// The Python module eomc: derive, check, modes and simulate as functions returning NumPy arrays,
// one binding file per library header (python/<stage>/expose_<file>.cpp); model errors raise
// eomc.ModelError with file, line, column.
#include <fmt/format.h>
#include <ginac/version.h>

#include "bindings.hpp"

PYBIND11_MODULE(eomc, m) {
  namespace ep = eomc::python;
  m.doc() = "eomc, the equations-of-motion compiler: derive, check, modes and simulate a model file";
  m.attr("__version__") = EOMC_VERSION;
  m.attr("ginac_version") = fmt::format("{}.{}.{}", GINACLIB_MAJOR_VERSION, GINACLIB_MINOR_VERSION, GINACLIB_MICRO_VERSION);
  ep::expose_model_error(m);
  ep::expose_pipeline(m);
  ep::expose_check(m);
  ep::expose_modes(m);
  ep::expose_simulation(m);
  ep::expose_view(m);
}
