// Road file loading: ISO 8608 classes converted to the model's length unit, PSD tables, wheels.
#include "analysis/road_file.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/source_file.hpp"
#include "model/toml_reader.hpp"

namespace eomc {

namespace {

double number_of(const detail::Reader& r, const toml::node& n, const std::string& what) {
  return GiNaC::ex_to<GiNaC::numeric>(GiNaC::ex(exact_rational(r.exact_decimal(n, what)))).to_double();
}

// An array of [x, y] pairs.
void pairs_of(const detail::Reader& r, const toml::node& n, const std::string& what, std::vector<double>& x, std::vector<double>& y,
              std::vector<SourceLoc>& locs) {
  const toml::array* a = n.as_array();
  if (!a || a->empty()) r.fail(r.loc(n), fmt::format("{} must be a non-empty array of [n, value] pairs", what));
  for (const toml::node& e : *a) {
    const toml::array* p = e.as_array();
    if (!p || p->size() != 2) r.fail(r.loc(e), fmt::format("{}: each entry must be a pair [n, value]", what));
    x.push_back(number_of(r, *p->get(0), what));
    y.push_back(number_of(r, *p->get(1), what));
    locs.push_back(r.loc(e));
  }
}

}  // namespace

std::string model_length_unit(const Model& model) {
  if (!model.length_unit.empty()) return model.length_unit;
  std::stringstream ss(model.units);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    tok.erase(0, tok.find_first_not_of(" \t"));
    tok.erase(tok.find_last_not_of(" \t") + 1);
    if (rt::meters_per_length_unit(tok) > 0) return tok;
  }
  return {};
}

