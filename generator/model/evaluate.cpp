// Model items evaluated at the parameter values, with every fault (division by zero, log or root of a negative number, overflow) named.
#include "model/evaluate.hpp"

#include <algorithm>

#include <cmath>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "model/expression_parser.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"

namespace eomc {

namespace {

using GiNaC::ex;
using GiNaC::numeric;

struct Fault {
  std::string reason;
};

std::string text_of(const ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

std::string number_text(const numeric& n) {
  if (n.is_rational() && GiNaC::numer(n).int_length() < 40 && GiNaC::denom(n).int_length() < 40) return text_of(n);
  if (!n.is_real()) return text_of(n.evalf());
  if (double d = n.to_double(); std::isfinite(d)) return fmt::format("{:g}", d);
  return fmt::format("a number of {} bits", GiNaC::numer(n).int_length() + GiNaC::denom(n).int_length());
}

// The numeric value of an evaluated subexpression without symbols, or nothing.
std::optional<numeric> value_of(const ex& v) {
  if (GiNaC::is_a<numeric>(v)) return GiNaC::ex_to<numeric>(v);
  ex f;
  try {
    f = v.evalf();
  } catch (const std::exception& x) {
    throw Fault{fmt::format("'{}' cannot be evaluated ({})", text_of(v), x.what())};
  }
  if (GiNaC::is_a<numeric>(f)) return GiNaC::ex_to<numeric>(f);
  return std::nullopt;
}

bool finite_real(const numeric& n) { return n.is_real() && std::isfinite(n.to_double()); }

class Evaluator : public GiNaC::map_function {
 public:
  explicit Evaluator(const GiNaC::exmap& values) : values_(values) {}

  ex operator()(const ex& e) override {
    if (GiNaC::is_a<numeric>(e) || GiNaC::is_a<GiNaC::constant>(e)) return e;
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto it = values_.find(e);
      return it == values_.end() ? e : it->second;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) return power(e);
    if (GiNaC::is_a<GiNaC::function>(e)) return function(e);
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) return sum_or_product(e);
    try {
      return e.map(*this);
    } catch (const Fault&) {
      throw;
    } catch (const std::exception& x) {
      throw Fault{fmt::format("'{}' cannot be evaluated ({})", text_of(e), x.what())};
    }
  }

 private:
  ex power(const ex& e) {
    ex b = (*this)(e.op(0)), x = (*this)(e.op(1));
    std::optional<numeric> bv = value_of(b), xv = value_of(x);
    if (bv && xv) {
      if (bv->is_zero() && xv->is_zero()) throw Fault{fmt::format("0^0 ('{}' and '{}' are 0)", text_of(e.op(0)), text_of(e.op(1)))};
      if (bv->is_zero() && xv->is_real() && xv->is_negative())
        throw Fault{fmt::format("division by zero ('{}' is 0)", text_of(e.op(0)))};
      if (bv->is_real() && bv->is_negative() && xv->is_real() && !xv->is_integer()) {
        if (*xv == numeric(1, 2) || *xv == numeric(-1, 2))
          throw Fault{fmt::format("square root of a negative number ('{}' is {})", text_of(e.op(0)), number_text(*bv))};
        throw Fault{fmt::format("'{}' is {}, and a negative number has no real power {}", text_of(e.op(0)), number_text(*bv),
                                number_text(*xv))};
      }
      if (GiNaC::is_a<numeric>(b) && GiNaC::is_a<numeric>(x) &&
          !exact_power_fits(GiNaC::ex_to<numeric>(b), GiNaC::ex_to<numeric>(x)))
        throw Fault{fmt::format("'{}' is too large to compute exactly ({} raised to {})", text_of(e), number_text(*bv), number_text(*xv))};
    }
    // The values may have more bits than the parser assumed of their symbols: (a x)^40 holds a^40.
    if (std::string why = expansion_beyond_limits(power_size(expanded_size(b), x)); !why.empty())
      throw Fault{fmt::format("'{}' is too large there: {}", text_of(e), why)};
    try {
      return GiNaC::pow(b, x);
    } catch (const std::exception& ex) {
      throw Fault{fmt::format("'{}' cannot be evaluated ({})", text_of(e), ex.what())};
    }
  }

