// The page of eomc view: one self-contained HTML file (three.js, the viewer and the scene inlined).
#pragma once

#include <ostream>
#include <string>

#include "view/view_scene.hpp"

namespace eomc {

// The scene as JSON (the viewer's input): numbers rounded to 7 significant digits.
std::string scene_json(const Scene& scene);
// The whole page: opens and runs with no network (three.js r<version> and its MIT licence inside).
std::string view_html(const Scene& scene);
// build_scene then view_html: what `eomc view` writes and `eomc.view` returns.
std::string render_view(const ViewRequest& req, std::ostream& err);

// The three.js version inlined (third_party/npm/package.json).
std::string three_version();

}  // namespace eomc