RoadFile load_road(const std::string& path, const Model& model, const SymbolTable& symbols) {
  std::optional<std::string> text = read_whole_file(path);
  if (!text) throw ModelError({path, 0, 0}, "cannot open the road file", exit_io_error);
  toml::table doc = parse_toml_document(*text, path);
  detail::Reader r(path);
  RoadFile road;
  road.file = path;
  r.only_keys(doc, {"road", "wheels"}, "the road file");
  const toml::node* head = doc.get("road");
  if (!head) throw ModelError({path, 0, 0}, "missing [road] table");
  const auto& t = r.table_of(*head, "[road]");
  road.loc = r.loc(*head);
  r.only_keys(t, {"description", "class", "waviness", "cutoff", "psd", "tracks", "coherence"}, "[road]");
  road.description = r.opt_string(t, "description", "[road]");
  const toml::node* cls = t.get("class");
  const toml::node* table = t.get("psd");
  if (!cls == !table) r.fail(road.loc, "[road] needs exactly one of 'class' (ISO 8608, A to H) and 'psd' (a table of [n, Gd])");
  if (cls) {
    road.road_class = r.string_of(*cls, "'class' of [road]");
    if (road.road_class.size() != 1 || road.road_class[0] < 'A' || road.road_class[0] > 'H')
      r.fail(r.loc(*cls), fmt::format("road class '{}' is not an ISO 8608 class (A to H)", road.road_class));
    road.length_unit = model_length_unit(model);
    if (road.length_unit.empty())
      r.fail(r.loc(*cls), fmt::format("an ISO 8608 class needs the model's length unit: model '{}' states none (add length_unit = "
                                      "\"m\" (or cm, mm, ft, in) to its [model] table)", model.name));
    double w = 2, nc = 0;
    if (const toml::node* n = t.get("waviness")) {
      w = number_of(r, *n, "waviness");
      if (!(w > 0)) r.fail(r.loc(*n), "waviness must be positive");
    }
    if (const toml::node* n = t.get("cutoff")) {
      nc = number_of(r, *n, "cutoff");
      if (!(nc >= 0)) r.fail(r.loc(*n), "cutoff must be zero or positive (cycles per length unit)");
    }
    rt::iso8608_class(road.road_class[0], rt::meters_per_length_unit(road.length_unit), w, nc, road.psd);
  } else {
    for (const char* k : {"waviness", "cutoff"})
      if (const toml::node* n = t.get(k)) r.fail(r.loc(*n), fmt::format("'{}' belongs to an ISO class, not to a psd table", k));
    std::vector<SourceLoc> locs;
    road.psd.kind = rt::RoadPsd::Kind::table;
    pairs_of(r, *table, "psd", road.psd.n, road.psd.gd, locs);
    for (size_t i = 0; i < road.psd.n.size(); ++i) {
      if (!(road.psd.n[i] > 0)) r.fail(locs[i], fmt::format("psd: spatial frequency n = {} must be positive", road.psd.n[i]));
      if (!(road.psd.gd[i] > 0)) r.fail(locs[i], fmt::format("psd: Gd = {} must be positive (log-log interpolation)", road.psd.gd[i]));
      if (i > 0 && !(road.psd.n[i] > road.psd.n[i - 1]))
        r.fail(locs[i], fmt::format("psd: n must increase: {} follows {}", road.psd.n[i], road.psd.n[i - 1]));
    }
  }
  std::string tracks = "independent";
  if (const toml::node* n = t.get("tracks")) {
    tracks = r.string_of(*n, "'tracks' of [road]");
    if (tracks != "identical" && tracks != "independent" && tracks != "coherence")
      r.fail(r.loc(*n), fmt::format("tracks must be \"identical\", \"independent\" or \"coherence\" (got '{}')", tracks));
  }
  const toml::node* coh = t.get("coherence");
  if ((tracks == "coherence") != (coh != nullptr))
    r.fail(coh ? r.loc(*coh) : r.key_loc(t, "tracks", road.loc),
           coh ? "a 'coherence' table [[n, gamma], ...] goes with tracks = \"coherence\", and only with it"
               : "tracks = \"coherence\" needs a 'coherence' table [[n, gamma], ...] in [road]");
  road.coherence.kind = tracks == "identical" ? rt::TrackCoherence::Kind::identical
                        : tracks == "independent" ? rt::TrackCoherence::Kind::independent
                                                  : rt::TrackCoherence::Kind::table;
  if (coh) {
    std::vector<SourceLoc> locs;
    pairs_of(r, *coh, "coherence", road.coherence.n, road.coherence.gamma, locs);
    for (size_t i = 0; i < locs.size(); ++i) {
      if (i > 0 && !(road.coherence.n[i] > road.coherence.n[i - 1])) r.fail(locs[i], "coherence: n must increase");
      if (!(road.coherence.gamma[i] >= 0 && road.coherence.gamma[i] <= 1)) r.fail(locs[i], "coherence: gamma must lie in [0, 1]");
    }
  }

  const toml::node* wheels = doc.get("wheels");
  if (!wheels) throw ModelError({path, 0, 0}, "missing [wheels] table (road input = { track = \"left\", distance = ... })");
  std::set<std::string> road_inputs;
  for (const auto& in : model.inputs)
    if (in.kind == InputKind::road) road_inputs.insert(in.name);
  GiNaC::exmap values = symbols.parameter_values();
  for (auto [k, v] : r.ordered(r.table_of(*wheels, "[wheels]"))) {
    RoadWheel w;
    w.input = k->str();
    w.loc = r.loc(*k);
    if (!road_inputs.count(w.input)) r.fail(w.loc, fmt::format("'{}' is not a road input of model '{}'", w.input, model.name));
    std::string where = fmt::format("wheel '{}'", w.input);
    const auto& wt = r.table_of(*v, where);
    r.only_keys(wt, {"track", "distance"}, where);
    std::string track = r.string_of(r.need(wt, "track", where, w.loc), "track");
    if (track != "left" && track != "right") r.fail(r.loc(*wt.get("track")), fmt::format("track must be \"left\" or \"right\" (got '{}')", track));
    w.track = track == "left" ? 0 : 1;
    const toml::node& dn = r.need(wt, "distance", where, w.loc);
    GiNaC::ex d = symbols.parse(r.expr_of(dn, "distance"), scope_parameters, fmt::format("distance of {}", where)).subs(values).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(d)) r.fail(r.loc(dn), "distance must be a number or an expression of the model's parameters");
    w.distance = GiNaC::ex_to<GiNaC::numeric>(d).to_double();
    if (!(w.distance >= 0)) r.fail(r.loc(dn), fmt::format("distance {} is negative: distances are measured back from the first axle", w.distance));
    road.wheels.push_back(w);
  }
  if (road.wheels.empty()) r.fail(r.loc(*wheels), "[wheels] names no road input");
  return road;
}

}  // namespace eomc
