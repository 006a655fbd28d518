// Emission of large-motion solvers: each tape section printed as straight-line C++.
#include "output/emit_multibody.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "model/model_error.hpp"
#include "output/multibody_program.hpp"

namespace eomc {

namespace {

using rt::TapeOp;

bool is_keyword(const std::string& s) {
  static const std::set<std::string> keywords = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char", "char8_t",
      "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit", "const_cast", "continue",
      "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit",
      "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new",
      "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register",
      "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
      "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned",
      "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
  return keywords.count(s) > 0;
}

void require_identifier(const std::string& s, const std::string& what, const std::string& model) {
  static const std::regex ident("^[A-Za-z][A-Za-z0-9_]{0,63}$");
  if (!std::regex_match(s, ident) || is_keyword(s))
    throw ModelError({model, 0, 0}, fmt::format("{} '{}' is not a plain C++ identifier (or is a keyword); eomc refuses to emit it", what, s));
}

// A double as a C++ literal that reads back to the same value (fmt's shortest round trip).
std::string literal(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return v < 0 ? "(" + s + ")" : s;
}

// What a tape's variables are called in the emitted code.
using Names = std::vector<std::string>;

// Prints tape slots as `const double vK = ...;` lines. Slots below hoist_end read only
// parameters: parameters_changed() computes the ones the other functions use into members k_[j]
// (`hoisted`), which those functions read; variables and constants are printed inline.
struct Printer {
  const rt::ExpressionTape& tape;
  const Names& variables;
  int hoist_end = 0;
  std::map<int, int> hoisted;  // slot -> index in k_