  // Operands in the order of their text, never GiNaC's (hash) order, so that the fault named
  // first is the same on every run and build.
  ex sum_or_product(const ex& e) {
    std::vector<std::pair<std::string, size_t>> order;
    for (size_t i = 0; i < e.nops(); ++i) order.push_back({text_of(e.op(i)), i});
    std::sort(order.begin(), order.end());
    GiNaC::exvector ops(e.nops());
    for (const auto& [text, i] : order) ops[i] = (*this)(e.op(i));
    try {
      return GiNaC::is_a<GiNaC::add>(e) ? ex(GiNaC::add(ops)) : ex(GiNaC::mul(ops));
    } catch (const std::exception& x) {
      throw Fault{fmt::format("'{}' cannot be evaluated ({})", text_of(e), x.what())};
    }
  }

  ex function(const ex& e) {
    const auto& f = GiNaC::ex_to<GiNaC::function>(e);
    std::string name = f.get_name();
    GiNaC::exvector args;
    for (size_t i = 0; i < e.nops(); ++i) args.push_back((*this)(e.op(i)));
    bool numeric_args = true;
    for (size_t i = 0; i < args.size(); ++i) {
      std::optional<numeric> a = value_of(args[i]);
      if (!a) {
        numeric_args = false;
        continue;
      }
      std::string arg = fmt::format("'{}' is {}", text_of(e.op(i)), number_text(*a));
      if (name == "log" && a->is_real() && !a->is_positive())
        throw Fault{fmt::format("log of a number that is not positive ({})", arg)};
      if ((name == "asin" || name == "acos") && a->is_real() && GiNaC::abs(*a) > 1)
        throw Fault{fmt::format("{} of a number outside [-1, 1] ({})", name, arg)};
      if (std::string why = undefined_call(name, args[i]); !why.empty()) throw Fault{fmt::format("{} ({})", why, arg)};
    }
    ex r;
    try {
      r = GiNaC::function(f.get_serial(), args);
    } catch (const std::exception& x) {
      throw Fault{fmt::format("'{}' cannot be evaluated ({})", text_of(e), x.what())};
    }
    if (numeric_args) {
      std::optional<numeric> v;
      auto args_text = [&] {
        std::string desc;
        for (size_t i = 0; i < args.size(); ++i)
          desc += fmt::format("{}'{}' is {}", i ? ", " : "", text_of(e.op(i)), number_text(*value_of(args[i])));
        return desc;
      };
      try {
        ex f = r.evalf();
        if (GiNaC::is_a<numeric>(f)) v = GiNaC::ex_to<numeric>(f);
      } catch (const std::overflow_error&) {  // besselI0 of 1000
        throw Fault{fmt::format("{} overflows a double there ({})", name, args_text())};
      } catch (const std::exception& x) {  // besselI1 of a negative number (std::cyl_bessel_i's domain)
        throw Fault{fmt::format("{} is not defined there ({}; {})", name, args_text(), x.what())};
      }
      if (v && !finite_real(*v))
        throw Fault{fmt::format("'{}' is {} there", text_of(e), v->is_real() ? "out of the range of a double" : "not a real number")};
    }
    return r;
  }

  const GiNaC::exmap& values_;
};

}  // namespace

GiNaC::ex evaluate_at(const GiNaC::ex& e, const GiNaC::exmap& values, const ExprText& text, const std::string& what,
                      const std::string& at) {
  auto fail = [&](const std::string& reason) {
    std::string quoted = text.text.size() <= 120 ? fmt::format(" = '{}'", text.text) : std::string();
    throw ModelError(text.loc, fmt::format("{}{} cannot be evaluated at {}: {}", what, quoted, at, reason));
  };
  try {
    Evaluator evaluate(values);
    ex v = evaluate(e);
    if (std::optional<numeric> n = value_of(v); n && !finite_real(*n))
      fail(n->is_real() ? fmt::format("its value is out of the range of a double") : "its value is not a real number");
    return v;
  } catch (const Fault& f) {
    fail(f.reason);
  }
  return {};
}

