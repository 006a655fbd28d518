// The model file's symbol tables: [parameters], [derived], [coordinates] and [inputs], in file order.
#include "model/model_builder.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace eomc::detail {

void ModelBuilder::read_parameters() {
  const toml::node* n = doc_.get("parameters");
  if (!n) return;
  for (auto [k, v] : r_.ordered(r_.table_of(*n, "[parameters]"))) {
    Parameter p;
    p.name = k->str();
    p.loc = r_.loc(*k);
    // An extension may give a base model's parameter a new value (a variant of the model).
    auto base = std::find_if(m_.parameters.begin(), m_.parameters.end(), [&](const Parameter& q) { return q.name == p.name; });
    bool overrides = !m_.extends.empty() && base != m_.parameters.end();
    if (!overrides) claim_symbol(p.name, p.loc, "parameter");
    std::string where = fmt::format("parameter '{}'", p.name);
    if (v->is_number()) {
      p.exact_value = r_.exact_decimal(*v, where);
    } else if (auto t = v->as_table()) {
      r_.only_keys(*t, {"value", "unit", "description", "tex"}, where);
      const toml::node* val = t->get("value");
      if (!val) r_.fail(p.loc, fmt::format("{} has no value", where));
      p.exact_value = r_.exact_decimal(*val, where + " value");
      p.unit = r_.opt_string(*t, "unit", where);
      p.description = r_.opt_string(*t, "description", where);
      p.tex = r_.opt_string(*t, "tex", where);
    } else {
      r_.fail(r_.loc(*v), fmt::format("{} must be a number or a table with a value", where));
    }
    if (overrides) {
      if (p.unit.empty()) p.unit = base->unit;
      if (p.description.empty()) p.description = base->description;
      if (p.tex.empty()) p.tex = base->tex;
      *base = std::move(p);
      continue;
    }
    m_.parameters.push_back(std::move(p));
  }
}

void ModelBuilder::read_derived() {
  const toml::node* n = doc_.get("derived");
  if (!n) return;
  for (auto [k, v] : r_.ordered(r_.table_of(*n, "[derived]"))) {
    DerivedParameter d;
    d.name = k->str();
    d.loc = r_.loc(*k);
    claim_symbol(d.name, d.loc, "derived parameter");
    std::string where = fmt::format("derived parameter '{}'", d.name);
    if (auto t = v->as_table()) {
      r_.only_keys(*t, {"expr", "unit", "description", "tex", "when"}, where);
      d.expr = r_.expr_of(r_.need(*t, "expr", where, d.loc), where);
      d.when = r_.opt_expr(*t, "when", where);
      d.unit = r_.opt_string(*t, "unit", where);
      d.description = r_.opt_string(*t, "description", where);
      d.tex = r_.opt_string(*t, "tex", where);
    } else {
      d.expr = r_.expr_of(*v, where);
    }
    m_.derived.push_back(std::move(d));
  }
}

void ModelBuilder::read_coordinates() {
  const toml::node* n = doc_.get("coordinates");
  if (!n && !m_.extends.empty()) return;  // the base model's
  if (!n) r_.fail(file_loc(), "missing [coordinates] table");
  for (auto [k, v] : r_.ordered(r_.table_of(*n, "[coordinates]"))) {
    Coordinate c;
    c.name = k->str();
    c.loc = r_.loc(*k);
    claim_symbol(c.name, c.loc, "coordinate");
    std::string where = fmt::format("coordinate '{}'", c.name);
    if (auto s = v->as_string()) {
      c.description = s->get();
    } else if (auto t = v->as_table()) {
      r_.only_keys(*t, {"description", "unit", "tex", "massless", "when"}, where);
      c.when = r_.opt_expr(*t, "when", where);
      c.description = r_.opt_string(*t, "description", where);
      c.unit = r_.opt_string(*t, "unit", where);
      c.tex = r_.opt_string(*t, "tex", where);
      if (const toml::node* ml = t->get("massless")) {
        auto b = ml->as_boolean();
        if (!b) r_.fail(r_.loc(*ml), where + ": 'massless' must be true or false");
        c.massless = b->get();
      }
    } else {
      r_.fail(r_.loc(*v), where + " must be a description string or a table");
    }
    m_.coordinates.push_back(std::move(c));
  }
  if (m_.coordinates.empty()) r_.fail(r_.loc(*n), "[coordinates] is empty");
}

void ModelBuilder::read_inputs() {
  const toml::node* n = doc_.get("inputs");
  if (!n) return;
  for (auto [k, v] : r_.ordered(r_.table_of(*n, "[inputs]"))) {
    Input in;
    in.name = k->str();
    in.loc = r_.loc(*k);
    claim_symbol(in.name, in.loc, "input");
    std::string where = fmt::format("input '{}'", in.name);
    const auto& t = r_.table_of(*v, where);
    r_.only_keys(t, {"kind", "description", "unit", "tex"}, where);
    std::string kind = r_.string_of(r_.need(t, "kind", where, in.loc), where + " kind");
    if (kind == "road") in.kind = InputKind::road;
    else if (kind == "load") in.kind = InputKind::load;
    else r_.fail(r_.loc(*t.get("kind")), fmt::format("{}: kind must be \"road\" or \"load\" (got '{}')", where, kind));
    in.description = r_.opt_string(t, "description", where);
    in.unit = r_.opt_string(t, "unit", where);
    in.tex = r_.opt_string(t, "tex", where);
    m_.inputs.push_back(std::move(in));
  }
}

}  // namespace eomc::detail
