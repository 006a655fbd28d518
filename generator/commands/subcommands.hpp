// The subcommands of eomc, one file each: each declares its options on the app and returns the
// action that runs it (parse options -> analysis -> write files).
#pragma once

#include "commands/command_options.hpp"

namespace eomc {

Subcommand add_print_command(CLI::App& app);     // print_command.cpp
Subcommand add_check_command(CLI::App& app);     // check_command.cpp
Subcommand add_emit_command(CLI::App& app);      // emit_command.cpp
Subcommand add_simulate_command(CLI::App& app);  // simulate_command.cpp (studies: study_command.cpp)
Subcommand add_modes_command(CLI::App& app);     // modes_command.cpp (sweeps: sweep_command.cpp)
Subcommand add_frf_command(CLI::App& app);       // frf_command.cpp
Subcommand add_psd_command(CLI::App& app);       // psd_command.cpp
Subcommand add_statics_command(CLI::App& app);   // statics_command.cpp
Subcommand add_view_command(CLI::App& app);      // view_command.cpp

}  // namespace eomc
