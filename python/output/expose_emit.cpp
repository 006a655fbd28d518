// eomc.emit: output/emit_cpp.hpp (and emit_python.hpp, emit_force_laws.hpp), a model's solver
// files in memory, written into a directory only when asked (and then only those that changed).
#include "bindings.hpp"

#include <pybind11/stl/filesystem.h>

#include <optional>
#include <sstream>

#include <pybind11/stl.h>

#include "check/check_derivation.hpp"
#include "check/sanity_checks.hpp"
#include "model/model_error.hpp"
#include "output/emit_cpp.hpp"
#include "output/emit_force_laws.hpp"
#include "output/emit_python.hpp"

namespace eomc::python {

namespace {

py::dict emit(const std::filesystem::path& path, const std::optional<std::filesystem::path>& output_dir, bool python, bool skip_check) {
  const std::string model_path = path.string();
  std::vector<EmittedFile> files;
  int changed = -1;
  std::ostringstream err;
  {
    py::gil_scoped_release nogil;
    // As `eomc emit`: derived, checked unless skipped; the banner names the file as given.
    Derivation d = derive_model_file(model_path);
    report_sanity_warnings(d, err);
    if (skip_check)
      err << "eomc: warning: skip_check: the Lagrange and Newton-Euler routes were not compared; these equations are unverified\n";
    else
      require_identical_routes(d, 3);
    if (d.nonlinear) {
      if (python) throw unsupported({model_path, 0, 0}, "python=True for a model with gravity or force laws");
      files = emit_nonlinear_model(d, model_path, d.model->source_text);
    } else {
      files = emit_model(d, model_path, d.model->source_text);
      if (python) files.push_back(emit_python_module(d, model_path, d.model->source_text));
    }
    if (output_dir) changed = write_if_changed(output_dir->string(), files);
  }
  warn(err.str());
  py::dict texts;
  for (const EmittedFile& f : files) texts[py::str(f.name)] = f.text;
  py::dict out;
  out["files"] = texts;  // file name -> its text, in emission order
  out["directory"] = output_dir ? py::cast(output_dir->string()) : py::none();
  out["changed"] = changed < 0 ? py::none() : py::cast(changed);
  return out;
}

}  // namespace

void expose_emit(py::module_& m) {
  m.def("emit", &emit, py::arg("path"), py::arg("output_dir") = py::none(), py::arg("python") = false, py::arg("skip_check") = false,
        "the model's specialized C++ solver files (and with python=True its pybind11 module source): {'files': {name: text}, "
        "'directory', 'changed'}; written into output_dir, when given, as `eomc emit -o DIR` writes them");
}

}  // namespace eomc::python