void for_each_item_expression(const Model& m, const std::function<void(const ExprText&, const std::string&)>& f) {
  static const char* axes[3] = {"X", "Y", "Z"};
  auto vec = [&](const Vec3Text& v, const std::string& what) {
    for (int i = 0; i < 3; ++i) f(v[static_cast<size_t>(i)], fmt::format("{} along {}", what, axes[i]));
  };
  auto opt = [&](const std::optional<ExprText>& e, const std::string& what) {
    if (e) f(*e, what);
  };
  for (const auto& b : m.bodies) {
    std::string w = fmt::format("body '{}'", b.name);
    f(b.mass, w + " mass");
    vec(b.inertia, w + " inertia");
    if (b.inertia_products) vec(*b.inertia_products, w + " inertia_products");
    vec(b.translation, w + " translation");
    vec(b.rotation, w + " rotation");
    if (b.position) vec(*b.position, w + " position");
    for (const auto& p : b.points) vec(p.position, fmt::format("point '{}.{}'", b.name, p.name));
  }
  if (m.gravity) vec(*m.gravity, "[model] gravity");
  for (const auto& e : m.elements) {
    std::string w = fmt::format("element '{}'", e.name);
    if (auto s = std::get_if<Spring>(&e.kind)) {
      f(s->stiffness, w + " stiffness");
      opt(s->damping, w + " damping");
      opt(s->deflection, w + " deflection");
      if (s->law) {  // named as derive/force_laws.cpp reads them; the force needs e and e_dot (below)
        opt(s->law->clearance, w + " law clearance");
        for (size_t i = 0; i < s->law->coefficients.size(); ++i) f(s->law->coefficients[i], fmt::format("{} law coefficient of e^{}", w, i + 2));
        opt(s->law->bound, w + " law bound");
        opt(s->law->rebound, w + " law rebound");
      }
    } else if (auto b = std::get_if<Beam>(&e.kind)) {
      f(b->length, w + " length");
      f(b->EI, w + " EI");
      opt(b->JG, w + " JG");
      if (b->tip_displacement) vec(*b->tip_displacement, w + " tip_displacement");
      if (b->tip_rotation) vec(*b->tip_rotation, w + " tip_rotation");
    } else if (auto t = std::get_if<Torsion>(&e.kind)) {
      opt(t->stiffness, w + " stiffness");
      opt(t->JG, w + " JG");
      opt(t->length, w + " length");
      opt(t->damping, w + " damping");
      opt(t->twist, w + " twist");
    } else if (auto b2 = std::get_if<Beam2>(&e.kind)) {
      for (size_t i = 0; i < 4; ++i) f(b2->dofs[i], fmt::format("{} dofs[{}]", w, i));
      f(b2->length, w + " length");
      f(b2->EI, w + " EI");
      opt(b2->shear, w + " shear");
    }
  }
  for (const auto& l : m.loads) {
    std::string w = fmt::format("load '{}'", l.name);
    vec(l.force, w + " force");
    if (l.moment) vec(*l.moment, w + " moment");
    if (l.displacement) vec(*l.displacement, w + " displacement");
  }
}

void require_evaluable_items(const SymbolTable& symbols, const GiNaC::exmap& values) {
  const unsigned all = scope_parameters | scope_coordinates | scope_road_inputs | scope_load_inputs;
  for_each_item_expression(symbols.model(), [&](const ExprText& text, const std::string& what) {
    GiNaC::ex e;
    try {
      e = symbols.parse(text, all, what);
    } catch (const ModelError&) {
      return;  // reported by the stage that reads this item, with its own scope
    }
    evaluate_at(e, values, text, what);
  });
  // An expression law where the statics start: its tension and both slopes at e = 0, e_dot = 0.
  for (const auto& el : symbols.model().elements) {
    const Spring* s = std::get_if<Spring>(&el.kind);
    if (!s || !s->law || !s->law->force) continue;
    const ExprText& text = *s->law->force;
    std::string what = fmt::format("element '{}' law force", el.name);
    GiNaC::symbol e("e"), e_dot("e_dot");
    GiNaC::ex force;
    try {
      force = symbols.parse_with(text, scope_parameters, what, {{"e", e}, {"e_dot", e_dot}});
    } catch (const ModelError&) {
      continue;  // reported where the law is read (derive/force_laws.cpp)
    }
    GiNaC::exmap at = values;
    at[e] = 0;
    at[e_dot] = 0;
    const std::string reference = "the parameter values and the reference e = 0, e_dot = 0";
    law_expression_value(force, at, text, what, reference);
    law_expression_value(force.diff(e), at, text, "the slope in e of " + what, reference);
    law_expression_value(force.diff(e_dot), at, text, "the slope in e_dot of " + what, reference);
  }
}

