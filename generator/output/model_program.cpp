// Compilation of a derivation's matrices into a runtime model program.
#include "output/model_program.hpp"

#include <fmt/format.h>

#include "derive/linear_form.hpp"
#include "derive/solve.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"
#include "output/program_compiler.hpp"

namespace eomc {

namespace {

rt::MatrixProgram compile_matrix(const GiNaC::matrix& m, const ProgramSymbols& vars, const SourceLoc& loc, const char* name) {
  rt::MatrixProgram p;
  p.rows = static_cast<int>(m.rows());
  p.cols = static_cast<int>(m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j)
      if (!m(i, j).is_zero())
        p.entries.push_back({static_cast<int>(i), static_cast<int>(j),
                             compile_expression(m(i, j), vars, loc, fmt::format("{}({}, {})", name, i + 1, j + 1))});
  return p;
}

}  // namespace

ProgramSymbols parameter_variables(const Derivation& d) {
  ProgramSymbols vars;
  vars.allowed = "the model's parameters";
  for (const auto& par : d.model->parameters) vars.variables[d.symbols->named(par.name)] = static_cast<int>(vars.variables.size());
  for (const auto& dp : d.model->derived) vars.variables[d.symbols->named(dp.name)] = static_cast<int>(vars.variables.size());
  return vars;
}

namespace {

// The program of one of the derivation's systems: the linear one, or the routes' own with the
// weight and the tensions as load columns.
rt::ModelProgram program_of(const Derivation& d, const LinearSystem& L, const NewtonEulerResult& newton) {
  const Model& m = *d.model;
  const SymbolTable& s = *d.symbols;
  const SourceLoc loc{m.file, 0, 0};
  rt::ModelProgram p;
  p.name = m.name;
  ProgramSymbols vars;
  vars.allowed = "the model's parameters";
  GiNaC::exmap values = s.parameter_values();
  for (const auto& par : m.parameters) {
    vars.variables[s.named(par.name)] = static_cast<int>(vars.variables.size());
    p.parameters.push_back(par.name);
    p.defaults.push_back(to_double(values.at(s.named(par.name))));
  }
  for (const auto& dp : m.derived) {
    p.derived.push_back(compile_expression(s.derived_definitions().at(s.named(dp.name)), vars, dp.expr.loc,
                                           fmt::format("derived parameter '{}'", dp.name)));
    vars.variables[s.named(dp.name)] = static_cast<int>(vars.variables.size());
  }
  for (size_t i = 0; i < m.coordinates.size(); ++i)
    (m.coordinates[i].massless ? p.condensed : p.dynamic).push_back(static_cast<int>(i));
  p.M = compile_matrix(L.M, vars, loc, "M");
  p.C = compile_matrix(L.C, vars, loc, "C");
  p.K = compile_matrix(L.K, vars, loc, "K");
  p.B_road = compile_matrix(L.B_road, vars, loc, "B_y");
  p.B_road_rate = compile_matrix(L.B_road_rate, vars, loc, "B_ydot");
  p.B_load = compile_matrix(L.B_load, vars, loc, "B_F");
  if (newton.full_system) {
    p.E = compile_matrix(newton.interactions.E.dense(), vars, loc, "E");
    p.H = compile_matrix(newton.interactions.H.dense(), vars, loc, "H");
    p.n_outputs = static_cast<int>(newton.interactions.n_interactions);
    p.output_names.assign(newton.interactions.unknowns.begin(), newton.interactions.unknowns.begin() + p.n_outputs);
  }
  p.coordinate_names = d.solved.coordinates;
  for (const auto& y : s.road_names()) p.input_names.push_back(y);
  for (const auto& y : s.road_names()) p.input_names.push_back(y + "_dot");
  for (size_t k = 0; k < L.load_inputs.size(); ++k) p.input_names.push_back(L.load_inputs[k]);
  return p;
}

}  // namespace

rt::ModelProgram compile_model_program(const Derivation& d) { return program_of(d, d.lagrange, d.newton); }

rt::NonlinearProgram compile_nonlinear_program(const Derivation& d) {
  if (!d.nonlinear) internal_bug("compile_nonlinear_program on a linear model");
  const SymbolTable& s = *d.symbols;
  rt::NonlinearProgram p;
  p.linear = program_of(d, d.nonlinear->lagrange, d.nonlinear->newton);
  p.n_inputs = static_cast<int>(2 * s.road().size() + s.n_load_inputs());
  p.gravity = s.has_gravity();
  const ProgramSymbols vars = parameter_variables(d);
  const size_t m = d.nonlinear->elements.size();
  GiNaC::matrix G(static_cast<unsigned>(m), static_cast<unsigned>(s.n_coordinates())), H(static_cast<unsigned>(m), static_cast<unsigned>(s.road().size()));
  for (size_t k = 0; k < m; ++k) {
    const NonlinearElement& el = d.nonlinear->elements[k];
    auto program = [&](const GiNaC::ex& e, const char* what) {
      return compile_expression(e, vars, el.loc, fmt::format("element '{}' {}", el.name, what));
    };
    rt::LawProgram l;
    l.name = el.name;
    l.kind = el.kind;
    if (el.spring->law) {
      l.compression_side = el.spring->law->compression_side;
      l.tension_side = el.spring->law->tension_side;
    }
    l.k = program(el.k, "stiffness");
    l.c = program(el.c, "damping");
    if (el.kind == rt::ForceLaw::Kind::gap) l.clearance = program(el.clearance, "clearance");
    if (el.kind == rt::ForceLaw::Kind::asymmetric_damping) {
      l.bound = program(el.bound, "bound damping");
      l.rebound = program(el.rebound, "rebound damping");
    }
    for (const auto& a : el.coefficients) l.coefficients.push_back(program(a, "coefficient"));
    if (el.kind == rt::ForceLaw::Kind::expression) {
      ProgramSymbols ve = vars;
      ve.allowed = "the model's parameters, e and e_dot";
      int nv = static_cast<int>(ve.variables.size());
      ve.variables[el.e] = nv;
      ve.variables[el.e_dot] = nv + 1;
      const SourceLoc at = el.spring->law->force->loc;
      l.force = compile_expression(el.force, ve, at, fmt::format("element '{}' force law", el.name));
      l.d_de = compile_expression(el.force.diff(el.e), ve, at, fmt::format("element '{}' force law, d/de", el.name));
      l.d_dedot = compile_expression(el.force.diff(el.e_dot), ve, at, fmt::format("element '{}' force law, d/de_dot", el.name));
    }
    l.switched_by = el.switched_by;
    p.laws.push_back(std::move(l));
    for (size_t i = 0; i < s.n_coordinates(); ++i) G(static_cast<unsigned>(k), static_cast<unsigned>(i)) = linear_coefficient(el.elongation, s.x(i));
    for (size_t i = 0; i < s.road().size(); ++i) H(static_cast<unsigned>(k), static_cast<unsigned>(i)) = linear_coefficient(el.elongation, s.road()[i]);
  }
  p.G = compile_matrix(G, vars, {d.model->file, 0, 0}, "elongation");
  p.H = compile_matrix(H, vars, {d.model->file, 0, 0}, "elongation by road input");
  return p;
}

}  // namespace eomc
