// Errors a user can make in a model file, and eomc's documented exit codes.
#pragma once

#include <stdexcept>
#include <string>

#include "model/model_ir.hpp"

namespace eomc {

// Exit codes of the eomc command (listed in the README).
enum ExitCode : int {
  exit_ok = 0,
  exit_usage = 1,        // bad command line
  exit_model_error = 2,  // the model file is wrong (syntax, symbols, physics checks)
  exit_unsupported = 3,  // the model uses a feature this version cannot derive yet
  exit_check_failed = 4, // the Lagrange and Newton-Euler routes give different equations
  exit_io_error = 5,     // a file could not be read or written
  exit_run_failed = 6,   // a simulation failed (blow-up, tolerance not met, non-finite result)
  exit_internal = 70,    // an eomc bug
};

// A user's mistake in a model file: carries file:line:col and renders as a one-line diagnostic.
class ModelError : public std::runtime_error {
 public:
  ModelError(SourceLoc loc, std::string message, int exit_code = exit_model_error);
  const SourceLoc& where() const { return loc_; }
  int exit_code() const { return exit_code_; }
  // "file:line:col: error: message"
  std::string diagnostic() const;

 private:
  SourceLoc loc_;
  std::string message_;
  int exit_code_;
};

// A feature named by the format but not derivable yet: a ModelError with its own exit code.
inline ModelError unsupported(SourceLoc loc, const std::string& what) {
  return ModelError(std::move(loc), what + " is not supported yet", exit_unsupported);
}

// A bad command-line option (or Python argument) value: located at the option, exit code 1.
inline ModelError usage_error(const std::string& option, const std::string& what) {
  return ModelError({option, 0, 0}, what, exit_usage);
}

// An internal invariant failed: this is an eomc bug, not a user error.
[[noreturn]] void internal_bug(const std::string& what);

}  // namespace eomc
