// Symbol creation in model order and validated parsing of model expressions.
#include "model/symbols.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "model/evaluate.hpp"
#include "model/expression_parser.hpp"
#include "model/model_error.hpp"
#include "model/special_functions.hpp"

namespace eomc {

GiNaC::numeric exact_rational(const std::string& decimal) {
  std::string s = decimal;
  long exponent = 0;
  auto epos = s.find_first_of("eE");
  if (epos != std::string::npos) {
    std::string e = s.substr(epos + 1);
    if (e.empty() || e.size() > 5 || e.find_first_not_of("+-0123456789", 0) != std::string::npos)
      throw std::invalid_argument("exact_rational: bad exponent in " + decimal);
    exponent = std::stol(e);
    if (exponent > 400 || exponent < -400) throw std::invalid_argument("exact_rational: exponent out of range in " + decimal);
    s = s.substr(0, epos);
  }
  bool negative = !s.empty() && s[0] == '-';
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s = s.substr(1);
  std::string digits;
  long scale = 0;
  bool seen_point = false;
  for (char c : s) {
    if (c == '.') {
      seen_point = true;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      digits += c;
      if (seen_point) ++scale;
    } else {
      throw std::invalid_argument("exact_rational: not a decimal: " + decimal);
    }
  }
  if (digits.empty()) throw std::invalid_argument("exact_rational: no digits: " + decimal);
  GiNaC::numeric value(digits.c_str());
  long power = exponent - scale;
  GiNaC::numeric ten(10);
  GiNaC::numeric scale_factor = GiNaC::pow(ten, GiNaC::numeric(power >= 0 ? power : -power));
  value = power >= 0 ? value * scale_factor : value / scale_factor;
  return negative ? -value : value;
}

size_t number_literal_end(const std::string& s, size_t i) {
  auto digit = [&](size_t k) { return k < s.size() && std::isdigit(static_cast<unsigned char>(s[k])); };
  while (digit(i) || (i < s.size() && s[i] == '.')) ++i;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    size_t j = i + 1;
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    if (digit(j)) {
      i = j;
      while (digit(i)) ++i;
    }
  }
  return i;
}

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string default_tex(const std::string& name) {
  size_t i = 0;
  while (i < name.size() && std::isalpha(static_cast<unsigned char>(name[i]))) ++i;
  std::string head = name.substr(0, i);
  if (head.size() > 1) head = "\\mathit{" + head + "}";  // "KA" is one name, not K times A
  if (i == name.size()) return head;
  std::string rest = name.substr(i);
  if (rest[0] == '_') rest = rest.substr(1);
  std::string sub;
  for (char c : rest) sub += c == '_' ? std::string("\\_") : std::string(1, c);
  return head + "_{" + sub + "}";
}

