// The model file's [[connections]], [[loads]] and [bonds].
#include "model/model_builder.hpp"

#include <map>

#include <fmt/format.h>

namespace eomc::detail {

void ModelBuilder::read_connections() {
  const toml::array* a = array_of_tables("connections");
  if (!a) return;
  for (const toml::node& n : *a) {
    const auto& t = *n.as_table();
    Connection c;
    c.loc = r_.loc(n);
    r_.only_keys(t, {"name", "points", "allows"}, "a connection");
    c.name = r_.string_of(r_.need(t, "name", "a connection", c.loc), "connection name");
    c.loc = r_.loc(*t.get("name"));
    if (!valid_name(c.name)) r_.fail(c.loc, fmt::format("invalid connection name '{}'", c.name));
    for (const auto& e : m_.elements)
      if (e.name == c.name) r_.fail(c.loc, fmt::format("connection name '{}' is already an element name", c.name));
    for (const auto& o : m_.connections)
      if (o.name == c.name) r_.fail(c.loc, fmt::format("duplicate connection name '{}'", c.name));
    std::string where = fmt::format("connection '{}'", c.name);
    const toml::node& pts = r_.need(t, "points", where, c.loc);
    const toml::array* pa = pts.as_array();
    if (!pa || pa->size() != 2) r_.fail(r_.loc(pts), where + ": 'points' must name two points");
    for (size_t i = 0; i < 2; ++i) {
      c.points[i] = r_.point_ref_of(*pa->get(i), where + " point");
      check_point(c.points[i], where);
    }
    if (c.points[0].body == c.points[1].body) r_.fail(r_.loc(pts), where + ": joins a body to itself");
    const toml::node& al = r_.need(t, "allows", where, c.loc);
    const toml::array* aa = al.as_array();
    if (!aa) r_.fail(r_.loc(al), where + ": 'allows' must be an array of x, y, z, rx, ry, rz");
    static const std::map<std::string, Dof> dofs = {{"x", Dof::x},   {"y", Dof::y},   {"z", Dof::z},
                                                    {"rx", Dof::rx}, {"ry", Dof::ry}, {"rz", Dof::rz}};
    for (const toml::node& d : *aa) {
      std::string s = r_.string_of(d, where + " allows");
      auto it = dofs.find(s);
      if (it == dofs.end()) r_.fail(r_.loc(d), fmt::format("{}: unknown relative motion '{}' (x, y, z, rx, ry, rz)", where, s));
      c.allows.push_back(it->second);
    }
    m_.connections.push_back(std::move(c));
  }
}

void ModelBuilder::read_loads() {
  const toml::array* a = array_of_tables("loads");
  if (!a) return;
  for (const toml::node& n : *a) {
    const auto& t = *n.as_table();
    Load l;
    l.loc = r_.loc(n);
    r_.only_keys(t, {"name", "point", "force", "moment", "displacement"}, "a load");
    l.name = r_.string_of(r_.need(t, "name", "a load", l.loc), "load name");
    l.loc = r_.loc(*t.get("name"));
    std::string where = fmt::format("load '{}'", l.name);
    l.point = r_.point_ref_of(r_.need(t, "point", where, l.loc), where + " point");
    check_point(l.point, where);
    if (l.point.is_ground()) r_.fail(l.point.loc, where + ": a load on ground does no work");
    l.force = r_.vec3_of(r_.need(t, "force", where, l.loc), where + " force");
    if (const toml::node* mo = t.get("moment")) l.moment = r_.vec3_of(*mo, where + " moment");
    if (const toml::node* d = t.get("displacement"); d && m_.large_motion)
      r_.fail(r_.loc(*d), where + ": 'displacement' is for small-motion models (a large-motion load works through its point's motion)");
    if (const toml::node* d = t.get("displacement")) l.displacement = r_.vec3_of(*d, where + " displacement");
    m_.loads.push_back(std::move(l));
  }
}

// [bonds]: the model's coordinates are geometric; connections become bonds.
void ModelBuilder::read_bonds() {
  const toml::node* n = doc_.get("bonds");
  if (!n) return;
  const auto& t = r_.table_of(*n, "[bonds]");
  Bonds b;
  b.loc = r_.loc(*n);
  r_.only_keys(t, {"generalized", "equations"}, "[bonds]");
  if (const toml::node* g = t.get("generalized")) {
    const toml::array* ga = g->as_array();
    if (!ga) r_.fail(r_.loc(*g), "[bonds] generalized must be an array of coordinate names");
    for (const toml::node& c : *ga) {
      std::string name = r_.string_of(c, "[bonds] generalized coordinate");
      bool known = false;
      for (const auto& co : m_.coordinates) known = known || co.name == name;
      if (!known) r_.fail(r_.loc(c), fmt::format("[bonds] generalized: '{}' is not a coordinate", name));
      for (const auto& o : b.generalized)
        if (o == name) r_.fail(r_.loc(c), fmt::format("[bonds] generalized: '{}' is listed twice", name));
      b.generalized.push_back(name);
      b.generalized_locs.push_back(r_.loc(c));
    }
    if (b.generalized.empty()) r_.fail(r_.loc(*g), "[bonds] generalized is empty (omit it to let eomc choose)");
  }
  if (const toml::node* e = t.get("equations")) {
    const toml::array* ea = e->as_array();
    if (!ea) r_.fail(r_.loc(*e), "[bonds] equations must be an array of tables {name, equation}");
    for (const toml::node& en : *ea) {
      const toml::table* et = en.as_table();
      if (!et) r_.fail(r_.loc(en), "a bond equation must be a table {name = ..., equation = \"lhs = rhs\"}");
      r_.only_keys(*et, {"name", "equation"}, "a bond equation");
      BondEquation be;
      be.loc = r_.loc(en);
      be.name = r_.string_of(r_.need(*et, "name", "a bond equation", be.loc), "bond equation name");
      if (!valid_name(be.name)) r_.fail(be.loc, fmt::format("invalid bond equation name '{}'", be.name));
      for (const auto& o : b.equations)
        if (o.name == be.name) r_.fail(be.loc, fmt::format("duplicate bond equation name '{}'", be.name));
      ExprText whole = r_.expr_of(r_.need(*et, "equation", "a bond equation", be.loc), "bond equation " + be.name);
      size_t eq = whole.text.find('=');
      if (eq != std::string::npos && whole.text.find('=', eq + 1) != std::string::npos)
        r_.fail(whole.loc, fmt::format("bond equation '{}' has more than one '='", be.name));
      be.lhs = whole;
      be.rhs = ExprText{"0", whole.loc};
      if (eq != std::string::npos) {
        be.lhs.text = whole.text.substr(0, eq);
        be.rhs.text = whole.text.substr(eq + 1);
        be.rhs.loc.column += static_cast<int>(eq + 1);
        if (be.lhs.text.find_first_not_of(" \t") == std::string::npos ||
            be.rhs.text.find_first_not_of(" \t") == std::string::npos)
          r_.fail(whole.loc, fmt::format("bond equation '{}' has an empty side of '='", be.name));
      }
      b.equations.push_back(std::move(be));
    }
  }
  m_.bonds = std::move(b);
}

}  // namespace eomc::detail
