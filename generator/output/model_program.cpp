// Compilation of a derivation's matrices into a runtime model program.
#include "output/model_program.hpp"

#include <fmt/format.h>

#include "derive/solve.hpp"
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

rt::ModelProgram compile_model_program(const Derivation& d) {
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
  const LinearSystem& L = d.lagrange;
  p.M = compile_matrix(L.M, vars, loc, "M");
  p.C = compile_matrix(L.C, vars, loc, "C");
  p.K = compile_matrix(L.K, vars, loc, "K");
  p.B_road = compile_matrix(L.B_road, vars, loc, "B_y");
  p.B_road_rate = compile_matrix(L.B_road_rate, vars, loc, "B_ydot");
  p.B_load = compile_matrix(L.B_load, vars, loc, "B_F");
  if (d.newton.full_system) {
    p.E = compile_matrix(d.newton.interactions.E.dense(), vars, loc, "E");
    p.H = compile_matrix(d.newton.interactions.H.dense(), vars, loc, "H");
    p.n_outputs = static_cast<int>(d.newton.interactions.n_interactions);
    p.output_names.assign(d.newton.interactions.unknowns.begin(), d.newton.interactions.unknowns.begin() + p.n_outputs);
  }
  p.coordinate_names = d.solved.coordinates;
  for (const auto& y : s.road_names()) p.input_names.push_back(y);
  for (const auto& y : s.road_names()) p.input_names.push_back(y + "_dot");
  for (const auto& f : s.load_names()) p.input_names.push_back(f);
  return p;
}

}  // namespace eomc
