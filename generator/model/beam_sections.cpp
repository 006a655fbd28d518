// Beam cross-sections at the parameter values, with located errors for impossible ones.
#include "model/beam_sections.hpp"

#include <fmt/format.h>

#include "model/evaluate.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"

namespace eomc {

namespace {

double positive_value(const SymbolTable& symbols, const GiNaC::exmap& values, const ExprText& x, const std::string& what) {
  GiNaC::ex v = evaluate_at(symbols.parse(x, scope_parameters, what), values, x, what).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    throw ModelError(x.loc, fmt::format("{} '{}' does not evaluate to a real number", what, x.text));
  double d = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  if (!(d > 0)) throw ModelError(x.loc, fmt::format("{} '{}' is {:g} at the parameter values: it must be positive", what, x.text, d));
  return d;
}

}  // namespace

rt::SectionProperties evaluate_beam_section(const SymbolTable& symbols, const GiNaC::exmap& values, const Element& e,
                                            const BeamSection& s) {
  const std::string w = fmt::format("element '{}' section", e.name);
  if (s.tube) {
    double D = positive_value(symbols, values, *s.outer_diameter, w + " outer_diameter");
    double t = positive_value(symbols, values, *s.wall, w + " wall");
    if (t > D / 2)
      throw ModelError(s.wall->loc, fmt::format("{} wall '{}' is {:g} at the parameter values: beyond the outer radius {:g} (outer_diameter "
                                                "'{}'; a solid bar has wall = outer_diameter/2)",
                                                w, s.wall->text, t, D / 2, s.outer_diameter->text));
    return rt::tube_section(D, t);
  }
  rt::SectionProperties p;
  p.I = positive_value(symbols, values, *s.I, w + " I");
  p.J = positive_value(symbols, values, *s.J, w + " J");
  p.c = positive_value(symbols, values, *s.c, w + " c");
  if (s.area) p.area = positive_value(symbols, values, *s.area, w + " area");
  return p;
}

void require_valid_beam_sections(const SymbolTable& symbols, const GiNaC::exmap& values) {
  for (const auto& e : symbols.model().elements)
    if (auto b = std::get_if<Beam>(&e.kind); b && b->section) evaluate_beam_section(symbols, values, e, *b->section);
}

}  // namespace eomc
