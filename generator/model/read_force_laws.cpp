// Nonlinear force laws on springs (`law`, `switched_by`), and [[amend]]: an extension's changes
// to its base model's elements (a law on a tyre that the base model keeps linear).
#include "model/model_builder.hpp"

#include <fmt/format.h>

namespace eomc {

const char* law_kind_name(LawKind k) {
  switch (k) {
    case LawKind::contact: return "contact";
    case LawKind::gap: return "gap";
    case LawKind::progressive: return "progressive";
    case LawKind::asymmetric_damping: return "asymmetric_damping";
    case LawKind::expression: return "expression";
  }
  return "?";
}

namespace detail {

ForceLaw ModelBuilder::read_law(const toml::node& n, const std::string& where) {
  std::string w = where + " law";
  const toml::table& t = r_.table_of(n, w);
  ForceLaw law;
  law.loc = r_.loc(n);
  const toml::node& kind_node = r_.need(t, "kind", w, law.loc);
  std::string kind = r_.string_of(kind_node, w + " kind");
  if (const toml::node* pos = t.get("positive")) {
    std::string p = r_.string_of(*pos, w + " positive");
    if (p == "compression") law.orientation = -1;
    else if (p != "extension") r_.fail(r_.loc(*pos), fmt::format("{}: positive must be 'extension' or 'compression', not '{}'", w, p));
  }
  if (kind == "contact") {
    r_.only_keys(t, {"kind", "positive"}, w);
    law.kind = LawKind::contact;
  } else if (kind == "gap") {
    r_.only_keys(t, {"kind", "clearance", "side", "positive"}, w);
    law.kind = LawKind::gap;
    law.clearance = r_.expr_of(r_.need(t, "clearance", w, law.loc), w + " clearance");
    if (const toml::node* side = t.get("side")) {
      std::string s = r_.string_of(*side, w + " side");
      if (s == "compression") law.tension_side = false;
      else if (s == "tension") law.compression_side = false;
      else if (s != "both") r_.fail(r_.loc(*side), fmt::format("{}: unknown side '{}' (compression, tension, both)", w, s));
    }
  } else if (kind == "progressive") {
    r_.only_keys(t, {"kind", "coefficients", "positive"}, w);
    law.kind = LawKind::progressive;
    const toml::node& c = r_.need(t, "coefficients", w, law.loc);
    const toml::array* a = c.as_array();
    if (!a || a->empty()) r_.fail(r_.loc(c), w + ": 'coefficients' must be a non-empty array (of e^2, e^3, ...)");
    if (a->size() > 8) r_.fail(r_.loc(c), w + ": at most 8 coefficients (up to e^9)");
    for (size_t i = 0; i < a->size(); ++i) law.coefficients.push_back(r_.expr_of(*a->get(i), fmt::format("{} coefficient of e^{}", w, i + 2)));
  } else if (kind == "asymmetric_damping") {
    r_.only_keys(t, {"kind", "bound", "rebound", "positive"}, w);
    law.kind = LawKind::asymmetric_damping;
    law.bound = r_.expr_of(r_.need(t, "bound", w, law.loc), w + " bound");
    law.rebound = r_.expr_of(r_.need(t, "rebound", w, law.loc), w + " rebound");
  } else if (kind == "expression") {
    r_.only_keys(t, {"kind", "force", "positive"}, w);
    law.kind = LawKind::expression;
    law.force = r_.expr_of(r_.need(t, "force", w, law.loc), w + " force");
  } else {
    r_.fail(r_.loc(kind_node), fmt::format("{}: unknown kind '{}' (contact, gap, progressive, asymmetric_damping, expression)", w, kind));
  }
  return law;
}

void ModelBuilder::read_law_keys(const toml::table& t, Spring& s, const std::string& where) {
  if (const toml::node* l = t.get("law")) {
    s.law = read_law(*l, where);
    if (!s.has_ends) r_.fail(r_.loc(*l), where + ": a force law needs the spring's 'ends' (the Newton-Euler route puts its force there)");
    if (s.law->kind == LawKind::asymmetric_damping && t.get("damping"))
      r_.fail(r_.loc(*t.get("damping")), where + ": an asymmetric damping law gives 'bound' and 'rebound' instead of 'damping'");
    if (s.law->kind == LawKind::expression && (t.get("damping") || s.damping))
      r_.fail(r_.loc(*l), where + ": an expression law is the whole force (write its damping term with e_dot); drop 'damping'");
  }
  if (const toml::node* sw = t.get("switched_by")) {
    s.switched_by = r_.string_of(*sw, where + " switched_by");
    s.switched_by_loc = r_.loc(*sw);
    s.switched_by_loc.column += 1;
    if (!s.has_ends) r_.fail(s.switched_by_loc, where + ": a switched spring needs its 'ends'");
  }
}

// [[amend]] element = "K13", law = {...}, switched_by = "K13": laws for a base model's springs.
void ModelBuilder::read_amendments() {
  const toml::array* a = array_of_tables("amend");
  if (!a || a->empty()) return;
  if (m_.extends.empty()) r_.fail(r_.loc(*a->get(0)), "[[amend]] changes the elements of a base model: give [model] extends");
  for (const toml::node& n : *a) {
    const auto& t = *n.as_table();
    SourceLoc at = r_.loc(n);
    const toml::node& en = r_.need(t, "element", "an [[amend]] entry", at);
    std::string name = r_.string_of(en, "[[amend]] element");
    std::string where = fmt::format("[[amend]] of element '{}'", name);
    r_.only_keys(t, {"element", "law", "switched_by"}, where);
    Element* e = nullptr;
    for (auto& x : m_.elements)
      if (x.name == name) e = &x;
    if (!e) r_.fail(r_.loc(en), fmt::format("[[amend]]: no element '{}' in the model", name));
    Spring* s = std::get_if<Spring>(&e->kind);
    if (!s) r_.fail(r_.loc(en), fmt::format("[[amend]]: element '{}' is not a spring; only springs take force laws", name));
    if (s->nonlinear()) r_.fail(r_.loc(en), fmt::format("[[amend]]: element '{}' already has a force law", name));
    read_law_keys(t, *s, where);
  }
}

// A switch names a contact element of the model; chains are not allowed (the switch of a
// contact is its own lift-off).
void ModelBuilder::check_switches() {
  for (const Element& e : m_.elements) {
    const Spring* s = std::get_if<Spring>(&e.kind);
    if (!s || !s->switched_by) continue;
    const Element* c = nullptr;
    for (const auto& x : m_.elements)
      if (x.name == *s->switched_by) c = &x;
    const Spring* cs = c ? std::get_if<Spring>(&c->kind) : nullptr;
    if (!cs || !cs->law || cs->law->kind != LawKind::contact)
      r_.fail(s->switched_by_loc, fmt::format("element '{}': switched_by '{}' must name a spring with a contact law", e.name, *s->switched_by));
    if (s->law && s->law->kind == LawKind::contact)
      r_.fail(s->switched_by_loc, fmt::format("element '{}': a contact is switched by its own lift-off, not by another", e.name));
    if (c->when || e.when)
      r_.fail(s->switched_by_loc, fmt::format("element '{}': a switch and its contact cannot carry `when` conditions", e.name));
  }
}

}  // namespace detail
}  // namespace eomc
