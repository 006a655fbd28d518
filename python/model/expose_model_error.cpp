// eomc's exceptions: model/model_error.hpp's ModelError mapped by what went wrong, so that Python
// code catches what it expects: eomc.Error above them all; eomc.ModelError for a model or scenario
// at fault (file, line, column); eomc.SimulationError for a run that failed (a blow-up, a
// tolerance not met, a non-finite result), with the time when the message gives one;
// eomc.UsageError, also a ValueError, for a bad argument (step=-1); eomc.FileNotFoundError, also
// the built-in FileNotFoundError, for a model, scenario or road file that does not exist.
#include "bindings.hpp"

#include <cerrno>
#include <filesystem>
#include <cstdlib>
#include <regex>

#include <fmt/format.h>

#include "model/model_error.hpp"

namespace eomc::python {

namespace {

// Each class is kept alive for the life of the process (never released at interpreter exit).
PyObject* new_class(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  PyObject* type = PyErr_NewExceptionWithDoc(fmt::format("eomc.{}", name).c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::handle(type);
  return type;
}

}  // namespace

void expose_model_error(py::module_& m) {
  static PyObject* error = new_class(m, "Error", py::make_tuple(py::handle(PyExc_Exception)), "Every error eomc raises.");
  static PyObject* model_error = new_class(m, "ModelError", py::make_tuple(py::handle(error)),
                                           "A model or scenario file at fault: str() is the one-line diagnostic "
                                           "'file:line:column: error: message'; file, line, column, message and exit_code "
                                           "(the command's) are attributes.");
  static PyObject* simulation_error = new_class(m, "SimulationError", py::make_tuple(py::handle(error)),
                                                "A run that failed (an explicit method's step beyond its stability limit, a "
                                                "tolerance not met, a non-finite result): file, line, column (the case), "
                                                "message, exit_code and time (s, None when the message names none).");
  static PyObject* usage_error = new_class(m, "UsageError", py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)),
                                           "A bad argument (an option of the command line): message and exit_code; also a ValueError.");
  static PyObject* not_found = new_class(m, "FileNotFoundError", py::make_tuple(py::handle(error), py::handle(PyExc_FileNotFoundError)),
                                         "A model, scenario or road file that does not exist; also the built-in FileNotFoundError.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      const std::string& file = e.where().file;
      std::error_code ec;
      py::object exc;
      PyObject* type = model_error;
      if (e.exit_code() == exit_io_error && !file.empty() && !std::filesystem::exists(file, ec)) {
        type = not_found;
        exc = py::handle(type)(ENOENT, std::string(e.what()), file);
      } else {
        type = e.exit_code() == exit_usage ? usage_error : e.exit_code() == exit_run_failed ? simulation_error : model_error;
        exc = py::handle(type)(e.diagnostic());
      }
      exc.attr("file") = file;
      exc.attr("line") = e.where().line;
      exc.attr("column") = e.where().column;
      exc.attr("message") = std::string(e.what());
      exc.attr("exit_code") = e.exit_code();
      if (type == simulation_error) {
        std::smatch t;
        const std::string message = e.what();
        exc.attr("time") = std::regex_search(message, t, std::regex(R"(t = ([-+0-9.eE]+))")) ? py::cast(std::strtod(t[1].str().c_str(), nullptr)) : py::none();
      }
      PyErr_SetObject(type, exc.ptr());
    }
  });
}

}  // namespace eomc::python