SymbolTable::SymbolTable(const Model& model, const std::map<std::string, GiNaC::numeric>& overrides) : model_(model) {
  register_special_functions();
  for (const auto& o : overrides) {
    const std::string& name = o.first;  // not a structured binding: clang 14 cannot capture one
    bool plain = std::any_of(model.parameters.begin(), model.parameters.end(), [&](const auto& p) { return p.name == name; });
    if (!plain)
      throw ModelError({model.file, 0, 0}, fmt::format("cannot set '{}': it is not a parameter with a value in this model", name), exit_usage);
  }
  for (const auto& p : model.parameters) {
    add(p.name, p.tex.empty() ? default_tex(p.name) : p.tex, scope_parameters, p.loc);
    plain_names_.push_back(p.name);
    auto o = overrides.find(p.name);
    plain_values_.push_back(o != overrides.end() ? o->second : exact_rational(p.exact_value));
  }
  for (const auto& d : model.derived) {
    add(d.name, d.tex.empty() ? default_tex(d.name) : d.tex, scope_parameters, d.loc);
    derived_order_[d.name] = table_.at(d.name).order;
  }
  for (const auto& c : model.coordinates) {
    std::string tex = c.tex.empty() ? default_tex(c.name) : c.tex;
    add(c.name, tex, scope_coordinates, c.loc);
    x_.push_back(table_.at(c.name).sym);
  }
  // Rates and accelerations follow all coordinates, so they print after them.
  for (const auto& c : model.coordinates) {
    std::string tex = c.tex.empty() ? default_tex(c.name) : c.tex;
    v_.emplace_back(c.name + "_dot", "\\dot{" + tex + "}");
  }
  for (const auto& c : model.coordinates) {
    std::string tex = c.tex.empty() ? default_tex(c.name) : c.tex;
    a_.emplace_back(c.name + "_ddot", "\\ddot{" + tex + "}");
  }
  for (const auto& in : model.inputs) {
    std::string tex = in.tex.empty() ? default_tex(in.name) : in.tex;
    if (in.kind == InputKind::road) {
      add(in.name, tex, scope_road_inputs, in.loc);
      y_.push_back(table_.at(in.name).sym);
      y_names_.push_back(in.name);
    } else {
      add(in.name, tex, scope_load_inputs, in.loc);
      f_.push_back(table_.at(in.name).sym);
      f_names_.push_back(in.name);
    }
  }
  for (const auto& in : model.inputs) {
    if (in.kind != InputKind::road) continue;
    std::string tex = in.tex.empty() ? default_tex(in.name) : in.tex;
    ydot_.emplace_back(in.name + "_dot", "\\dot{" + tex + "}");
  }
  // Load columns that are not inputs, after the load inputs: the weight, then the tension of
  // every nonlinear spring. Not in the name table: no expression may use them.
  n_load_inputs_ = f_.size();
  if (model.gravity) {
    f_.emplace_back("gravity", "\\mathrm{gravity}");
    f_names_.push_back("gravity");
  }
  for (const auto& e : model.elements) {
    const Spring* sp = std::get_if<Spring>(&e.kind);
    if (!sp || !sp->nonlinear()) continue;
    element_force_index_[e.name] = f_.size();
    f_.emplace_back(e.name + ".force", "T_{\\mathrm{" + e.name + "}}");
    f_names_.push_back(e.name + ".force");
  }
  // Interaction unknowns of the Newton-Euler route, last, in model order.
  auto add_interaction = [&](const std::string& name, const std::string& owner) {
    interaction_index_[name] = interactions_.size();
    interactions_.push_back({GiNaC::symbol(name, "\\mathrm{" + name + "}"), name, owner});
  };
  static const char* force_names[3] = {"FX", "FY", "FZ"};
  static const char* moment_names[3] = {"MX", "MY", "MZ"};
  for (const auto& e : model.elements) {
    if (std::holds_alternative<Spring>(e.kind) || std::holds_alternative<Torsion>(e.kind)) {
      add_interaction(e.name, e.name);
    } else if (std::holds_alternative<Beam>(e.kind)) {
      for (const char* end : {"tip", "root"}) {
        for (const char* f : force_names) add_interaction(e.name + "." + end + "." + f, e.name);
        for (const char* m : moment_names) add_interaction(e.name + "." + end + "." + m, e.name);
      }
    }
  }
  static const Dof dofs[6] = {Dof::x, Dof::y, Dof::z, Dof::rx, Dof::ry, Dof::rz};
  static const char* dof_names[6] = {"FX", "FY", "FZ", "MX", "MY", "MZ"};
  for (const auto& c : model.connections)
    for (int k = 0; k < 6; ++k)
      if (std::find(c.allows.begin(), c.allows.end(), dofs[k]) == c.allows.end())
        add_interaction(c.name + "." + dof_names[k], c.name);

  // Implicit guides: a body direction its motion never uses is held by a reaction to ground.
  for (const auto& b : model.bodies)
    for (int k = 0; k < 6; ++k) add_interaction("guide." + b.name + "." + dof_names[k], b.name);

  for (size_t i = 0; i < x_.size(); ++i) to_rates_[x_[i]] = v_[i];
  for (size_t i = 0; i < y_.size(); ++i) to_rates_[y_[i]] = ydot_[i];

  // Derived parameters may use only parameters defined before them.
  for (const auto& d : model.derived) {
    parsing_limit_ = table_.at(d.name).order;
    ExpandedSize size;
    GiNaC::ex def = parse_sized(d.expr, scope_parameters, fmt::format("derived parameter '{}'", d.name), {}, &size);
    derived_[table_.at(d.name).sym] = def;
    derived_size_[d.name] = size;
  }
  parsing_limit_ = SIZE_MAX;
}

void SymbolTable::add(const std::string& name, const std::string& tex, Scope kind, const SourceLoc& loc) {
  GiNaC::symbol s(name, tex);
  Entry e{s, kind, table_.size(), loc};
  if (!table_.emplace(name, e).second) internal_bug("duplicate symbol escaped the loader: " + name);
  if (kind == scope_parameters) p_.push_back(s);
}

std::vector<std::string> SymbolTable::coordinate_names() const {
  std::vector<std::string> out;
  for (const auto& c : model_.coordinates) out.push_back(c.name);
  return out;
}

const GiNaC::symbol& SymbolTable::interaction(const std::string& name) const {
  return interactions_.at(interaction_index_.at(name)).sym;
}

const GiNaC::symbol& SymbolTable::gravity() const {
  if (!model_.gravity) throw std::out_of_range("the model has no gravity");
  return f_[n_load_inputs_];
}

const GiNaC::symbol& SymbolTable::element_force(const std::string& element) const {
  return f_.at(element_force_index_.at(element));
}

const GiNaC::symbol& SymbolTable::road_input(const std::string& name) const {
  for (size_t i = 0; i < y_names_.size(); ++i)
    if (y_names_[i] == name) return y_[i];
  throw std::out_of_range("no road input " + name);
}

