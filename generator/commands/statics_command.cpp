// eomc statics: the equilibrium of analysis/statics as a table, CSV or JSON.
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "analysis/statics.hpp"
#include "commands/subcommands.hpp"
#include "model/model_error.hpp"
#include "output/output_files.hpp"
#include "output/print_equations.hpp"

namespace eomc {

namespace {

std::string as_table(const StaticsReport& r) {
  const std::vector<StaticsRow>& rows = r.rows;
  std::string s = fmt::format("Static equilibrium of {} ({}), coordinates from the unstressed reference\n", r.model_name,
                              r.gravity ? "under gravity" : "no gravity");
  std::string kind;
  for (const StaticsRow& row : rows) {
    if (row.kind != kind) {
      kind = row.kind;
      s += kind == "coordinate" ? "\nstatic deflections:\n"
           : kind == "force"    ? "\ninteraction forces and moments (Newton-Euler route):\n"
           : kind == "contact"  ? "\ncontact loads:\n"
                                : "\nnonlinear spring tensions:\n";
    }
    s += fmt::format("  {:<36} {:>16.9g}{}\n", row.name, row.value, row.note.empty() || kind == "coordinate" ? "" : "  " + row.note);
  }
  return s;
}

std::string as_csv(const std::vector<StaticsRow>& rows) {
  std::string s = "kind,name,value\n";
  for (const StaticsRow& row : rows) s += fmt::format("{},{},{:.17g}\n", row.kind, row.name, row.value);
  return s;
}

std::string as_json(const StaticsReport& r) {
  const std::vector<StaticsRow>& rows = r.rows;
  std::string s = fmt::format("{{\n  \"model\": {},\n  \"gravity\": {},\n  \"rows\": [\n", json_string(r.model_name), r.gravity ? "true" : "false");
  for (size_t i = 0; i < rows.size(); ++i)
    s += fmt::format("    {{\"kind\": {}, \"name\": {}, \"value\": {:.17g}}}{}\n", json_string(rows[i].kind), json_string(rows[i].name),
                     rows[i].value, i + 1 < rows.size() ? "," : "");
  return s + "  ]\n}\n";
}

struct StaticsOptions {
  StaticsRequest request;
  std::vector<std::string> sets;
  std::string format = "table", output;
};

int statics_command(const StaticsOptions& o, std::ostream& out, std::ostream& err) {
  if (o.format != "table" && o.format != "csv" && o.format != "json")
    throw usage_error("--format", fmt::format("unknown format '{}' (table, csv, json)", o.format));
  StaticsRequest req = o.request;
  req.overrides = parse_overrides(o.sets);
  StaticsReport r = run_statics(req, err);
  if (!r.nonlinear) {
    err << "eomc: note: " << req.model_path << " has no gravity and no force laws: its equilibrium is the reference, with no static forces\n";
    return exit_ok;
  }
  std::string text = o.format == "csv" ? as_csv(r.rows) : o.format == "json" ? as_json(r) : as_table(r);
  if (o.output.empty()) out << text;
  else write_file_atomically(o.output, text);
  return exit_ok;
}

}  // namespace

Subcommand add_statics_command(CLI::App& app) {
  auto o = std::make_shared<StaticsOptions>();
  CLI::App* statics = app.add_subcommand("statics", "static equilibrium under gravity: deflections, element forces, contact loads");
  statics->add_option("model", o->request.model_path, "model file (TOML)")->required();
  statics->add_option("--format", o->format, "table (default), csv or json");
  statics->add_option("-o,--output", o->output, "write to this file instead of standard output");
  statics->add_option("--set", o->sets, "override a parameter: NAME=VALUE (repeatable)");
  statics->add_flag("--skip-check", o->request.skip_check, "do not compare the two routes first");
  return {statics, [o](std::ostream& out, std::ostream& err) { return statics_command(*o, out, err); }};
}

}  // namespace eomc
