// The C++ emitter: canonical printing (terms sorted, so output never depends on GiNaC's
// internal order), shared subexpressions, structural sparsity from exact solutions.
#include "output/emit_cpp.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "check/route_check.hpp"
#include "derive/linear_form.hpp"
#include "derive/solve.hpp"
#include "model/model_error.hpp"
#include "model/source_file.hpp"
#include "output/emitted_names.hpp"
#include "output/output_files.hpp"
#include "output/program_compiler.hpp"

namespace eomc {

std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

// Any text as a C++ string literal: everything but safe characters as octal escapes.
std::string emitted_string_literal(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (std::isalnum(c) || std::string(" .,:;()[]_+-=/^*'").find(static_cast<char>(c)) != std::string::npos) out += static_cast<char>(c);
    else out += fmt::format("\\{:03o}", c);
  }
  return out + "\"";
}

namespace {

const char* op_name(rt::Op op) {
  switch (op) {
    case rt::Op::constant: return "constant";
    case rt::Op::time: return "time";
    case rt::Op::variable: return "variable";
    case rt::Op::add: return "add";
    case rt::Op::mul: return "mul";
    case rt::Op::pow: return "pow";
    case rt::Op::sin: return "sin";
    case rt::Op::cos: return "cos";
    case rt::Op::tan: return "tan";
    case rt::Op::exp: return "exp";
    case rt::Op::log: return "log";
    case rt::Op::sqrt: return "sqrt";
    case rt::Op::sinh: return "sinh";
    case rt::Op::cosh: return "cosh";
    case rt::Op::tanh: return "tanh";
    case rt::Op::abs: return "abs";
    case rt::Op::bessel_i0: return "bessel_i0";
    case rt::Op::bessel_i1: return "bessel_i1";
  }
  internal_bug("emitter: unknown instruction");
}

}  // namespace

std::string emitted_instruction(const rt::Instruction& ins) {
  return fmt::format("{{Op::{}, {:.17g}, {}}}", op_name(ins.op), ins.value, ins.arity);
}

namespace {

using GiNaC::ex;

// A plain identifier: the only kind of model name that may appear as code.
void require_identifier(const std::string& s, const std::string& what, const SourceLoc& loc) {
  static const std::regex ident("^[A-Za-z][A-Za-z0-9_]{0,63}$");
  if (!std::regex_match(s, ident))
    throw ModelError(loc, fmt::format("{} '{}' is not a plain identifier; eomc refuses to emit it", what, s));
}


// Structural nonzeros of a numeric-valued matrix function: nonzero at the model's values or at
// a random rational point (an entry zero at both is structurally zero with probability 1).
std::vector<std::vector<bool>> pattern(const GiNaC::matrix& a, const GiNaC::matrix& b) {
  std::vector<std::vector<bool>> p(a.rows(), std::vector<bool>(a.cols()));
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) p[i][j] = !a(i, j).is_zero() || !b(i, j).is_zero();
  return p;
}

std::string state_or_input(size_t col, size_t n2) {
  return col < n2 ? fmt::format("x[{}]", col) : fmt::format("u[{}]", col - n2);
}

// What the header and the source share: sizes, names, the banner and the structural nonzeros
// of G and of the output matrix.
struct EmitPlan {
  size_t n = 0, ny = 0, nf = 0, n2 = 0, nu = 0, n_out = 0;
  std::vector<size_t> dynamic, condensed;
  std::string ns, banner;
  std::vector<std::vector<bool>> g_pattern, z_pattern;
  SolvedInteractions z0;
  // The names the solver reports and their C++ identifiers (emitted_names.hpp): Params' fields,
  // the state::, input:: and output:: constants.
  std::vector<std::string> fields, state_names, state_ids, input_names, input_ids, output_names, output_ids;
  std::vector<size_t> zero_outputs;  // outputs that are identically zero (no term)
};

// Only validated identifiers reach the code; parameter values are plain numbers.
void validate_emitted_names(const Model& m) {
  require_identifier(m.name, "model name", {m.file, 0, 0});
  if (is_reserved_in_emitted_code(m.name))
    throw ModelError({m.file, 0, 0}, fmt::format("model name '{}' is a C++ keyword or a standard macro; eomc refuses to emit it", m.name));
  for (const auto& p : m.parameters) require_identifier(p.name, "parameter name", p.loc);
  for (const auto& p : m.derived) require_identifier(p.name, "derived parameter name", p.loc);
  for (const auto& c : m.coordinates) require_identifier(c.name, "coordinate name", c.loc);
  for (const auto& i : m.inputs) require_identifier(i.name, "input name", i.loc);
  for (const auto& p : m.parameters) {
    static const std::regex number("^-?[0-9]+(\\.[0-9]+)?(e[-+]?[0-9]+)?$");
    if (!std::regex_match(p.exact_value, number)) internal_bug("parameter value is not a plain number: " + p.exact_value);
  }
}

