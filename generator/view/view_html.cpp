// The eomc view page: the scene as JSON and the HTML that inlines three.js, OrbitControls and the viewer.
#include "view/view_html.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "view/view_assets.hpp"

namespace eomc {

namespace {

using nlohmann::json;

// 7 significant digits: what a drawing needs, and a third of the bytes of a full double.
double rounded(double x) {
  if (!std::isfinite(x) || x == 0) return 0.0;  // JSON has no NaN; the scene's numbers are finite
  return std::stod(fmt::format("{:.7g}", x));
}
json vec(const Eigen::Vector3d& v) { return json::array({rounded(v[0]), rounded(v[1]), rounded(v[2])}); }
json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(rounded(x));
  return a;
}

json case_json(const SceneCase& c) {
  json j;
  j["name"] = c.name;
  j["coordinates"] = c.coordinates;
  j["coordinate_units"] = c.coordinate_units;
  j["scale"] = rounded(c.scale);
  j["up"] = vec(c.up);
  j["bodies"] = json::array();
  for (const SceneBody& b : c.bodies) {
    json jb{{"name", b.name}, {"description", b.description}, {"mass", rounded(b.mass)}, {"G", vec(b.G)},
            {"positioned", b.positioned}, {"shape", b.shape}, {"half_size", vec(b.half_size)}};
    jb["points"] = json::array();
    for (const auto& [name, r] : b.points) jb["points"].push_back({{"name", name}, {"r", vec(r)}});
    // Sparse: the coordinates that move this body.
    jb["motion"] = json::array();
    for (Eigen::Index q = 0; q < b.T.cols(); ++q)
      if (b.T.col(q).norm() != 0 || b.R.col(q).norm() != 0)
        jb["motion"].push_back({{"q", q}, {"t", vec(b.T.col(q))}, {"r", vec(b.R.col(q))}});
    j["bodies"].push_back(std::move(jb));
  }
  j["elements"] = json::array();
  for (const SceneElement& e : c.elements) {
    json ends = json::array();
    for (const SceneEnd& end : e.ends) ends.push_back({{"body", end.body}, {"r", vec(end.r)}, {"input", end.input}});
    j["elements"].push_back({{"name", e.name}, {"kind", e.kind}, {"axis", e.axis}, {"sign", e.sign}, {"ends", ends}});
  }
  if (c.has_modes) {
    j["modes"] = json::array();
    for (const SceneMode& m : c.modes) {
      json dom = json::array();
      for (const auto& [name, v] : m.dominant) dom.push_back(json::array({name, rounded(v)}));
      j["modes"].push_back({{"frequency_hz", rounded(m.frequency_hz)}, {"zero_mode", m.zero_mode},
                            {"shape", numbers(std::vector<double>(m.shape.data(), m.shape.data() + m.shape.size()))}, {"dominant", dom}});
    }
    j["damped"] = json::array();
    for (const SceneDampedMode& m : c.damped)
      j["damped"].push_back({{"re", rounded(m.re)}, {"im", rounded(m.im)}, {"natural_hz", rounded(m.natural_hz)},
                             {"damped_hz", rounded(m.damped_hz)}, {"damping_ratio", rounded(m.damping_ratio)}, {"zero_mode", m.zero_mode}});
  }
  if (c.has_run) {
    const SceneRun& r = c.run;
    json run{{"method", r.method}, {"t", numbers(r.t)}, {"columns", r.columns}, {"plot", r.plot}};
    run["q"] = json::array();
    for (Eigen::Index f = 0; f < r.q.rows(); ++f) {
      json row = json::array();
      for (Eigen::Index k = 0; k < r.q.cols(); ++k) row.push_back(rounded(r.q(f, k)));
      run["q"].push_back(std::move(row));
    }
    run["rows"] = json::array();
    for (const auto& row : r.rows) run["rows"].push_back(numbers(row));
    run["inputs"] = json::object();
    for (const auto& [name, v] : r.inputs) run["inputs"][name] = numbers(v);
    run["events"] = json::array();
    for (const auto& [t, name] : r.events) run["events"].push_back({{"t", rounded(t)}, {"name", name}});
    run["loss"] = json::array();
    for (const auto& l : r.loss) run["loss"].push_back({{"contact", l.contact}, {"from", rounded(l.from)}, {"to", rounded(l.to)}});
    j["run"] = std::move(run);
  }
  return j;
}

// Text inside <script>: nothing that closes the element or opens an HTML comment. In JavaScript
// source and JSON, "<\/" means "</" in every place these sequences can occur (strings, regexes).
std::string script_text(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && (s[i + 1] == '/' || s[i + 1] == '!')) {
      out += "<\\";
      continue;
    }
    out += s[i];
  }
  return out;
}

// JSON inside <script>: '<' occurs only in its strings, where \u003c is the same character.
std::string json_script_text(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    if (ch == '<') out += "\\u003c";
    else out += ch;
  }
  return out;
}

std::string html_text(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else out += ch;
  }
  return out;
}

