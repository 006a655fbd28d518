// The model file's [[elements]]: springs, beam sections (cantilever and two-node), torsion elements.
#include "model/model_builder.hpp"

#include <set>

#include <fmt/format.h>

namespace eomc::detail {

const Input* ModelBuilder::find_input(const std::string& name) const {
  for (const auto& in : m_.inputs)
    if (in.name == name) return &in;
  return nullptr;
}

void ModelBuilder::read_elements() {
  const toml::array* a = array_of_tables("elements");
  if (!a) return;
  std::set<std::string> names;
  for (const Element& e : m_.elements) names.insert(e.name);  // a base model's
  for (const toml::node& n : *a) {
    const auto& t = *n.as_table();
    Element e;
    e.loc = r_.loc(n);
    e.name = r_.string_of(r_.need(t, "name", "an element", e.loc), "element name");
    e.loc = r_.loc(*t.get("name"));
    if (!valid_name(e.name)) r_.fail(e.loc, fmt::format("invalid element name '{}'", e.name));
    if (!names.insert(e.name).second) r_.fail(e.loc, fmt::format("duplicate element name '{}'", e.name));
    std::string where = fmt::format("element '{}'", e.name);
    std::string kind = r_.string_of(r_.need(t, "kind", where, e.loc), where + " kind");
    e.when = r_.opt_expr(t, "when", where);
  if (const toml::node* neg = t.get("negative")) {
    e.negative = r_.string_of(*neg, where + " 'negative' (the reason a stiffness or damping is negative)");
    if (e.negative->find_first_not_of(" \t") == std::string::npos)
      r_.fail(r_.loc(*neg), where + ": 'negative' must state the reason");
  }
    if (m_.large_motion && kind != "spring")
      r_.fail(r_.loc(*t.get("kind")), fmt::format("{}: a large-motion model's elements are springs along the line between their ends "
                                                   "('{}' is a small-motion element)", where, kind));
    if (kind == "spring") e.kind = read_spring(t, where, e.loc);
    else if (kind == "beam") e.kind = read_beam(t, where, e.loc);
    else if (kind == "torsion") e.kind = read_torsion(t, where, e.loc);
    else if (kind == "beam2") e.kind = read_beam2(t, where, e.loc);
    else r_.fail(r_.loc(*t.get("kind")), fmt::format("{}: unknown kind '{}' (spring, beam, torsion, beam2)", where, kind));
    m_.elements.push_back(std::move(e));
  }
}

Spring ModelBuilder::read_spring(const toml::table& t, const std::string& where, const SourceLoc& at) {
  if (m_.large_motion) {
    r_.only_keys(t, {"name", "kind", "when", "negative", "ends", "stiffness", "damping", "length"}, where);
  } else {
    r_.only_keys(t, {"name", "kind", "when", "negative", "ends", "direction", "stiffness", "damping", "input", "deflection", "law", "switched_by"},
                 where);
  }
  Spring s;
  // Without ends the spring acts on its explicit deflection only (e.g. between massless
  // nodes); both routes then share that description.
  if (const toml::node* ends = t.get("ends")) {
    const toml::array* ea = ends->as_array();
    if (!ea || ea->size() != 2) r_.fail(r_.loc(*ends), where + ": 'ends' must be an array of two points");
    for (size_t i = 0; i < 2; ++i) {
      s.ends[i] = r_.point_ref_of(*ea->get(i), where + " end");
      check_point(s.ends[i], where);
    }
    if (s.ends[0].is_ground() && s.ends[1].is_ground()) r_.fail(r_.loc(*ends), where + ": both ends are ground");
    s.has_ends = true;
  } else if (!t.get("deflection")) {
    r_.fail(at, where + ": needs 'ends', or an explicit 'deflection'");
  } else {
    s.ends[0].body = s.ends[1].body = "ground";
  }
  if (m_.large_motion) {  // along the line between the ends, whatever its direction
    if (!s.has_ends) r_.fail(at, where + ": a large-motion spring needs 'ends'");
    for (const auto& end : s.ends)
      if (end.is_ground() && end.point.empty())
        r_.fail(end.loc, where + ": a large-motion spring's ground end is a named [ground] point (\"ground.NAME\")");
    s.free_length = r_.opt_expr(t, "length", where);
    s.stiffness = r_.expr_of(r_.need(t, "stiffness", where, at), where + " stiffness");
    s.damping = r_.opt_expr(t, "damping", where);
    return s;
  }
  if (s.has_ends || t.get("direction")) s.direction = r_.axis_of(r_.need(t, "direction", where, at), where + " direction");
  s.stiffness = r_.expr_of(r_.need(t, "stiffness", where, at), where + " stiffness");
  s.damping = r_.opt_expr(t, "damping", where);
  s.deflection = r_.opt_expr(t, "deflection", where);
  if (const toml::node* in = t.get("input")) {
    s.input = r_.string_of(*in, where + " input");
    s.input_loc = r_.loc(*in);
    s.input_loc.column += 1;
    const Input* def = find_input(*s.input);
    if (!def) r_.fail(s.input_loc, fmt::format("{}: unknown input '{}'", where, *s.input));
    if (def->kind != InputKind::road)
      r_.fail(s.input_loc, fmt::format("{}: input '{}' is a load; a spring end moves with a road input", where, *s.input));
    if (s.has_ends && !s.ends[0].is_ground() && !s.ends[1].is_ground())
      r_.fail(s.input_loc, fmt::format("{}: a road input needs a ground end", where));
  }
  read_law_keys(t, s, where);
  return s;
}

namespace {

// `section = { shape = "tube", outer_diameter, wall }` or `{ I, J, c, area }`, with `assumed`:
// the keys only; the values are checked where they are evaluated (beam_sections.hpp).
BeamSection read_beam_section(const Reader& r, const toml::node& n, const std::string& where) {
  const std::string what = where + " section";
  const toml::table& t = r.table_of(n, what);
  BeamSection s;
  s.loc = r.loc(n);
  if (const toml::node* shape = t.get("shape")) {
    std::string name = r.string_of(*shape, what + " shape");
    if (name != "tube") r.fail(r.loc(*shape), fmt::format("{}: unknown shape '{}' (tube; or give I, J and c)", what, name));
    s.tube = true;
    r.only_keys(t, {"shape", "outer_diameter", "wall", "assumed"}, what + " (a tube)");
    s.outer_diameter = r.expr_of(r.need(t, "outer_diameter", what, s.loc), what + " outer_diameter");
    s.wall = r.expr_of(r.need(t, "wall", what, s.loc), what + " wall");
  } else {
    r.only_keys(t, {"I", "J", "c", "area", "assumed"}, what + " (give shape = \"tube\" for a tube)");
    s.I = r.expr_of(r.need(t, "I", what, s.loc), what + " I");
    s.J = r.expr_of(r.need(t, "J", what, s.loc), what + " J");
    s.c = r.expr_of(r.need(t, "c", what, s.loc), what + " c");
    s.area = r.opt_expr(t, "area", what);
  }
  if (const toml::node* a = t.get("assumed")) {
    s.assumed = r.string_of(*a, what + " 'assumed' (where the section data come from)");
    if (s.assumed->find_first_not_of(" \t") == std::string::npos) r.fail(r.loc(*a), what + ": 'assumed' must state the reason");
  }
  return s;
}

}  // namespace

Beam ModelBuilder::read_beam(const toml::table& t, const std::string& where, const SourceLoc& at) {
  r_.only_keys(t, {"name", "kind", "when", "negative", "root", "tip", "axis", "length", "EI", "JG", "tip_displacement", "tip_rotation",
                   "section"}, where);
  Beam b;
  b.root = r_.point_ref_of(r_.need(t, "root", where, at), where + " root");
  b.tip = r_.point_ref_of(r_.need(t, "tip", where, at), where + " tip");
  check_point(b.root, where);
  check_point(b.tip, where);
  if (b.tip.is_ground()) r_.fail(b.tip.loc, where + ": the tip of a cantilever cannot be ground");
  if (!b.root.is_ground() && b.root.body == b.tip.body)
    r_.fail(b.tip.loc, where + ": root and tip are on the same body");
  b.axis = r_.axis_of(r_.need(t, "axis", where, at), where + " axis");
  b.length = r_.expr_of(r_.need(t, "length", where, at), where + " length");
  b.EI = r_.expr_of(r_.need(t, "EI", where, at), where + " EI");
  b.JG = r_.opt_expr(t, "JG", where);
  if (const toml::node* d = t.get("tip_displacement")) b.tip_displacement = r_.vec3_of(*d, where + " tip_displacement");
  if (const toml::node* d = t.get("tip_rotation")) b.tip_rotation = r_.vec3_of(*d, where + " tip_rotation");
  if (const toml::node* sec = t.get("section")) b.section = read_beam_section(r_, *sec, where);
  return b;
}

Beam2 ModelBuilder::read_beam2(const toml::table& t, const std::string& where, const SourceLoc& at) {
  r_.only_keys(t, {"name", "kind", "when", "negative", "dofs", "length", "EI", "shear"}, where);
  Beam2 b;
  const toml::node& dofs = r_.need(t, "dofs", where, at);
  const toml::array* a = dofs.as_array();
  if (!a || a->size() != 4) r_.fail(r_.loc(dofs), where + ": 'dofs' must be [x_i, phi_i, x_j, phi_j]");
  for (size_t i = 0; i < 4; ++i) b.dofs[i] = r_.expr_of(*a->get(i), fmt::format("{} dofs[{}]", where, i));
  b.length = r_.expr_of(r_.need(t, "length", where, at), where + " length");
  b.EI = r_.expr_of(r_.need(t, "EI", where, at), where + " EI");
  b.shear = r_.opt_expr(t, "shear", where);
  return b;
}

Torsion ModelBuilder::read_torsion(const toml::table& t, const std::string& where, const SourceLoc& at) {
  r_.only_keys(t, {"name", "kind", "when", "negative", "twist", "bodies", "axis", "stiffness", "JG", "length", "damping"}, where);
  Torsion s;
  s.twist = r_.opt_expr(t, "twist", where);
  if (const toml::node* b = t.get("bodies")) {
    const toml::array* ba = b->as_array();
    if (!ba || ba->size() != 2) r_.fail(r_.loc(*b), where + ": 'bodies' must name two bodies");
    std::array<std::string, 2> names;
    for (size_t i = 0; i < 2; ++i) {
      names[i] = r_.string_of(*ba->get(i), where + " body");
      if (names[i] != "ground" && !m_.find_body(names[i]))
        r_.fail(r_.loc(*ba->get(i)), fmt::format("{}: unknown body '{}'", where, names[i]));
    }
    s.bodies = names;
    s.axis = r_.axis_of(r_.need(t, "axis", where, at), where + " axis");
  }
  if (!s.twist && !s.bodies) r_.fail(at, where + ": needs 'twist', or 'bodies' and 'axis'");
  s.stiffness = r_.opt_expr(t, "stiffness", where);
  s.JG = r_.opt_expr(t, "JG", where);
  s.length = r_.opt_expr(t, "length", where);
  s.damping = r_.opt_expr(t, "damping", where);
  bool section = s.JG.has_value() || s.length.has_value();
  if (s.stiffness && section) r_.fail(at, where + ": give either 'stiffness' or 'JG' and 'length', not both");
  if (!s.stiffness && !(s.JG && s.length)) r_.fail(at, where + ": needs 'stiffness', or 'JG' and 'length'");
  return s;
}

}  // namespace eomc::detail