// The sizes, names and structural sparsity that the header and the source share.
EmitPlan plan_emission(const EmittedSystem& d, const std::string& banner_path, const std::string& model_bytes) {
  const Model& m = *d.model;
  const SymbolTable& s = *d.symbols;
  EmitPlan plan;
  // The emitted state is the dynamic coordinates: massless ones are condensed in update() as in
  // solve.cpp (K_red = K_dd - K_dc K_cc^-1 K_cd), so the solver matches the derivation exactly.
  plan.n = d.solved.coordinates.size();
  plan.ny = s.road().size();
  plan.nf = d.lagrange.load_inputs.size();  // a linear model's; the routes' own adds the weight and tensions
  for (size_t i = 0; i < m.coordinates.size(); ++i) (m.coordinates[i].massless ? plan.condensed : plan.dynamic).push_back(i);
  plan.n2 = 2 * plan.n;
  plan.nu = 2 * plan.ny + plan.nf;
  plan.ns = m.name;
  const std::string hash = fnv1a64(model_bytes);
  plan.banner = fmt::format("// generated by eomc from {}, model hash fnv1a64:{}, do not edit.\n", banner_path, hash);

  // Sparsity of the solved system and of the outputs, from exact solutions at two points.
  GiNaC::exmap random = random_parameter_point(s, 0);
  SolvedSystem at_random = solve_accelerations(d.lagrange, m, random);
  plan.g_pattern = pattern(d.solved.G, at_random.G);
  // Outputs: the interaction forces, when the Newton-Euler route formed their system (not with
  // massless coordinates, springs without points or bonds).
  SolvedInteractions z1;
  if (d.newton.full_system) {
    plan.z0 = solve_interactions(s, d.newton.interactions, s.parameter_values());
    z1 = solve_interactions(s, d.newton.interactions, random);
  }
  plan.z_pattern = pattern(plan.z0.Z, z1.Z);
  plan.n_out = plan.z0.n_interactions;
  for (size_t i = 0; i < plan.n_out; ++i)
    if (std::none_of(plan.z_pattern[i].begin(), plan.z_pattern[i].end(), [](bool b) { return b; })) plan.zero_outputs.push_back(i);

  // Names as the model gives them, and their identifiers in the emitted code.
  const SourceLoc model_loc{m.file, 0, 0};
  std::vector<std::string> params;
  std::vector<SourceLoc> param_locs;
  for (const auto& p : m.parameters) params.push_back(p.name), param_locs.push_back(p.loc);
  plan.fields = emitted_identifiers(params, "parameters", param_locs, {"Params"});
  std::map<std::string, SourceLoc> where;
  for (const auto& c : m.coordinates) where.emplace(c.name, c.loc);
  for (const auto& i : m.inputs) where.emplace(i.name, i.loc);
  auto located = [&](const std::vector<std::string>& names) {
    std::vector<SourceLoc> locs;
    for (const auto& n : names) {
      auto it = where.find(n.size() > 4 && n.ends_with("_dot") && !where.count(n) ? n.substr(0, n.size() - 4) : n);
      locs.push_back(it != where.end() ? it->second : model_loc);
    }
    return locs;
  };
  plan.state_names = d.solved.coordinates;
  for (const auto& q : d.solved.coordinates) plan.state_names.push_back(q + "_dot");
  for (const auto& y : s.road_names()) plan.input_names.push_back(y);
  for (const auto& y : s.road_names()) plan.input_names.push_back(y + "_dot");
  for (const auto& f : d.lagrange.load_inputs) plan.input_names.push_back(f);
  plan.output_names.assign(plan.z0.unknowns.begin(), plan.z0.unknowns.begin() + static_cast<long>(plan.n_out));
  plan.state_ids = emitted_identifiers(plan.state_names, "states", located(plan.state_names));
  plan.input_ids = emitted_identifiers(plan.input_names, "inputs", located(plan.input_names));
  plan.output_ids = emitted_identifiers(plan.output_names, "outputs", {model_loc});
  return plan;
}

