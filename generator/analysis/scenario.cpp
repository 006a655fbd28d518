// Scenario loading and compilation of time inputs.
#include "analysis/scenario.hpp"

#include <filesystem>
#include <numeric>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "derive/linear_form.hpp"
#include "model/evaluate.hpp"
#include "model/expression_parser.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/source_file.hpp"
#include "model/toml_reader.hpp"
#include "output/program_compiler.hpp"

namespace eomc {

namespace {

double number_of(const detail::Reader& r, const toml::node& n, const std::string& what) {
  return GiNaC::ex_to<GiNaC::numeric>(GiNaC::ex(exact_rational(r.exact_decimal(n, what)))).to_double();
}

}  // namespace

Scenario load_scenario(const std::string& path, const Model& model) {
  std::optional<std::string> text = read_whole_file(path);
  if (!text) throw ModelError({path, 0, 0}, "cannot open the scenario file", exit_io_error);
  return load_scenario_from_string(*text, path, model);
}

Scenario load_scenario_from_string(const std::string& source, const std::string& path, const Model& model) {
  toml::table doc = parse_toml_document(source, path);
  detail::Reader r(path);
  Scenario s;
  s.file = path;
  r.only_keys(doc, {"scenario", "initial", "inputs", "cases", "road"}, "the scenario file");
  std::set<std::string> coordinates, inputs, parameters;
  for (const auto& c : model.coordinates) coordinates.insert(c.name);
  for (const auto& i : model.inputs) inputs.insert(i.name);
  for (const auto& p : model.parameters) parameters.insert(p.name);

  const toml::node* head = doc.get("scenario");
  if (!head) throw ModelError({path, 1, 1}, "missing [scenario] table");
  const auto& t = r.table_of(*head, "[scenario]");
  s.loc = r.loc(*head);
  r.only_keys(t, {"title", "duration", "step", "method", "output_every", "rtol", "atol", "outputs", "plot", "linearized", "stresses"}, "[scenario]");
  if (auto n = t.get("linearized")) {
    if (!n->is_boolean()) r.fail(r.loc(*n), "linearized must be true or false");
    s.linearized = n->as_boolean()->get();
  }
  s.title = r.opt_string(t, "title", "[scenario]");
  if (auto n = t.get("duration")) s.duration = number_of(r, *n, "duration");
  if (auto n = t.get("step")) s.step = number_of(r, *n, "step");
  if (auto n = t.get("method")) s.method = r.string_of(*n, "method");
  if (auto n = t.get("rtol")) s.rtol = number_of(r, *n, "rtol");
  if (auto n = t.get("atol")) s.atol = number_of(r, *n, "atol");
  if (!(s.rtol >= min_rtol && s.rtol <= max_rtol))
    r.fail(r.loc(*t.get("rtol")), fmt::format("rtol must lie in [{:g}, {:g}] (a relative error per step), got {:g}", min_rtol, max_rtol, s.rtol));
  if (!(s.atol > 0 && s.atol <= max_atol))
    r.fail(r.loc(*t.get("atol")),
           fmt::format("atol must lie in (0, {:g}] (an absolute error per step, in the state's units), got {:g}", max_atol, s.atol));
  if (auto n = t.get("output_every")) {
    auto i = n->as_integer();
    if (!i || i->get() < 1) r.fail(r.loc(*n), "output_every must be a positive integer");
    s.output_every = static_cast<int>(i->get());
  }
  if (!(s.duration > 0)) r.fail(r.loc(*t.get("duration")), "duration must be positive");
  // The step is checked at its own key (or, when the default is too long, at the duration).
  const SourceLoc step_at = r.key_loc(t, t.get("step") ? "step" : "duration", s.loc);
  if (!(s.step > 0) || s.step > s.duration) r.fail(step_at, "step must be positive and not longer than the duration");
  if (s.duration / s.step > max_scenario_steps)
    r.fail(step_at,
           fmt::format("duration / step is {:g} steps; a scenario may have at most {:g}", s.duration / s.step, max_scenario_steps));
  auto names_of = [&](const char* key, std::vector<std::string>& into, bool forces_allowed) {
    const toml::node* n = t.get(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a) r.fail(r.loc(*n), fmt::format("'{}' must be an array of names", key));
    for (const toml::node& e : *a) {
      std::string name = r.string_of(e, key);
      if (!coordinates.count(name) && !forces_allowed)
        r.fail(r.loc(e), fmt::format("'{}' in {}: not a coordinate of the model", name, key));
      into.push_back(name);
    }
  };
  names_of("outputs", s.outputs, true);
  names_of("plot", s.plot, false);
  if (const toml::node* n = t.get("stresses")) {
    auto b = n->as_boolean();
    if (!b) r.fail(r.loc(*n), "stresses must be true or false");
    s.stresses = b->get();
    s.stresses_loc = r.loc(*n);
  }

  if (const toml::node* ini = doc.get("initial")) {
    for (auto [k, v] : r.ordered(r.table_of(*ini, "[initial]"))) {
      std::string name(k->str());
      std::string base = name.ends_with("_dot") ? name.substr(0, name.size() - 4) : name;
      if (!coordinates.count(base)) r.fail(r.loc(*k), fmt::format("[initial]: '{}' is not a coordinate or a coordinate rate", name));
      s.initial[name] = r.exact_decimal(*v, "initial value of " + name);
    }
  }
  if (const toml::node* ins = doc.get("inputs")) {
    for (auto [k, v] : r.ordered(r.table_of(*ins, "[inputs]"))) {
      ScenarioInput si;
      si.name = std::string(k->str());
      si.loc = r.loc(*k);
      if (!inputs.count(si.name)) r.fail(si.loc, fmt::format("[inputs]: '{}' is not an input of the model", si.name));
      if (si.name.ends_with("_dot")) r.fail(si.loc, "input rates are derived by eomc, never written");
      std::string where = fmt::format("input '{}'", si.name);
      if (auto e = v->as_table()) {
        r.only_keys(*e, {"expr", "from", "to"}, where);
        si.expr = r.expr_of(r.need(*e, "expr", where, si.loc), where);
        if (auto n = e->get("from")) si.from = number_of(r, *n, where + " from");
        if (auto n = e->get("to")) si.to = number_of(r, *n, where + " to");
        if (si.to < si.from) r.fail(si.loc, where + ": 'to' is before 'from'");
      } else {
        si.expr = r.expr_of(*v, where);
      }
      s.inputs.push_back(std::move(si));
    }
  }
  if (const toml::array* a = r.array_of_tables(doc, "cases")) {
    std::set<std::string> names;
    for (const toml::node& n : *a) {
      const auto& ct = *n.as_table();
      ScenarioCase c;
      c.loc = r.loc(n);
      r.only_keys(ct, {"name", "parameters", "method", "step", "linearized"}, "a case");
      if (auto n = ct.get("linearized")) {
        if (!n->is_boolean()) r.fail(r.loc(*n), "linearized must be true or false");
        c.linearized = n->as_boolean()->get();
      }
      c.name = r.string_of(r.need(ct, "name", "a case", c.loc), "case name");
      if (!detail::valid_name(c.name)) r.fail(r.loc(*ct.get("name")), fmt::format("invalid case name '{}'", c.name));
      if (!names.insert(c.name).second) r.fail(r.loc(*ct.get("name")), fmt::format("duplicate case '{}'", c.name));
      if (auto p = ct.get("parameters"))
        for (auto [k, v] : r.ordered(r.table_of(*p, "case parameters"))) {
          std::string pname(k->str());
          if (!parameters.count(pname))
            r.fail(r.loc(*k), fmt::format("case '{}': '{}' is not a parameter with a value in the model", c.name, pname));
          c.parameters[pname] = r.exact_decimal(*v, "parameter " + pname);
        }
      if (auto m = ct.get("method")) c.method = r.string_of(*m, "method");
      if (auto h = ct.get("step")) {
        c.step = number_of(r, *h, "step");
        if (!(*c.step > 0) || *c.step > s.duration)
          r.fail(r.key_loc(ct, "step", c.loc), fmt::format("case '{}': step must be positive and not longer than the duration", c.name));
        if (s.duration / *c.step > max_scenario_steps)
          r.fail(r.key_loc(ct, "step", c.loc), fmt::format("case '{}': duration / step is {:g} steps; a scenario may have at most {:g}", c.name,
                                        s.duration / *c.step, max_scenario_steps));
      }
      s.cases.push_back(std::move(c));
    }
  }
  if (s.cases.empty()) s.cases.push_back({"nominal", {}, std::nullopt, std::nullopt, std::nullopt, s.loc});
  if (const toml::node* rn = doc.get("road")) {
    const auto& rt_ = r.table_of(*rn, "[road]");
    ScenarioRoad road;
    road.loc = r.loc(*rn);
    r.only_keys(rt_, {"file", "speed", "seed", "harmonics", "from", "to"}, "[road]");
    const toml::node& file_key = r.need(rt_, "file", "[road]", road.loc);
    road.file = r.string_of(file_key, "'file' of [road]");
    if (!std::filesystem::path(road.file).is_absolute()) road.file = (std::filesystem::path(path).parent_path() / road.file).string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(road.file, ec))
      throw ModelError(r.loc(file_key), fmt::format("no road file '{}' (a path relative to the scenario's folder)", road.file), exit_io_error);
    const toml::node& sp = r.need(rt_, "speed", "[road]", road.loc);
    road.speed = number_of(r, sp, "speed");
    if (!(road.speed > 0)) r.fail(r.loc(sp), "the speed must be positive (model length unit per second)");
    auto integer = [&](const char* key, long long lo, long long& into) {
      if (const toml::node* n = rt_.get(key)) {
        auto i = n->as_integer();
        if (!i || i->get() < lo) r.fail(r.loc(*n), fmt::format("{} must be an integer of at least {}", key, lo));
        into = i->get();
      }
    };
    long long seed = 1, harmonics = road.harmonics;
    integer("seed", 0, seed);
    integer("harmonics", 1, harmonics);
    road.seed = static_cast<std::uint64_t>(seed);
    if (harmonics > max_road_harmonics)
      r.fail(r.key_loc(rt_, "harmonics", road.loc), fmt::format("harmonics is {}; a road may have at most {}", harmonics, max_road_harmonics));
    road.harmonics = static_cast<int>(harmonics);
    // Every harmonic is evaluated at every input evaluation: bound the work of the shortest step.
    const double shortest = std::accumulate(s.cases.begin(), s.cases.end(), s.step, [](double h, const ScenarioCase& c) {
      return c.step ? std::min(h, *c.step) : h;
    });
    if (static_cast<double>(harmonics) * s.duration / shortest > max_road_evaluations)
      r.fail(r.key_loc(rt_, "harmonics", road.loc),
             fmt::format("{} harmonics over {:g} steps are {:g} harmonic evaluations per wheel; at most {:g} (fewer harmonics or a longer step)",
                         harmonics, s.duration / shortest, static_cast<double>(harmonics) * s.duration / shortest, max_road_evaluations));
    if (auto n = rt_.get("from")) road.from = number_of(r, *n, "from");
    if (auto n = rt_.get("to")) road.to = number_of(r, *n, "to");
    if (!(road.from > 0)) r.fail(r.loc(*rt_.get("from")), "the band must start above 0 Hz");
    if (!(road.to > road.from)) r.fail(road.loc, fmt::format("empty band: from {} Hz is not below to {} Hz", road.from, road.to));
    s.road = road;
  }
  return s;
}