namespace {

const char* scope_word(Scope s) {
  switch (s) {
    case scope_parameters: return "a parameter";
    case scope_coordinates: return "a coordinate";
    case scope_road_inputs: return "a road input";
    case scope_load_inputs: return "a load input";
  }
  return "a name";
}

std::string allowed_words(unsigned scope) {
  std::vector<std::string> w;
  if (scope & scope_parameters) w.push_back("parameters");
  if (scope & scope_coordinates) w.push_back("coordinates");
  if (scope & scope_road_inputs) w.push_back("road inputs");
  if (scope & scope_load_inputs) w.push_back("load inputs");
  std::string out;
  for (size_t i = 0; i < w.size(); ++i) out += (i ? (i + 1 == w.size() ? " and " : ", ") : "") + w[i];
  return out;
}

}  // namespace

GiNaC::ex SymbolTable::parse(const ExprText& e, unsigned scope, const std::string& what) const {
  return parse_with(e, scope, what, {});
}

GiNaC::ex SymbolTable::parse_with(const ExprText& e, unsigned scope, const std::string& what,
                                  const std::map<std::string, GiNaC::ex>& locals) const {
  return parse_sized(e, scope, what, locals, nullptr);
}

GiNaC::ex SymbolTable::parse_sized(const ExprText& e, unsigned scope, const std::string& what,
                                   const std::map<std::string, GiNaC::ex>& locals, ExpandedSize* size) const {
  auto at = [&](size_t offset) {
    SourceLoc l = e.loc;
    l.column += static_cast<int>(offset);
    return l;
  };
  // Every name is checked where it stands, so that the message says which one is wrong.
  auto resolve = [&](const std::string& name, size_t start) -> GiNaC::ex {
    if (auto local = locals.find(name); local != locals.end()) return local->second;
    auto it = table_.find(name);
    if (it == table_.end()) {
      // A name a false `when` condition removed: say so instead of "unknown".
      for (const auto& dr : model_.dropped)
        if (dr.name == name)
          throw ModelError(at(start), fmt::format("{} '{}' used in {} is dropped by its condition '{}' (line {})", dr.kind, name, what,
                                                  dr.condition.text, dr.condition.loc.line));
      bool is_rate = name.ends_with("_dot") && table_.count(name.substr(0, name.size() - 4));
      throw ModelError(at(start), is_rate
          ? fmt::format("'{}' in {}: rates are derived by eomc, never written in a model", name, what)
          : fmt::format("unknown symbol '{}' in {}", name, what));
    }
    const Entry& entry = it->second;
    if (entry.order >= parsing_limit_)
      throw ModelError(at(start), fmt::format("'{}' is used in {} before its definition at line {}", name, what, entry.loc.line));
    if (!(scope & entry.kind))
      throw ModelError(at(start), fmt::format("'{}' is {}; {} may only use {}", name, scope_word(entry.kind), what, allowed_words(scope)));
    return entry.sym;
  };
  // A derived parameter counts as its definition written out.
  auto name_size = [&](const GiNaC::ex& v) -> ExpandedSize {
    if (GiNaC::is_a<GiNaC::symbol>(v))
      if (auto it = derived_size_.find(GiNaC::ex_to<GiNaC::symbol>(v).get_name()); it != derived_size_.end() && derived_.count(v))
        return it->second;
    return expanded_size(v);
  };
  return parse_expression(e, what, resolve, name_size, size);
}

GiNaC::exmap SymbolTable::parameter_values(const std::map<std::string, GiNaC::numeric>& overrides) const {
  GiNaC::exmap values;
  for (size_t i = 0; i < plain_names_.size(); ++i) {
    auto o = overrides.find(plain_names_[i]);
    values[table_.at(plain_names_[i]).sym] = o != overrides.end() ? o->second : plain_values_[i];
  }
  for (const auto& d : model_.derived) {
    const GiNaC::symbol& s = table_.at(d.name).sym;
    GiNaC::ex v = evaluate_at(derived_.at(s), values, d.expr, fmt::format("derived parameter '{}'", d.name));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) v = v.evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v))
      throw ModelError(d.expr.loc, fmt::format("derived parameter '{}' does not evaluate to a number", d.name));
    values[s] = v;
  }
  return values;
}

GiNaC::ex SymbolTable::without_derived(const GiNaC::ex& e) const {
  GiNaC::ex out = e;
  // Later derived parameters may use earlier ones: substitute from the last to the first.
  for (auto it = model_.derived.rbegin(); it != model_.derived.rend(); ++it) {
    const GiNaC::symbol& s = table_.at(it->name).sym;
    if (out.has(s)) out = out.subs(GiNaC::exmap{{s, derived_.at(s)}});
  }
  return out;
}

// no_pattern: the keys are symbols, looked up in the map, not matched one by one (O(n) per node).
GiNaC::ex SymbolTable::rate_of(const GiNaC::ex& e) const { return e.subs(to_rates_, GiNaC::subs_options::no_pattern); }

}  // namespace eomc