// rhs()'s layout of G's structural nonzeros: rows in pairs, each pair one two-lane vector (SSE2,
// NEON) of its terms, term t of both rows side by side in g_; pairs of up to four at a time
// interleaved, so four independent sums are in flight. Rows are sorted by length and pattern, so
// rows with the same columns share a pair (one broadcast per column). A lane holds its row's
// state terms, then its input terms, each in column order (the scalar code's order); the shorter
// lane of each part is padded with zero coefficients on a column its row uses (so a non-finite
// value stays non-finite), marked {-1, -1} in kG. The input terms of four pairs are skipped when
// every input they read is zero (most inputs of a scenario are): adding exact zeros changes no bit.
struct RhsLayout {
  struct Pair {
    long a = -1, b = -1;                 // rows (b = -1: lane 1 unused)
    size_t first = 0, x_terms = 0, u_terms = 0;  // first slot in g_, state and input terms per lane
  };
  std::vector<Pair> pairs;
  std::vector<std::vector<size_t>> x_columns, u_columns;  // per row, its nonzero state and input columns
  std::vector<std::array<long, 2>> slots;               // (row, column) per slot of g_; {-1, -1}: padding
  static constexpr size_t kInterleave = 4;
};

RhsLayout rhs_layout(const EmitPlan& plan) {
  RhsLayout l;
  l.x_columns.resize(plan.n);
  l.u_columns.resize(plan.n);
  std::vector<size_t> rows;
  for (size_t i = 0; i < plan.n; ++i) {
    for (size_t j = 0; j < plan.n2 + plan.nu; ++j)
      if (plan.g_pattern[i][j]) (j < plan.n2 ? l.x_columns : l.u_columns)[i].push_back(j);
    if (!l.x_columns[i].empty() || !l.u_columns[i].empty()) rows.push_back(i);
  }
  auto length = [&](size_t r) { return l.x_columns[r].size() + l.u_columns[r].size(); };
  std::stable_sort(rows.begin(), rows.end(), [&](size_t a, size_t b) {
    if (length(a) != length(b)) return length(a) > length(b);
    return std::tie(l.x_columns[a], l.u_columns[a]) < std::tie(l.x_columns[b], l.u_columns[b]);
  });
  for (size_t k = 0; k < rows.size(); k += 2) {
    RhsLayout::Pair p;
    p.a = static_cast<long>(rows[k]);
    if (k + 1 < rows.size()) p.b = static_cast<long>(rows[k + 1]);
    p.first = l.slots.size();
    for (long r : {p.a, p.b})
      if (r >= 0) {
        p.x_terms = std::max(p.x_terms, l.x_columns[static_cast<size_t>(r)].size());
        p.u_terms = std::max(p.u_terms, l.u_columns[static_cast<size_t>(r)].size());
      }
    auto fill = [&](const std::vector<std::vector<size_t>>& part, size_t terms) {
      for (size_t t = 0; t < terms; ++t)
        for (long r : {p.a, p.b}) {
          const bool real = r >= 0 && t < part[static_cast<size_t>(r)].size();
          l.slots.push_back(real ? std::array<long, 2>{r, static_cast<long>(part[static_cast<size_t>(r)][t])} : std::array<long, 2>{-1, -1});
        }
    };
    fill(l.x_columns, p.x_terms);
    fill(l.u_columns, p.u_terms);
    l.pairs.push_back(p);
  }
  return l;
}

// kG: the (row, column) of G behind each slot of g_, in rhs()'s lane order.
std::string emit_g_positions(const RhsLayout& l) {
  std::string out = fmt::format("// (row, column) of G's structural nonzeros (g_) in rhs()'s lane order; {{-1, -1}}: padding.\nconstexpr int kG[{}][2] = {{",
                                std::max<size_t>(l.slots.size(), 1));
  for (size_t i = 0; i < l.slots.size(); ++i) out += fmt::format("{}{{{}, {}}},", i % 12 == 0 ? "\n  " : " ", l.slots[i][0], l.slots[i][1]);
  if (l.slots.empty()) out += "\n  {-1, -1},";
  return out + "\n};\n\n";
}