rt::ExpressionProgram compile_program(const GiNaC::ex& e, const GiNaC::symbol& t, const SourceLoc& loc) {
  ProgramSymbols symbols;
  symbols.time = t;
  symbols.allowed = "t";
  return compile_expression(e, symbols, loc, "input expressions");
}

std::map<std::string, GiNaC::numeric> case_parameters(const ScenarioCase& c, const std::map<std::string, GiNaC::numeric>& overrides) {
  std::map<std::string, GiNaC::numeric> out;
  for (const auto& [k, v] : c.parameters) out[k] = exact_rational(v);
  for (const auto& [k, v] : overrides) out[k] = v;
  return out;
}

std::vector<std::pair<std::string, std::map<std::string, GiNaC::numeric>>> parameter_cases(
    const std::string& path, const Model& model, const std::map<std::string, GiNaC::numeric>& overrides) {
  if (path.empty()) return {{"", overrides}};
  std::vector<std::pair<std::string, std::map<std::string, GiNaC::numeric>>> cases;
  for (const auto& c : load_scenario(path, model).cases) cases.push_back({c.name, case_parameters(c, overrides)});
  return cases;
}

CompiledInputs compile_inputs(const Scenario& s, const SymbolTable& symbols) {
  const auto& road = symbols.road_names();
  const std::vector<std::string> loads(symbols.load_names().begin(), symbols.load_names().begin() + static_cast<long>(symbols.n_load_inputs()));
  CompiledInputs out;
  out.programs.resize(2 * road.size() + loads.size());
  GiNaC::symbol t("t");
  GiNaC::exmap values = symbols.parameter_values();
  for (const ScenarioInput& in : s.inputs) {
    // Parse with the model's parameters and t; parameters take the case's values.
    std::string what = fmt::format("input '{}'", in.name);
    GiNaC::ex e = parse_expression(in.expr, what, [&](const std::string& name, size_t offset) -> GiNaC::ex {
      if (name == "t") return t;
      for (const auto& p : symbols.parameters())
        if (p.get_name() == name) return p;
      SourceLoc at = in.expr.loc;
      at.column += static_cast<int>(offset);
      throw ModelError(at, fmt::format("unknown symbol '{}' in {}: an input may use t and the model's parameters", name, what));
    });
    e = evaluate_at(e, values, in.expr, what).evalf();
    auto road_it = std::find(road.begin(), road.end(), in.name);
    if (road_it != road.end()) {
      size_t k = static_cast<size_t>(road_it - road.begin());
      out.programs[k] = compile_program(e, t, in.expr.loc);
      GiNaC::ex rate = e.diff(t);  // derived, never typed twice
      out.programs[road.size() + k] = compile_program(rate, t, in.expr.loc);
      out.derivative_texts.push_back(in.name + "_dot = " + to_text(rate));
      out.programs[k].from = out.programs[road.size() + k].from = in.from;
      out.programs[k].to = out.programs[road.size() + k].to = in.to;
    } else {
      size_t k = static_cast<size_t>(std::find(loads.begin(), loads.end(), in.name) - loads.begin());
      auto& p = out.programs[2 * road.size() + k];
      p = compile_program(e, t, in.expr.loc);
      p.from = in.from;
      p.to = in.to;
    }
    for (double b : {in.from, in.to})
      if (std::fabs(b) < 1e299) out.breakpoints.push_back(b);
  }
  std::sort(out.breakpoints.begin(), out.breakpoints.end());
  out.breakpoints.erase(std::unique(out.breakpoints.begin(), out.breakpoints.end()), out.breakpoints.end());
  return out;
}

}  // namespace eomc