  bool inline_slot(int s) const {
    const TapeOp op = tape.code[static_cast<size_t>(s)].op;
    return op == TapeOp::constant || op == TapeOp::variable;
  }
  // The slots that `roots` need, in slot order; in a function that is not the hoisting one, a
  // hoisted slot is a leaf (and recorded in `uses`).
  std::vector<char> needed(const std::vector<int>& roots, bool hoisting, std::set<int>* uses) const {
    std::vector<char> need(static_cast<size_t>(tape.n_slots()), 0);
    for (int r : roots) need[static_cast<size_t>(r)] = 1;
    for (int i = tape.n_slots() - 1; i >= 0; --i) {
      if (!need[static_cast<size_t>(i)] || inline_slot(i)) continue;
      if (!hoisting && i < hoist_end) {
        if (uses) uses->insert(i);
        continue;
      }
      const rt::TapeInstruction& in = tape.code[static_cast<size_t>(i)];
      const int arity = rt::tape_op_arity(in.op);
      if (arity >= 1) need[static_cast<size_t>(in.a)] = 1;
      if (arity == 2 && in.op != TapeOp::ipow) need[static_cast<size_t>(in.b)] = 1;
    }
    return need;
  }
  std::string ref(int s, bool hoisting) const {
    const rt::TapeInstruction& in = tape.code[static_cast<size_t>(s)];
    if (in.op == TapeOp::constant) return literal(in.value);
    if (in.op == TapeOp::variable) return variables[static_cast<size_t>(in.a)];
    if (!hoisting && s < hoist_end) return fmt::format("k_[{}]", hoisted.at(s));
    return fmt::format("v{}", s);
  }
  // The code computing `roots` and assigning targets[k] = roots[k].
  std::string code(const std::vector<int>& roots, const std::vector<std::string>& targets, bool hoisting) const {
    const std::vector<char> need = needed(roots, hoisting, nullptr);
    std::string out;
    for (int i = 0; i < tape.n_slots(); ++i) {
      if (!need[static_cast<size_t>(i)] || inline_slot(i) || (!hoisting && i < hoist_end)) continue;
      const rt::TapeInstruction& in = tape.code[static_cast<size_t>(i)];
      const std::string a = rt::tape_op_arity(in.op) >= 1 ? ref(in.a, hoisting) : "";
      const std::string b = rt::tape_op_arity(in.op) == 2 && in.op != TapeOp::ipow ? ref(in.b, hoisting) : "";
      std::string e;
      switch (in.op) {
        case TapeOp::constant:
        case TapeOp::variable: continue;
        case TapeOp::add: e = a + " + " + b; break;
        case TapeOp::sub: e = a + " - " + b; break;
        case TapeOp::mul: e = a + " * " + b; break;
        case TapeOp::div: e = a + " / " + b; break;
        case TapeOp::neg: e = "-" + a; break;
        case TapeOp::ipow: e = fmt::format("integer_power({}, {})", a, in.b); break;
        case TapeOp::pow: e = fmt::format("std::pow({}, {})", a, b); break;
        case TapeOp::atan2: e = fmt::format("std::atan2({}, {})", a, b); break;
        case TapeOp::abs: e = fmt::format("std::fabs({})", a); break;
        default: e = fmt::format("std::{}({})", rt::tape_op_name(in.op), a); break;
      }
      out += fmt::format("  const double v{} = {};\n", i, e);
    }
    for (size_t k = 0; k < roots.size(); ++k) out += fmt::format("  {} = {};\n", targets[k], ref(roots[k], hoisting));
    return out;
  }
};

// The slots of outputs [first, last).
std::vector<int> output_slots(const rt::ExpressionTape& tape, int first, int last) {
  std::vector<int> s;
  for (int k = first; k < last; ++k) s.push_back(tape.outputs[static_cast<size_t>(k)]);
  return s;
}

std::string constant_name(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  return out;
}

}  // namespace

std::vector<EmittedFile> emit_multibody(const MultibodyEquations& eq, const std::string& banner_path, const std::string& model_bytes) {
  return emit_multibody(multibody_program(eq), banner_path, model_bytes);
}

std::vector<EmittedFile> emit_multibody(const rt::MultibodyProgram& p, const std::string& banner_path, const std::string& model_bytes) {
  const std::string& ns = p.name;
  require_identifier(ns, "model name", ns);
  for (const auto& s : p.parameters) require_identifier(s, "parameter name", ns);
  for (const auto& s : p.derived_names) require_identifier(s, "derived parameter name", ns);
  for (const auto& s : p.coordinates) require_identifier(s, "coordinate name", ns);
  for (const auto& s : p.inputs) require_identifier(s, "input name", ns);
  const int n = p.n(), ni = static_cast<int>(p.inputs.size()), no = static_cast<int>(p.outputs.size());
  const int nm = n * (n + 1) / 2;
  const std::string banner = fmt::format("// generated by eomc from {}, model hash fnv1a64:{}, do not edit.\n", banner_path, fnv1a64(model_bytes));

  // ---- header
  std::string h = banner;
  h += fmt::format("// {}: a large-motion solver, M(q) q'' = f(t, q, q', u), with {} coordinates, {} inputs, {} outputs.\n", ns, n, ni, no);
  h += "#pragma once\n\n#include <memory>\n\n#include \"eomc/multibody_model.hpp\"\n\n";
  h += fmt::format("namespace eomc::generated::{} {{\n\n", ns);
  h += fmt::format("constexpr int n_coordinates = {};\nconstexpr int n_states = {};\nconstexpr int n_inputs = {};\nconstexpr int n_outputs = {};\n\n", n,
                   2 * n, ni, no);
  h += "// The state x = [q; q'].\n";
  for (int i = 0; i < n; ++i) h += fmt::format("constexpr int state_{} = {};\n", p.coordinates[static_cast<size_t>(i)], i);
  for (int i = 0; i < n; ++i) h += fmt::format("constexpr int state_{}_dot = {};\n", p.coordinates[static_cast<size_t>(i)], n + i);
  if (ni) h += "\n";
  for (int i = 0; i < ni; ++i) h += fmt::format("constexpr int input_{} = {};\n", p.inputs[static_cast<size_t>(i)], i);
  if (no) h += "\n";
  std::set<std::string> used;
  for (int k = 0; k < no; ++k) {
    std::string c = "output_" + constant_name(p.outputs[static_cast<size_t>(k)]);
    if (!used.insert(c).second) c += fmt::format("_{}", k), used.insert(c);
    h += fmt::format("constexpr int {} = {};  // {}\n", c, k, emitted_string_literal(p.outputs[static_cast<size_t>(k)]));
  }
  h += "\n// The plain parameters, the model's values as defaults.\nstruct Params {\n";
  for (size_t i = 0; i < p.parameters.size(); ++i) h += fmt::format("  double {} = {};\n", p.parameters[i], literal(p.defaults[i]));
  h += "};\n\n";
  h += "// The derived parameters, recomputed whenever a plain one changes.\nstruct Derived {\n";
  for (const auto& d : p.derived_names) h += fmt::format("  double {} = 0;\n", d);
  h += "};\n\n";
  h += "// Names and defaults (the code is MultibodySystem's own).\nstd::shared_ptr<const eomc::rt::MultibodyProgram> multibody_program();\n\n";
  h += R"(class MultibodySystem : public eomc::rt::MultibodyModel {
 public:
  explicit MultibodySystem(const Params& p = Params{});
  void set_params(const Params& p);
  const Params& params() const { return p_; }
  const Derived& derived() const { return d_; }

 protected:
  void evaluate_dynamics(double t, const double* q, const double* qd, const double* u, double* M, double* f) const override;
  void evaluate_outputs(double t, const double* q, const double* qd, const double* u, const double* qdd, double* out) const override;
  void evaluate_partials(double t, const double* q, const double* qd, const double* u, const double* qdd, double* dr_dq,
                         double* dr_dqd) const override;
  void parameters_changed() override;

 private:
  Params p_;
  Derived d_;
  double k_[@K@] = {};  // parameter-only subexpressions, set by parameters_changed()
};

)";
  h += fmt::format("}}  // namespace eomc::generated::{0}\n\nextern \"C\" eomc::rt::MultibodyModel* eomc_create_multibody_{0}();\n", ns);

  // ---- source
  std::string c = banner;
  c += fmt::format("#include \"{}_multibody.hpp\"\n\n#include <cmath>\n\nnamespace eomc::generated::{} {{\n\n", ns, ns);
  c += "namespace {\n\n[[maybe_unused]] double integer_power(double x, int n) {\n"
       "  unsigned m = n < 0 ? static_cast<unsigned>(-static_cast<long>(n)) : static_cast<unsigned>(n);\n"
       "  double r = 1, b = x;\n  while (m) {\n    if (m & 1u) r *= b;\n    b *= b;\n    m >>= 1;\n  }\n"
       "  return n < 0 ? 1.0 / r : r;\n}\n\n}  // namespace\n\n";
  c += "std::shared_ptr<const eomc::rt::MultibodyProgram> multibody_program() {\n  static const auto program = [] {\n";
  c += "    auto p = std::make_shared<eomc::rt::MultibodyProgram>();\n";
  c += fmt::format("    p->name = {};\n", emitted_string_literal(ns));
  auto list = [&](const char* field, const std::vector<std::string>& v) {
    std::string s = fmt::format("    p->{} = {{", field);
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + emitted_string_literal(v[i]);
    return s + "};\n";
  };
  c += list("coordinates", p.coordinates) + list("inputs", p.inputs) + list("outputs", p.outputs) + list("parameters", p.parameters) +
       list("derived_names", p.derived_names);
  c += "    p->defaults = {";
  for (size_t i = 0; i < p.defaults.size(); ++i) c += (i ? ", " : "") + literal(p.defaults[i]);
  c += "};\n    return p;\n  }();\n  return program;\n}\n\n";
  c += "MultibodySystem::MultibodySystem(const Params& p) : eomc::rt::MultibodyModel(multibody_program(), Emitted{}) { set_params(p); }\n\n";
  c += "void MultibodySystem::set_params(const Params& p) {\n  values_ = {";
  for (size_t i = 0; i < p.parameters.size(); ++i) c += (i ? ", " : "") + std::string("p.") + p.parameters[i];
  c += "};\n  parameters_changed();\n}\n\n";

  // The derived parameters: their tape reads the plain ones.
  Names plain;
  for (const auto& s : p.parameters) plain.push_back("p_." + s);
  c += "void MultibodySystem::parameters_changed() {\n";
  for (size_t i = 0; i < p.parameters.size(); ++i) c += fmt::format("  p_.{} = values_[{}];\n", p.parameters[i], i);
  {
    std::vector<std::string> targets;
    for (const auto& d : p.derived_names) targets.push_back("d_." + d);
    const Printer derived{p.derived, plain, 0, {}};
    c += derived.code(output_slots(p.derived, 0, static_cast<int>(targets.size())), targets, true);
    for (size_t k = 0; k < targets.size(); ++k) c += fmt::format("  derived_[{}] = {};\n", k, targets[k]);
  }

  Names vars = plain;
  for (const auto& d : p.derived_names) vars.push_back("d_." + d);
  vars.push_back("t");
  for (int i = 0; i < n; ++i) vars.push_back(fmt::format("q[{}]", i));
  for (int i = 0; i < n; ++i) vars.push_back(fmt::format("qd[{}]", i));
  for (int i = 0; i < ni; ++i) vars.push_back(fmt::format("u[{}]", i));
  for (int i = 0; i < n; ++i) vars.push_back(fmt::format("qdd[{}]", i));
  const char* args = "[[maybe_unused]] double t, [[maybe_unused]] const double* q, [[maybe_unused]] const double* qd,\n"
                     "    [[maybe_unused]] const double* u";
  Printer pr{p.dynamics, vars, p.dynamics.section_end(0), {}};
  const int first_partial = nm + n + no;
  const std::vector<int> dynamics = output_slots(p.dynamics, 0, nm + n), outputs = output_slots(p.dynamics, nm + n, first_partial),
                         partials = output_slots(p.dynamics, first_partial, first_partial + 2 * n * n);
  // The parameter-only slots the three functions read, as members k_[j] (slot order).
  std::set<int> uses;
  for (const auto* roots : {&dynamics, &outputs, &partials}) pr.needed(*roots, false, &uses);
  std::vector<int> hoisted_roots;
  std::vector<std::string> hoisted_targets;
  for (int s : uses) {
    pr.hoisted[s] = static_cast<int>(hoisted_roots.size());
    hoisted_targets.push_back(fmt::format("k_[{}]", hoisted_roots.size()));
    hoisted_roots.push_back(s);
  }
  c += "  // What the dynamics read of the parameters alone.\n" + pr.code(hoisted_roots, hoisted_targets, true) + "}\n\n";
  {
    std::vector<std::string> targets;
    for (int k = 0; k < nm; ++k) targets.push_back(fmt::format("M[{}]", k));
    for (int i = 0; i < n; ++i) targets.push_back(fmt::format("f[{}]", i));
    c += fmt::format("// M's lower triangle, row by row, and f.\nvoid MultibodySystem::evaluate_dynamics({}, double* M, double* f) const {{\n", args);
    c += pr.code(dynamics, targets, false) + "}\n\n";
  }
  {
    std::vector<std::string> targets;
    for (int k = 0; k < no; ++k) targets.push_back(fmt::format("out[{}]", k));
    c += fmt::format("void MultibodySystem::evaluate_outputs({}, [[maybe_unused]] const double* qdd, [[maybe_unused]] double* out) const {{\n", args);
    c += pr.code(outputs, targets, false) + "}\n\n";
  }
  {
    std::vector<std::string> targets;
    for (int k = 0; k < n * n; ++k) targets.push_back(fmt::format("dr_dq[{}]", k));
    for (int k = 0; k < n * n; ++k) targets.push_back(fmt::format("dr_dqd[{}]", k));
    const std::string signature = fmt::format("{}, [[maybe_unused]] const double* qdd, [[maybe_unused]] double* dr_dq,\n    [[maybe_unused]] double* dr_dqd", args);
    // A large model's partials in pieces of their own (each recomputes the subexpressions it
    // needs): one function of 2 n^2 outputs takes the compiler minutes and gigabytes at n = 80,
    // and the Jacobian is asked for far less often than the rhs.
    const size_t piece = 256;
    if (partials.size() <= 2 * piece) {
      c += fmt::format("// dr/dq and dr/dq' of r = M(q) q'' - f, column-major.\nvoid MultibodySystem::evaluate_partials({}) const {{\n", signature);
      c += pr.code(partials, targets, false) + "}\n\n";
    } else {
      c += "namespace {\n\n";
      size_t pieces = 0;
      for (size_t first = 0; first < partials.size(); first += piece, ++pieces) {
        const size_t last = std::min(partials.size(), first + piece);
        c += fmt::format("void partials_{}([[maybe_unused]] const Params& p_, [[maybe_unused]] const Derived& d_, [[maybe_unused]] const double* k_,\n    {}) {{\n",
                         pieces, signature);
        c += pr.code(std::vector<int>(partials.begin() + static_cast<long>(first), partials.begin() + static_cast<long>(last)),
                     std::vector<std::string>(targets.begin() + static_cast<long>(first), targets.begin() + static_cast<long>(last)), false);
        c += "}\n\n";
      }
      c += "}  // namespace\n\n";
      c += fmt::format("// dr/dq and dr/dq' of r = M(q) q'' - f, column-major, in {} pieces.\nvoid MultibodySystem::evaluate_partials({}) const {{\n", pieces,
                       signature);
      for (size_t k = 0; k < pieces; ++k) c += fmt::format("  partials_{}(p_, d_, k_, t, q, qd, u, qdd, dr_dq, dr_dqd);\n", k);
      c += "}\n\n";
    }
  }
  c += fmt::format("}}  // namespace eomc::generated::{0}\n\neomc::rt::MultibodyModel* eomc_create_multibody_{0}() {{ return new eomc::generated::{0}::MultibodySystem(); }}\n",
                   ns);
  const size_t at = h.find("@K@");
  h.replace(at, 3, fmt::format("{}", std::max<size_t>(hoisted_roots.size(), 1)));
  return {{ns + "_multibody.hpp", h}, {ns + "_multibody.cpp", c}};
}

}  // namespace eomc