// The named indices of one scope (state::, input::, output::), one constant per line.
std::string emit_indices(const char* scope, const std::vector<std::string>& ids, const std::vector<size_t>& zero = {}) {
  std::string out = fmt::format("namespace {} {{\n", scope);
  for (size_t i = 0; i < ids.size(); ++i)
    out += fmt::format("inline constexpr int {} = {};{}\n", ids[i], i,
                       std::binary_search(zero.begin(), zero.end(), i) ? "  // identically zero" : "");
  return out + fmt::format("}}  // namespace {}\n\n", scope);
}

// The header: the named indices, Params with the model's defaults, the System class and the
// names it reports. It includes no Eigen: the runtime's EmittedLinearModel holds the matrices.
std::string emit_header(const EmitPlan& plan, const EmittedSystem& d) {
  const Model& m = *d.model;
  std::string h = plan.banner;
  h += fmt::format("// Solver of model '{}': x = [q; q'] ({} states), u = [y; y'; F] ({} inputs), {} outputs", plan.ns, plan.n2, plan.nu, plan.n_out);
  h += plan.zero_outputs.empty() ? ".\n" : fmt::format(" ({} identically zero).\n", plan.zero_outputs.size());
  h += "#pragma once\n\n#include <array>\n#include <string_view>\n\n#include \"eomc/emitted_linear_model.hpp\"\n\n";
  h += fmt::format("namespace eomc::generated::{} {{\n\n", plan.ns);
  h += "// Indices into x, u and the outputs by name: state::x1, input::y11, output::K11. A name that is a\n"
       "// C++ keyword or a standard macro has a trailing '_', other characters than letters, digits and\n"
       "// '_' (an output's dots) are '_' (docs/cpp-api.md, \"Names\").\n";
  h += emit_indices("state", plan.state_ids);
  h += emit_indices("input", plan.input_ids);
  h += emit_indices("output", plan.output_ids, plan.zero_outputs);
  h += "// Every plain parameter, named as in the model, with the model's default; derived ones follow\n"
       "// from these in the setup.\nstruct Params {\n";
  for (size_t i = 0; i < m.parameters.size(); ++i) {
    const auto& p = m.parameters[i];
    h += fmt::format("  double {} = {};  // {}\n", plan.fields[i], p.exact_value, emitted_string_literal(p.unit.empty() ? p.description : p.unit + ": " + p.description));
  }
  h += "};\n\n";
  h += "class System final : public eomc::rt::EmittedLinearModel {\n public:\n";
  h += fmt::format("  static constexpr int kCoordinates = {}, kStates = {}, kRoadInputs = {}, kLoads = {}, kInputs = {}, kOutputs = {};\n",
                   plan.n, plan.n2, plan.ny, plan.nf, plan.nu, plan.n_out);
  auto name_array = [&](const char* id, const std::vector<std::string>& v) {
    std::string out = fmt::format("  static constexpr std::array<const char*, {}> {} = {{", v.size(), id);
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + emitted_string_literal(v[i]);
    return out + "};\n";
  };
  h += name_array("kCoordinateNames", d.solved.coordinates);
  h += name_array("kInputNames", plan.input_names);
  h += name_array("kOutputNames", plan.output_names);
  h += "  // Outputs that are identically zero at every parameter value (reactions no force excites, such\n"
       "  // as the implicit guide of a direction the model never moves in): kept, so that the indices\n"
       "  // are the derivation's, and listed here.\n";
  h += fmt::format("  static constexpr std::array<int, {}> kZeroOutputs = {{{}}};\n", plan.zero_outputs.size(), fmt::join(plan.zero_outputs, ", "));
  h += "\n  explicit System(const Params& p = Params{});\n";
  h += "  // Recomputes the constant matrices after a change of params().\n  void update();\n";
  h += "  Params& params() { return params_; }\n  const Params& params() const { return params_; }\n\n";
  h += "  const char* model_name() const override { return " + emitted_string_literal(plan.ns) + "; }\n";
  h += "  int n_coordinates() const override { return kCoordinates; }\n  int n_inputs() const override { return kInputs; }\n";
  h += "  int n_outputs() const override { return kOutputs; }\n";
  h += "  const char* coordinate_name(int i) const override { return kCoordinateNames[static_cast<size_t>(i)]; }\n";
  h += "  const char* input_name(int i) const override { return kInputNames[static_cast<size_t>(i)]; }\n";
  h += "  const char* output_name(int i) const override { return kOutputNames[static_cast<size_t>(i)]; }\n";
  h += "  int rhs(double t, const double* x, const double* u, double* dx) const override;\n";
  h += "  void outputs(const double* x, const double* u, double* out) const override;\n";
  h += "  bool set_parameter(std::string_view name, double value) override;\n\n private:\n  Params params_;\n";
  size_t n_g = rhs_layout(plan).slots.size(), n_z = 0;
  for (size_t i = 0; i < plan.n_out; ++i) n_z += static_cast<size_t>(std::count(plan.z_pattern[i].begin(), plan.z_pattern[i].end(), true));
  h += fmt::format("  std::array<double, {}> g_{{}};  // structural nonzeros of G (q'' = G [x; u]) in rhs()'s lane order\n", std::max<size_t>(n_g, 1));
  h += fmt::format("  std::array<double, {}> z_{{}};  // structural nonzeros of the output matrix\n", std::max<size_t>(n_z, 1));
  h += "};\n\n}  // namespace eomc::generated::" + plan.ns + "\n\n";
  h += fmt::format("// For loading a compiled model at run time (dlopen).\nextern \"C\" eomc::rt::GeneratedModel* eomc_create_{}();\n", plan.ns);
  return h;
}

