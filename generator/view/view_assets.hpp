// The files eomc view inlines, carried in the binary (generated at build time by
// cmake/embed_files.cmake from third_party/npm/node_modules/three and view/viewer.js).
#pragma once

#include <string_view>

namespace eomc::detail {

extern const std::string_view three_module_js;    // three/build/three.module.min.js
extern const std::string_view orbit_controls_js;  // three/examples/jsm/controls/OrbitControls.js
extern const std::string_view three_license;      // three/LICENSE
extern const std::string_view three_version_text; // the version of three, as npm installed it
extern const std::string_view viewer_js;          // view/viewer.js

}  // namespace eomc::detail
