// Printed large-motion equations.
#include "output/print_multibody.hpp"

#include <sstream>

#include <fmt/format.h>

#include "output/canonical_order.hpp"
#include "output/print_equations.hpp"

namespace eomc {

namespace {

// In canonical order (canonical_order.hpp): the same text in every process, whatever GiNaC's
// hash order there.
std::string text(const TrigForms& trig, const GiNaC::ex& e) { return canonical_text(trig.to_sc(e)); }

std::string tex(const TrigForms& trig, const GiNaC::ex& e) { return canonical_latex(trig.to_sc(e)); }

std::string angle_legend(const MultibodyDerivation& d) {
  std::string out;
  const auto& names = d.equations.coordinate_names;
  for (size_t i = 0; i < names.size(); ++i)
    if (d.equations.is_angle[i]) out += fmt::format("{}s_{} = sin {}, c_{} = cos {}", out.empty() ? "" : "; ", names[i], names[i], names[i], names[i]);
  return out;
}

}  // namespace

std::string multibody_listing(const Model& model, const MultibodyDerivation& d) {
  const MultibodyEquations& eq = d.equations;
  const TrigForms& trig = *d.trig;
  std::string out = fmt::format("{}: M(q) q'' = f(q, q', t), {} coordinates ({})\n", model.name, eq.q.size(), fmt::join(eq.coordinate_names, ", "));
  std::string legend = angle_legend(d);
  if (!legend.empty()) out += "  " + legend + "\n";
  out += "\n";
  const unsigned n = eq.M.rows();
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i; j < n; ++j)
      if (!eq.M(i, j).is_zero()) out += fmt::format("M[{},{}] = {}\n", eq.coordinate_names[i], eq.coordinate_names[j], text(trig, eq.M(i, j)));
  out += "(M is symmetric: the entries below the diagonal are those above)\n\n";
  for (unsigned i = 0; i < n; ++i) out += fmt::format("f[{}] = {}\n", eq.coordinate_names[i], text(trig, eq.f(i, 0)));
  return out;
}

std::string multibody_latex(const Model& model, const MultibodyDerivation& d) {
  const MultibodyEquations& eq = d.equations;
  const TrigForms& trig = *d.trig;
  std::string out = fmt::format("% {}: M(q) \\ddot q = f(q, \\dot q, t); {}\n\\begin{{aligned}}\n", model.name, angle_legend(d));
  const unsigned n = eq.M.rows();
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i; j < n; ++j)
      if (!eq.M(i, j).is_zero()) out += fmt::format("M_{{{}{}}} &= {} \\\\\n", i + 1, j + 1, tex(trig, eq.M(i, j)));
  for (unsigned i = 0; i < n; ++i) out += fmt::format("f_{{{}}} &= {}{}\n", i + 1, tex(trig, eq.f(i, 0)), i + 1 < n ? " \\\\" : "");
  return out + "\\end{aligned}\n";
}

std::string multibody_markdown(const Model& model, const MultibodyDerivation& d) {
  const MultibodyEquations& eq = d.equations;
  const TrigForms& trig = *d.trig;
  std::string out = fmt::format("## {}: M(q) q'' = f(q, q', t)\n\n{}\n\n| entry | expression |\n|---|---|\n", model.name, angle_legend(d));
  const unsigned n = eq.M.rows();
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i; j < n; ++j)
      if (!eq.M(i, j).is_zero()) out += fmt::format("| M[{},{}] | `{}` |\n", eq.coordinate_names[i], eq.coordinate_names[j], text(trig, eq.M(i, j)));
  for (unsigned i = 0; i < n; ++i) out += fmt::format("| f[{}] | `{}` |\n", eq.coordinate_names[i], text(trig, eq.f(i, 0)));
  return out;
}

std::string multibody_json(const Model& model, const MultibodyDerivation& d) {
  const MultibodyEquations& eq = d.equations;
  const TrigForms& trig = *d.trig;
  const unsigned n = eq.M.rows();
  std::string out = fmt::format("{{\n  \"model\": {},\n  \"motion\": \"large\",\n  \"coordinates\": {},\n  \"inputs\": {},\n  \"angles\": [",
                                json_string(model.name), json_names(eq.coordinate_names), json_names(eq.input_names));
  bool first = true;
  for (size_t i = 0; i < n; ++i)
    if (eq.is_angle[i]) out += fmt::format("{}{}", std::exchange(first, false) ? "" : ", ", json_string(eq.coordinate_names[i]));
  out += "],\n  \"M\": [\n";
  for (unsigned i = 0; i < n; ++i) {
    out += "    [";
    for (unsigned j = 0; j < n; ++j) out += fmt::format("{}{}", j ? ", " : "", json_string(text(trig, eq.M(i, j))));
    out += i + 1 < n ? "],\n" : "]\n";
  }
  out += "  ],\n  \"f\": [";
  for (unsigned i = 0; i < n; ++i) out += fmt::format("{}{}", i ? ", " : "", json_string(text(trig, eq.f(i, 0))));
  return out + "]\n}\n";
}

}  // namespace eomc