// The constant-matrix programs: the postfix code of every derived parameter and of every
// nonzero entry of M, C, K, B_y, B_ydot, B_F (and E, H of the interaction system), of
// v = [plain parameters; derived parameters]. update() runs them from tables (fast to compile;
// it runs once per parameter change), while rhs() and outputs() stay unrolled.
struct SetupTables {
  std::vector<rt::Instruction> code;
  struct Entry {
    int matrix, row, col;
    size_t first, end;
  };
  std::vector<Entry> entries;  // matrix 0: derived parameter `row`; 1..8: M, C, K, By, Byd, BF, E, H
  int max_depth = 1;
};

// The setup's matrices: M, C, K, B_y, B_ydot, B_F, and E, H of the interaction system when the
// Newton-Euler route formed it.
std::vector<const GiNaC::matrix*> setup_matrices(const EmittedSystem& d, GiNaC::matrix& E, GiNaC::matrix& H) {
  const LinearSystem& L = d.lagrange;
  std::vector<const GiNaC::matrix*> mats = {&L.M, &L.C, &L.K, &L.B_road, &L.B_road_rate, &L.B_load};
  if (d.newton.full_system) {
    E = d.newton.interactions.E.dense();
    H = d.newton.interactions.H.dense();
    mats.insert(mats.end(), {&E, &H});
  }
  return mats;
}

SetupTables setup_tables(const EmittedSystem& d) {
  const Model& m = *d.model;
  const SymbolTable& s = *d.symbols;
  const SourceLoc loc{m.file, 0, 0};
  ProgramSymbols vars;
  vars.allowed = "the model's parameters";
  for (const auto& p : m.parameters) vars.variables[s.named(p.name)] = static_cast<int>(vars.variables.size());
  SetupTables tables;
  auto add = [&](int matrix, int row, int col, const GiNaC::ex& e, const std::string& what) {
    rt::ExpressionProgram prog = compile_expression(e, vars, loc, what);
    tables.entries.push_back({matrix, row, col, tables.code.size(), tables.code.size() + prog.code.size()});
    tables.code.insert(tables.code.end(), prog.code.begin(), prog.code.end());
    tables.max_depth = std::max(tables.max_depth, prog.max_depth);
  };
  for (size_t i = 0; i < m.derived.size(); ++i) {
    const auto& dp = m.derived[i];
    add(0, static_cast<int>(i), 0, s.derived_definitions().at(s.named(dp.name)), fmt::format("derived parameter '{}'", dp.name));
    vars.variables[s.named(dp.name)] = static_cast<int>(vars.variables.size());
  }
  GiNaC::matrix E, H;
  const std::vector<const GiNaC::matrix*> mats = setup_matrices(d, E, H);
  for (size_t k = 0; k < mats.size(); ++k)
    for (unsigned i = 0; i < mats[k]->rows(); ++i)
      for (unsigned j = 0; j < mats[k]->cols(); ++j)
        if (!(*mats[k])(i, j).is_zero())
          add(static_cast<int>(k) + 1, static_cast<int>(i), static_cast<int>(j), (*mats[k])(i, j), fmt::format("matrix entry ({}, {})", i + 1, j + 1));
  return tables;
}


