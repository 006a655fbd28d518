// The eomc command line: one subcommand per file (subcommands.hpp), each parsing its options,
// calling the analysis and writing its files.
#include "commands/cli.hpp"

#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <ginac/version.h>

#include "commands/subcommands.hpp"
#include "model/model_error.hpp"

namespace eomc {

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"eomc: equations-of-motion compiler for linear lumped-mass vibration models"};
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("eomc {} (GiNaC {}.{}.{})", EOMC_VERSION, GINACLIB_MAJOR_VERSION,
                                                GINACLIB_MINOR_VERSION, GINACLIB_MICRO_VERSION));
  const Subcommand subcommands[] = {add_print_command(app), add_check_command(app), add_emit_command(app),
                                    add_simulate_command(app), add_modes_command(app), add_frf_command(app),
                                    add_psd_command(app), add_statics_command(app), add_view_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::ostringstream o2, er;
    int code = app.exit(e, o2, er);
    out << o2.str();
    err << er.str();
    return code == 0 ? exit_ok : exit_usage;
  }
  try {
    for (const Subcommand& s : subcommands)
      if (s.app->parsed()) return s.run(out, err);
    internal_bug("no subcommand ran");
  } catch (const ModelError& e) {
    err << e.diagnostic() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    err << "eomc bug: unexpected exception: " << e.what() << "\n";
    return exit_internal;
  }
}

}  // namespace eomc
