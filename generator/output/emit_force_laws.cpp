// Emission of a model with gravity or force laws: its routes' own system (the weight and every
// spring's tension as the last load inputs) as the emitted System, unrolled and sparse as any
// linear solver, and NonlinearSystem: System closed by the laws (rt::ForceLawModel), whose
// programs are emitted as tables. The generated code still depends only on the runtime.
#include "output/emit_force_laws.hpp"

#include <utility>

#include <fmt/format.h>

#include "derive/solve.hpp"
#include "model/model_error.hpp"
#include "output/model_program.hpp"

namespace eomc {

namespace {

const char* kind_name(rt::ForceLaw::Kind k) {
  switch (k) {
    case rt::ForceLaw::Kind::linear: return "linear";
    case rt::ForceLaw::Kind::contact: return "contact";
    case rt::ForceLaw::Kind::gap: return "gap";
    case rt::ForceLaw::Kind::progressive: return "progressive";
    case rt::ForceLaw::Kind::asymmetric_damping: return "asymmetric_damping";
    case rt::ForceLaw::Kind::expression: return "expression";
  }
  internal_bug("unknown law kind");
}


std::string program(const rt::ExpressionProgram& p) {
  std::string out = "P({";
  for (size_t i = 0; i < p.code.size(); ++i)
    out += (i ? ", " : "") + emitted_instruction(p.code[i]);
  return out + fmt::format("}}, {})", p.max_depth);
}

std::string matrix(const char* target, const rt::MatrixProgram& m) {
  std::string out = fmt::format("  {}.rows = {};\n  {}.cols = {};\n", target, m.rows, target, m.cols);
  for (const auto& e : m.entries) out += fmt::format("  {}.entries.push_back({{{}, {}, {}}});\n", target, e.row, e.col, program(e.value));
  return out;
}

}  // namespace

std::vector<EmittedFile> emit_nonlinear_model(const Derivation& d, const std::string& banner_path, const std::string& model_bytes) {
  if (!d.nonlinear) internal_bug("emit_nonlinear_model on a linear model");
  const rt::NonlinearProgram np = compile_nonlinear_program(d);
  // The routes' own system (weight and tensions as load columns), solved without the fold into
  // the equilibrium's tangents.
  const SolvedSystem routes_solved = solve_accelerations(d.nonlinear->lagrange, *d.model, d.symbols->parameter_values());
  std::vector<EmittedFile> files = emit_model(EmittedSystem{d.model.get(), d.symbols.get(), d.nonlinear->lagrange, d.nonlinear->newton, routes_solved},
                                              banner_path, model_bytes);
  const std::string& ns = d.model->name;
  std::string& h = files[0].text;
  std::string& c = files[1].text;
  h += fmt::format(R"(
#include <memory>

#include "eomc/force_law_model.hpp"

namespace eomc::generated::{0} {{

// The model closed by its force laws: System (its inputs go on past [y; y'; F] with the weight
// and the springs' tensions) with the tensions from the laws, the exact Jacobian and the
// switching functions of the contacts (rt::NonlinearModel).
std::shared_ptr<const eomc::rt::NonlinearProgram> nonlinear_program();

class NonlinearSystem : public eomc::rt::ForceLawModel {{
 public:
  NonlinearSystem() : eomc::rt::ForceLawModel(std::make_shared<System>(), nonlinear_program()) {{}}
}};

}}  // namespace eomc::generated::{0}

extern "C" eomc::rt::NonlinearModel* eomc_create_nonlinear_{0}();
)",
                   ns);
  std::string t = fmt::format("\nnamespace eomc::generated::{} {{\n\nnamespace {{\n\nusing eomc::rt::Op;\n\n", ns);
  t += "eomc::rt::ExpressionProgram P(std::vector<eomc::rt::Instruction> code, int depth) {\n"
       "  eomc::rt::ExpressionProgram p;\n  p.code = std::move(code);\n  p.max_depth = depth;\n  return p;\n}\n\n";
  t += "std::shared_ptr<const eomc::rt::NonlinearProgram> build() {\n  auto np = std::make_shared<eomc::rt::NonlinearProgram>();\n";
  t += "  eomc::rt::ModelProgram& linear = np->linear;\n";
  t += fmt::format("  linear.name = {};\n", emitted_string_literal(np.linear.name));
  for (size_t i = 0; i < np.linear.parameters.size(); ++i)
    t += fmt::format("  linear.parameters.push_back({});\n  linear.defaults.push_back({:.17g});\n", emitted_string_literal(np.linear.parameters[i]),
                     np.linear.defaults[i]);
  for (const auto& dp : np.linear.derived) t += fmt::format("  linear.derived.push_back({});\n", program(dp));
  for (int i : np.linear.dynamic) t += fmt::format("  linear.dynamic.push_back({});\n", i);
  for (int i : np.linear.condensed) t += fmt::format("  linear.condensed.push_back({});\n", i);
  t += fmt::format("  np->n_inputs = {};\n  np->gravity = {};\n", np.n_inputs, np.gravity ? "true" : "false");
  for (const auto& l : np.laws) {
    t += "  {\n    eomc::rt::LawProgram l;\n";
    t += fmt::format("    l.name = {};\n    l.kind = eomc::rt::ForceLaw::Kind::{};\n", emitted_string_literal(l.name), kind_name(l.kind));
    t += fmt::format("    l.compression_side = {};\n    l.tension_side = {};\n    l.switched_by = {};\n", l.compression_side ? "true" : "false",
                     l.tension_side ? "true" : "false", l.switched_by);
    for (auto [name, prog] : {std::pair{"k", &l.k}, std::pair{"c", &l.c}, std::pair{"clearance", &l.clearance}, std::pair{"bound", &l.bound},
                              std::pair{"rebound", &l.rebound}, std::pair{"force", &l.force}, std::pair{"d_de", &l.d_de},
                              std::pair{"d_dedot", &l.d_dedot}})
      if (!prog->code.empty()) t += fmt::format("    l.{} = {};\n", name, program(*prog));
    for (const auto& a : l.coefficients) t += fmt::format("    l.coefficients.push_back({});\n", program(a));
    t += "    np->laws.push_back(std::move(l));\n  }\n";
  }
  t += matrix("np->G", np.G);
  t += matrix("np->H", np.H);
  t += "  return np;\n}\n\n}  // namespace\n\n";
  t += "std::shared_ptr<const eomc::rt::NonlinearProgram> nonlinear_program() {\n  static const auto program = build();\n  return program;\n}\n\n";
  t += fmt::format("}}  // namespace eomc::generated::{0}\n\neomc::rt::NonlinearModel* eomc_create_nonlinear_{0}() {{ return new eomc::generated::{0}::NonlinearSystem(); }}\n", ns);
  c += t;
  return files;
}

}  // namespace eomc