// The tables as constant data of the emitted source (the programs, the shapes, the positions of
// G's and the output matrix's structural nonzeros) gathered in kTables for the runtime's
// EmittedLinearModel::set_up, and set_parameter()'s table of Params fields.
std::string emit_tables(const EmitPlan& plan, const SetupTables& tables, const EmittedSystem& d) {
  const Model& m = *d.model;
  std::string c = "namespace {\n\nusing eomc::rt::Op;\n\n";
  c += "// The setup's postfix programs (derived parameters, then the nonzero matrix entries) of\n"
       "// v = [plain parameters; derived parameters], run by update().\n";
  c += fmt::format("constexpr eomc::rt::Instruction kCode[{}] = {{\n", std::max<size_t>(tables.code.size(), 1));
  for (size_t i = 0; i < tables.code.size(); i += 4) {
    c += " ";
    for (size_t j = i; j < std::min(i + 4, tables.code.size()); ++j) {
      const rt::Instruction& ins = tables.code[j];
      c += " " + emitted_instruction(ins) + ",";
    }
    c += "\n";
  }
  if (tables.code.empty()) c += "  {Op::constant, 0, 0},\n";
  c += "};\n\n// Programs: (matrix, row, column, first, end): matrix 0 is derived parameter `row`; 1..8 are\n"
       "// M, C, K, By, Byd, BF, E, H.\n";
  c += fmt::format("constexpr eomc::rt::SetupEntry kEntries[{}] = {{\n", std::max<size_t>(tables.entries.size(), 1));
  for (size_t i = 0; i < tables.entries.size(); i += 4) {
    c += " ";
    for (size_t j = i; j < std::min(i + 4, tables.entries.size()); ++j) {
      const auto& e = tables.entries[j];
      c += fmt::format(" {{{}, {}, {}, {}, {}}},", e.matrix, e.row, e.col, e.first, e.end);
    }
    c += "\n";
  }
  if (tables.entries.empty()) c += "  {-1, 0, 0, 0, 0},\n";
  c += "};\n\n";
  GiNaC::matrix E, H;
  const std::vector<const GiNaC::matrix*> mats = setup_matrices(d, E, H);
  std::vector<std::string> shapes;
  for (const auto* a : mats) shapes.push_back(fmt::format("{{{}, {}}}", a->rows(), a->cols()));
  c += fmt::format("constexpr int kShapes[{}][2] = {{{}}};\n", mats.size(), fmt::join(shapes, ", "));
  auto list = [](const char* id, const std::vector<size_t>& v) {
    return fmt::format("constexpr int {}[{}] = {{{}}};\n", id, std::max<size_t>(v.size(), 1), v.empty() ? "-1" : fmt::format("{}", fmt::join(v, ", ")));
  };
  c += "// The coordinates kept in the state, and the massless ones condensed statically.\n";
  c += list("kDynamic", plan.dynamic) + list("kCondensed", plan.condensed) + "\n";
  auto positions = [&](const char* id, const std::vector<std::vector<bool>>& pattern, size_t rows, const char* what, size_t& count) {
    std::vector<std::string> cells;
    for (size_t i = 0; i < rows; ++i)
      for (size_t j = 0; j < plan.n2 + plan.nu; ++j)
        if (pattern[i][j]) cells.push_back(fmt::format("{{{}, {}}}", i, j));
    count = cells.size();
    std::string out = fmt::format("// (row, column) of {}, in the order of the unrolled code.\nconstexpr int {}[{}][2] = {{", what, id, std::max<size_t>(cells.size(), 1));
    for (size_t i = 0; i < cells.size(); ++i) out += (i % 12 == 0 ? "\n  " : " ") + cells[i] + ",";
    if (cells.empty()) out += "\n  {-1, -1},";
    return out + "\n};\n\n";
  };
  const RhsLayout layout = rhs_layout(plan);
  c += emit_g_positions(layout);
  size_t n_z = 0;
  c += positions("kZ", plan.z_pattern, plan.n_out, "the output matrix's structural nonzeros (z_)", n_z);
  c += fmt::format(
      "constexpr eomc::rt::SetupTables kTables = {{kCode, kEntries, {}, {}, {}, {}, {}, kShapes, kDynamic, {}, kCondensed, {}, kG, {}, kZ, {}}};\n\n",
      tables.entries.size(), tables.max_depth, m.parameters.size(), m.derived.size(), mats.size(), plan.dynamic.size(),
      plan.condensed.size(), layout.slots.size(), n_z);
  c += "// set_parameter(): every plain parameter by its name in the model.\n"
       "struct Field {\n  std::string_view name;\n  double Params::*field;\n};\n";
  c += fmt::format("constexpr Field kFields[{}] = {{", std::max<size_t>(m.parameters.size(), 1));
  for (size_t i = 0; i < m.parameters.size(); ++i)
    c += fmt::format("{}{{{}, &Params::{}}},", i % 4 == 0 ? "\n  " : " ", emitted_string_literal(m.parameters[i].name), plan.fields[i]);
  if (m.parameters.empty()) c += "\n  {\"\", nullptr},";
  return c + "\n};\n\n}  // namespace\n\n";
}

