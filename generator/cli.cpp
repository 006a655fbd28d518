// eomc subcommands: print (for now). Thin layer over the pipeline.
#include "cli.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "model_error.hpp"
#include "pipeline.hpp"
#include "print_equations.hpp"

namespace eomc {

namespace {

// Writes a whole file via a temporary and a rename, so a failed run leaves no half file.
void write_atomically(const std::string& path, const std::string& text) {
  std::string tmp = path + ".eomc-tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw ModelError({path, 0, 0}, "cannot write the output file", exit_io_error);
    f << text;
    if (!f.flush()) {
      std::remove(tmp.c_str());
      throw ModelError({path, 0, 0}, "cannot write the output file", exit_io_error);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw ModelError({path, 0, 0}, "cannot write the output file: " + ec.message(), exit_io_error);
  }
}

std::string render_print(const std::string& model_path, const std::string& format) {
  Derivation d = derive_model_file(model_path);
  if (format == "appendix-c") return appendix_c_listing(d.solved);
  if (format == "latex") return latex_matrices(*d.model, d.lagrange);
  if (format == "markdown") return markdown_matrices(*d.model, d.lagrange);
  if (format == "json") return json_matrices(*d.model, d.solved);
  internal_bug("unhandled format " + format);
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"eomc: equations-of-motion compiler for linear lumped-mass vibration models"};
  app.require_subcommand(1);
  std::string model_path, format = "appendix-c", output;
  CLI::App* print = app.add_subcommand("print", "derive a model's equations of motion and print them");
  print->add_option("model", model_path, "model file (TOML)")->required();
  print->add_option("-f,--format", format, "appendix-c (default), latex, markdown or json")
      ->check(CLI::IsMember({"appendix-c", "latex", "markdown", "json"}));
  print->add_option("-o,--output", output, "write to this file instead of standard output");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::ostringstream o, er;
    int code = app.exit(e, o, er);
    out << o.str();
    err << er.str();
    return code == 0 ? exit_ok : exit_usage;
  }

  try {
    std::string text;
    if (print->parsed()) text = render_print(model_path, format);
    if (output.empty()) out << text << std::flush;
    else write_atomically(output, text);
    return exit_ok;
  } catch (const ModelError& e) {
    err << e.diagnostic() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    err << "eomc bug: unexpected exception: " << e.what() << "\n";
    return exit_internal;
  }
}

}  // namespace eomc
