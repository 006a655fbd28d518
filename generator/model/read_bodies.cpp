// The model file's [[bodies]]: mass, inertia, motion of the centre of gravity, points.
#include "model/model_builder.hpp"

#include <set>

#include <fmt/format.h>

namespace eomc::detail {

void ModelBuilder::read_bodies() {
  const toml::array* a = array_of_tables("bodies");
  if (!a && !m_.extends.empty()) return;  // the base model's
  if (!a) r_.fail(file_loc(), "the model has no [[bodies]]");
  std::set<std::string> names;
  for (const Body& b : m_.bodies) names.insert(b.name);  // a base model's
  for (const toml::node& n : *a) {
    const auto& t = *n.as_table();
    Body b;
    b.loc = r_.loc(n);
    r_.only_keys(t, {"name", "description", "mass", "inertia", "inertia_products", "translation",
                     "rotation", "points", "position", "shape", "when"},
                 "a body");
    b.name = r_.string_of(r_.need(t, "name", "a body", b.loc), "body name");
    b.loc = r_.loc(*t.get("name"));
    if (!valid_name(b.name) || b.name == "ground")
      r_.fail(b.loc, fmt::format("invalid body name '{}'", b.name));
    if (!names.insert(b.name).second) r_.fail(b.loc, fmt::format("duplicate body name '{}'", b.name));
    std::string where = fmt::format("body '{}'", b.name);
    b.description = r_.opt_string(t, "description", where);
    b.when = r_.opt_expr(t, "when", where);
    b.mass = r_.expr_of(r_.need(t, "mass", where, b.loc), where + " mass");
    b.inertia = r_.vec3_of(r_.need(t, "inertia", where, b.loc), where + " inertia");
    if (const toml::node* ip = t.get("inertia_products"))
      b.inertia_products = r_.vec3_of(*ip, where + " inertia_products");
    if (m_.large_motion) {
      // Its joint moves it: no linear motion of its own, and a reference position to move from.
      for (const char* key : {"translation", "rotation"})
        if (const toml::node* k = t.get(key))
          r_.fail(r_.loc(*k), fmt::format("{}: '{}' is for small-motion models; in a large-motion model the body moves by its joint", where, key));
      for (size_t i = 0; i < 3; ++i) b.translation[i] = b.rotation[i] = ExprText{"0", b.loc};
      b.position = r_.vec3_of(r_.need(t, "position", where, b.loc), where + " position");
    } else {
      b.translation = r_.vec3_of(r_.need(t, "translation", where, b.loc), where + " translation");
      b.rotation = r_.vec3_of(r_.need(t, "rotation", where, b.loc), where + " rotation");
      if (const toml::node* pos = t.get("position")) b.position = r_.vec3_of(*pos, where + " position");
    }
    if (const toml::node* sh = t.get("shape")) {  // how eomc view draws it; never in the equations
      b.shape = r_.string_of(*sh, where + " shape");
      if (b.shape != "ellipsoid" && b.shape != "box")
        r_.fail(r_.loc(*sh), fmt::format("{} shape '{}': expected \"ellipsoid\" or \"box\"", where, b.shape));
    }
    if (const toml::node* pts = t.get("points")) {
      for (auto [k, v] : r_.ordered(r_.table_of(*pts, where + " points"))) {
        Point p;
        p.name = k->str();
        p.loc = r_.loc(*k);
        if (!valid_name(p.name)) r_.fail(p.loc, fmt::format("invalid point name '{}'", p.name));
        for (const auto& q : b.points)
          if (q.name == p.name) r_.fail(p.loc, fmt::format("duplicate point '{}' on {}", p.name, where));
        p.position = r_.vec3_of(*v, fmt::format("point '{}.{}'", b.name, p.name));
        b.points.push_back(std::move(p));
      }
    }
    m_.bodies.push_back(std::move(b));
  }
}

void ModelBuilder::check_point(const PointRef& ref, const std::string& what) {
  if (ref.is_ground()) return check_ground_point(ref, what);
  const Body* b = m_.find_body(ref.body);
  if (!b) r_.fail(ref.loc, fmt::format("{}: unknown body '{}'", what, ref.body));
  if (!m_.find_point(ref)) r_.fail(ref.loc, fmt::format("{}: body '{}' has no point '{}'", what, ref.body, ref.point));
}

}  // namespace eomc::detail