// update(): the parameters into v and the runtime's set-up from the tables (derived parameters,
// the matrices, condensation, G and the interaction-force matrix, kept as the structural nonzeros
// that rhs() and outputs() use).
std::string emit_update(const EmitPlan& plan, const EmittedSystem& d) {
  const Model& m = *d.model;
  std::string c = "void System::update() {\n  const Params& p = params_;\n";
  c += fmt::format("  const double v[{}] = {{", std::max<size_t>(m.parameters.size(), 1));
  for (size_t i = 0; i < m.parameters.size(); ++i) c += fmt::format("{}p.{}", i ? ", " : "", plan.fields[i]);
  if (m.parameters.empty()) c += "0.0";
  c += "};\n";
  c += "  // M, C, K, B_y, B_ydot, B_F (M q'' + C q' + K q = B_y y + B_ydot y' + B_F F; both routes agree:\n"
       "  // eomc check), E and H of the interaction system, the state space: all by the runtime, so\n"
       "  // that this source holds no decomposition and needs no Eigen.\n";
  c += "  set_up(kTables, v, g_.data(), z_.data());\n";
  return c + "}\n\n";
}

// rhs(): x' = [q'; G w], unrolled over the structural nonzeros, two rows per vector (RhsLayout).
std::string emit_rhs(const EmitPlan& plan) {
  const RhsLayout l = rhs_layout(plan);
  std::string c;
  c += "namespace {\n// Two doubles, one per row of a pair (GCC and Clang vector extension: SSE2, NEON).\n"
       "using Lanes = double __attribute__((vector_size(16)));\n}  // namespace\n\n";
  c += "int System::rhs(double, const double* x, const double* u, double* dx) const {\n  (void)u;\n";
  if (plan.n > 0) c += fmt::format("  __builtin_memcpy(dx, x + {}, {} * sizeof(double));  // dq/dt = q'\n", plan.n, plan.n);
  for (size_t i = 0; i < plan.n; ++i)
    if (l.x_columns[i].empty() && l.u_columns[i].empty()) c += fmt::format("  dx[{}] = 0.0;\n", plan.n + i);
  for (size_t first = 0; first < l.pairs.size(); first += RhsLayout::kInterleave) {
    const size_t end = std::min(first + RhsLayout::kInterleave, l.pairs.size());
    // The state (or input) terms of the pairs, interleaved, added to the accumulators a<q>.
    auto terms = [&](bool inputs, const std::string& indent) {
      std::string out;
      size_t longest = 0;
      for (size_t q = first; q < end; ++q) longest = std::max(longest, inputs ? l.pairs[q].u_terms : l.pairs[q].x_terms);
      for (size_t t = 0; t < longest; ++t)
        for (size_t q = first; q < end; ++q) {
          const RhsLayout::Pair& p = l.pairs[q];
          if (t >= (inputs ? p.u_terms : p.x_terms)) continue;
          auto lane = [&](long r) {
            const size_t row = static_cast<size_t>(r >= 0 ? r : p.a);
            const std::vector<size_t>& own = (inputs ? l.u_columns : l.x_columns)[row];
            const std::vector<size_t>& other = (inputs ? l.x_columns : l.u_columns)[row];
            const size_t col = !own.empty() ? own[std::min(t, own.size() - 1)] : other.back();
            return state_or_input(col, plan.n2);
          };
          const size_t k = p.first + 2 * ((inputs ? p.x_terms : 0) + t);
          const std::string acc = fmt::format("a{}", q - first);
          const std::string term = fmt::format("Lanes{{g_[{}], g_[{}]}} * Lanes{{{}, {}}}", k, k + 1, lane(p.a), lane(p.b));
          out += fmt::format("{}{} += {};\n", indent, acc, term);
        }
      return out;
    };
    c += "  {\n";
    for (size_t q = first; q < end; ++q) c += fmt::format("    Lanes a{} = {{0.0, 0.0}};\n", q - first);
    c += terms(false, "    ");
    std::set<size_t> read;
    for (size_t q = first; q < end; ++q)
      for (long r : {l.pairs[q].a, l.pairs[q].b})
        if (r >= 0) read.insert(l.u_columns[static_cast<size_t>(r)].begin(), l.u_columns[static_cast<size_t>(r)].end());
    if (!read.empty()) {
      std::string guard;
      for (size_t j : read) guard += fmt::format("{}u[{}] != 0", guard.empty() ? "" : " || ", j - plan.n2);
      c += "    if (" + guard + ") {\n" + terms(true, "      ") + "    }\n";
    }
    for (size_t q = first; q < end; ++q) {
      const RhsLayout::Pair& p = l.pairs[q];
      c += fmt::format("    dx[{}] = a{}[0];\n", plan.n + static_cast<size_t>(p.a), q - first);
      if (p.b >= 0) c += fmt::format("    dx[{}] = a{}[1];\n", plan.n + static_cast<size_t>(p.b), q - first);
    }
    c += "  }\n";
  }
  c += "  return 0;\n}\n\n";
  return c;
}

