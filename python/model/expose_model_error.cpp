// eomc.ModelError: model/model_error.hpp as a Python exception with its place and exit code.
#include "bindings.hpp"

#include "model/model_error.hpp"

namespace eomc::python {

void expose_model_error(py::module_& m) {
  // eomc.ModelError(Exception): str() is the one-line diagnostic; file, line, column, message
  // and exit_code (the command's) are attributes.
  // The class is kept alive for the life of the process (never released at interpreter exit).
  static PyObject* model_error = py::exception<ModelError>(m, "ModelError", PyExc_Exception).inc_ref().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      py::object exc = py::handle(model_error)(e.diagnostic());
      exc.attr("file") = e.where().file;
      exc.attr("line") = e.where().line;
      exc.attr("column") = e.where().column;
      exc.attr("message") = std::string(e.what());
      exc.attr("exit_code") = e.exit_code();
      PyErr_SetObject(model_error, exc.ptr());
    }
  });
}

}  // namespace eomc::python
