// eomc.view: view/view_html.hpp, the model's 3D view (modes or runs) as one self-contained HTML page.
#include "bindings.hpp"

#include <sstream>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "model/load_model.hpp"
#include "view/view_html.hpp"

namespace eomc::python {

namespace {

std::string view(const std::filesystem::path& path, const std::optional<std::filesystem::path>& scenario, bool modes,
                 const py::dict& set, bool skip_check) {
  ViewRequest req;
  req.model_path = path.string();
  if (scenario) req.scenario_path = scenario->string();
  req.modes = modes;
  req.skip_check = skip_check;
  req.overrides = overrides_for(req.model_path, set);
  std::ostringstream err;  // warnings: as the command prints them, to Python's stderr after
  std::string html;
  {
    py::gil_scoped_release free;
    html = render_view(req, err);
  }
  if (!err.str().empty()) py::module_::import("sys").attr("stderr").attr("write")(err.str());
  return html;
}

}  // namespace

void expose_view(py::module_& m) {
  m.def("view", &view, py::arg("model"), py::arg("scenario") = py::none(), py::arg("modes") = false, py::arg("set") = py::dict(),
        py::arg("skip_check") = false,
        "the model's interactive 3D view (its modes, or a scenario's runs) as one self-contained HTML page; "
        "in a notebook: IPython.display.HTML(eomc.view(...))");
}

}  // namespace eomc::python