// outputs(): the interaction forces, unrolled over their structural nonzeros.
std::string emit_outputs(const EmitPlan& plan) {
  std::string c;
  c += "void System::outputs(const double* x, const double* u, double* out) const {\n  (void)x;\n  (void)u;\n";
  if (plan.n_out == 0) c += "  (void)out;\n";  // no outputs (massless coordinates, bonds): clean under -Wextra
  size_t k = 0;
  for (size_t i = 0; i < plan.n_out; ++i) {
    std::string terms;
    for (size_t j = 0; j < plan.n2 + plan.nu; ++j)
      if (plan.z_pattern[i][j]) terms += fmt::format("{}z_[{}]*{}", terms.empty() ? "" : " + ", k++, state_or_input(j, plan.n2));
    c += fmt::format("  out[{}] = {};\n", i, terms.empty() ? "0.0" : terms);
  }
  c += "}\n\n";
  return c;
}

// set_parameter(): a plain parameter by its name in the model (kFields), then update().
std::string emit_set_parameter() {
  return "bool System::set_parameter(std::string_view name, double value) {\n"
         "  for (const Field& f : kFields)\n"
         "    if (f.field && name == f.name) {\n"
         "      params_.*f.field = value;\n"
         "      update();\n"
         "      return true;\n"
         "    }\n"
         "  return false;\n}\n\n";
}

}  // namespace

EmittedSystem linear_system_of(const Derivation& d) { return {d.model.get(), d.symbols.get(), d.lagrange, d.newton, d.solved}; }

std::vector<EmittedFile> emit_model(const Derivation& d, const std::string& banner_path, const std::string& model_bytes) {
  return emit_model(linear_system_of(d), banner_path, model_bytes);
}

std::vector<EmittedFile> emit_model(const EmittedSystem& d, const std::string& banner_path, const std::string& model_bytes) {
  const Model& m = *d.model;
  validate_emitted_names(m);
  const EmitPlan plan = plan_emission(d, banner_path, model_bytes);
  const SetupTables tables = setup_tables(d);
  std::string h = emit_header(plan, d);
  std::string c = plan.banner;
  c += fmt::format("#include \"{}.hpp\"\n\nnamespace eomc::generated::{} {{\n\n", plan.ns, plan.ns);
  c += emit_tables(plan, tables, d);
  c += "System::System(const Params& p) : params_(p) { update(); }\n\n";
  c += emit_update(plan, d);
  c += emit_rhs(plan);
  c += emit_outputs(plan);
  c += emit_set_parameter();
  c += "}  // namespace eomc::generated::" + plan.ns + "\n\n";
  c += fmt::format("eomc::rt::GeneratedModel* eomc_create_{}() {{ return new eomc::generated::{}::System(); }}\n", plan.ns, plan.ns);
  return {{plan.ns + ".hpp", h}, {plan.ns + ".cpp", c}};
}

int write_if_changed(const std::string& dir, const std::vector<EmittedFile>& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ModelError({dir, 0, 0}, "cannot create the output directory: " + ec.message(), exit_io_error);
  int changed = 0;
  for (const auto& f : files) {
    std::filesystem::path path = std::filesystem::path(dir) / f.name;
    if (read_whole_file(path) == f.text) continue;
    write_file_atomically(path, f.text);
    ++changed;
  }
  return changed;
}

}  // namespace eomc