double law_expression_value(const GiNaC::ex& e, const GiNaC::exmap& values, const ExprText& force, const std::string& what,
                            const std::string& at) {
  GiNaC::ex v = evaluate_at(e, values, force, what, at);
  std::optional<numeric> n;
  try {
    n = value_of(v);
  } catch (const Fault& f) {
    throw ModelError(force.loc, fmt::format("{} = '{}' cannot be evaluated at {}: {}", what, force.text, at, f.reason));
  }
  // evaluate_at has refused a number that is not finite and real; what is left is a symbol.
  if (!n) throw ModelError(force.loc, fmt::format("{} = '{}' is not a number at {}: it may use only parameters, e and e_dot", what, force.text, at));
  return n->to_double();
}

void require_possible_values(const SymbolTable& symbols, const GiNaC::exmap& values) {
  // The value of an item, or nothing when it does not parse or is not a real number (those
  // are reported by the stages that read and evaluate it).
  auto value = [&](const ExprText& x, const std::string& what) -> std::optional<double> {
    GiNaC::ex v;
    try {
      v = evaluate_at(symbols.parse(x, scope_parameters, what), values, x, what).evalf();
    } catch (const ModelError&) {
      return std::nullopt;
    }
    if (!GiNaC::is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_real()) return std::nullopt;
    return GiNaC::ex_to<numeric>(v).to_double();
  };
  auto stiffness = [&](const std::optional<ExprText>& x, const std::string& what, const char* meaning) {
    if (!x) return;
    std::optional<double> v = value(*x, what);
    if (v && *v < 0)
      throw ModelError(x->loc, fmt::format("{} '{}' is {:g} at the parameter values: a {} cannot be negative (zero is a hinge; "
                                           "`negative` exempts spring rates and dampings only)",
                                           what, x->text, *v, meaning));
  };
  for (const auto& e : symbols.model().elements) {
    std::string w = fmt::format("element '{}'", e.name);
    if (auto b = std::get_if<Beam>(&e.kind)) {
      stiffness(b->EI, w + " EI", "bending stiffness");
      stiffness(b->JG, w + " JG", "torsional stiffness");
    } else if (auto b2 = std::get_if<Beam2>(&e.kind)) {
      stiffness(b2->EI, w + " EI", "bending stiffness");
    } else if (auto t = std::get_if<Torsion>(&e.kind)) {
      stiffness(t->JG, w + " JG", "torsional stiffness");
      if (t->JG && t->length)
        if (std::optional<double> v = value(*t->length, w + " length"); v && !(*v > 0))
          throw ModelError(t->length->loc, fmt::format("{} length '{}' is {:g} at the parameter values: a torsion section (k = JG/length) "
                                                       "needs a positive length",
                                                       w, t->length->text, *v));
    } else if (auto s = std::get_if<Spring>(&e.kind); s && s->law && s->law->clearance) {
      const ExprText& c = *s->law->clearance;
      if (std::optional<double> v = value(c, w + " law clearance"); v && *v < 0)
        throw ModelError(c.loc, fmt::format("{} law clearance '{}' is {:g} at the parameter values: a gap's clearance cannot be negative "
                                            "(0 is a stop touching at the reference)",
                                            w, c.text, *v));
    }
  }
}

}  // namespace eomc