constexpr const char* style = R"css(
.eomc-view { position: relative; display: grid; grid-template-columns: 330px 1fr; grid-template-rows: 1fr auto;
  width: 100%; height: 100vh; min-height: 480px; font: 13px/1.35 system-ui, sans-serif; color: #222; background: #fff; overflow: hidden; }
.eomc-side { grid-row: 1 / span 2; overflow-y: auto; padding: 8px 10px; border-right: 1px solid #ddd; }
.eomc-side h1 { font-size: 16px; margin: 2px 0; } .eomc-side h2 { font-size: 13px; margin: 10px 0 4px; }
.eomc-title, .eomc-info { margin: 2px 0 6px; color: #555; }
.eomc-stage { position: relative; min-height: 0; overflow: hidden; } .eomc-stage canvas { display: block; }
.eomc-plot { display: none; height: 190px; border-top: 1px solid #ddd; } .eomc-plot canvas { display: block; }
.eomc-controls button { margin: 2px 4px 2px 0; } .eomc-slider { display: block; margin: 4px 0; } .eomc-slider input { width: 150px; vertical-align: middle; }
.eomc-modes, .eomc-damped { border-collapse: collapse; width: 100%; } .eomc-modes td, .eomc-modes th, .eomc-damped td, .eomc-damped th { padding: 1px 4px; text-align: left; }
.eomc-modes tr[data-mode] { cursor: pointer; } .eomc-modes tr[data-mode]:hover { background: #eef3fb; } .eomc-selected { background: #d7e5fa !important; }
.eomc-events li { cursor: pointer; } .eomc-phase { color: #444; margin: 4px 0; }
.eomc-tip { position: absolute; display: none; pointer-events: none; background: rgba(20,20,20,.85); color: #fff; padding: 3px 6px; border-radius: 3px; max-width: 360px; }
.eomc-error { color: #b00; white-space: pre-wrap; padding: 10px; }
)css";

// Classic script: make module URLs of the inlined sources (three first, then what imports it),
// import the viewer, and say in data-status whether it ran ("ready") or failed ("error: ...").
constexpr const char* loader = R"js(
(function () {
  const root = document.currentScript.closest('.eomc-view');
  const source = (name) => root.querySelector('script[data-eomc="' + name + '"]').textContent;
  const fail = (what) => {
    if (root.dataset.status && root.dataset.status.startsWith('error')) return;
    root.dataset.status = 'error: ' + what;
    const p = document.createElement('pre'); p.className = 'eomc-error'; p.textContent = 'eomc view: ' + what; root.prepend(p);
  };
  window.addEventListener('error', (e) => fail(e.message || String(e)));
  window.addEventListener('unhandledrejection', (e) => fail(String(e.reason)));
  const consoleError = console.error.bind(console);
  console.error = (...args) => { fail(args.map(String).join(' ')); consoleError(...args); };
  const url = (text) => URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
  const three = url(source('three'));
  const orbit = url(source('orbit-controls').replace(/from\s*(['"])three\1/g, 'from "' + three + '"'));
  const viewer = url(source('viewer').replace(/from\s*(['"])three\1/g, 'from "' + three + '"')
                   .replace(/from\s*(['"])three\/addons\/controls\/OrbitControls\.js\1/g, 'from "' + orbit + '"'));
  root.addEventListener('eomc-rendered', () => { if (!root.dataset.status.startsWith('error')) root.dataset.status = 'ready'; });
  import(viewer).then((m) => m.start(root, JSON.parse(source('scene')))).catch((e) => fail(String(e && e.stack || e)));
})();
)js";

}  // namespace

std::string three_version() { return std::string(detail::three_version_text.substr(0, detail::three_version_text.find_first_of("\r\n"))); }

std::string scene_json(const Scene& scene) {
  json j{{"model", scene.model_file}, {"name", scene.name}, {"title", scene.title}, {"units", scene.units}};
  j["cases"] = json::array();
  for (const SceneCase& c : scene.cases) j["cases"].push_back(case_json(c));
  return j.dump();
}

std::string view_html(const Scene& scene) {
  std::string out;
  out += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += fmt::format("<title>eomc view: {}</title>\n", html_text(scene.name));
  out += fmt::format("<!-- Written by eomc view from {}. Inlined: three.js {} and its OrbitControls (MIT licence, below), "
                     "and eomc's viewer. Opens with no network. -->\n",
                     html_text(scene.model_file), html_text(three_version()));
  out += fmt::format("<style>{}</style>\n</head>\n<body style=\"margin:0\">\n", style);
  out += "<div class=\"eomc-view\" data-status=\"loading\">\n";
  out += "<script type=\"text/plain\" data-eomc=\"three-licence\">\n" + script_text(detail::three_license) + "</script>\n";
  out += "<script type=\"text/plain\" data-eomc=\"three\">\n" + script_text(detail::three_module_js) + "</script>\n";
  out += "<script type=\"text/plain\" data-eomc=\"orbit-controls\">\n" + script_text(detail::orbit_controls_js) + "</script>\n";
  out += "<script type=\"text/plain\" data-eomc=\"viewer\">\n" + script_text(detail::viewer_js) + "</script>\n";
  out += "<script type=\"application/json\" data-eomc=\"scene\">" + json_script_text(scene_json(scene)) + "</script>\n";
  out += fmt::format("<script>{}</script>\n", loader);
  out += "</div>\n</body>\n</html>\n";
  return out;
}

std::string render_view(const ViewRequest& req, std::ostream& err) { return view_html(build_scene(req, err)); }

}  // namespace eomc
