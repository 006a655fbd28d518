// Compiling emitted code on the fly: a shared library per model, cached by content hash.
#pragma once

#include <memory>
#include <ostream>
#include <string>

#include "derive/multibody_equations.hpp"
#include "derive/pipeline.hpp"
#include "eomc/generated_model.hpp"
#include "eomc/multibody_model.hpp"
#include "eomc/nonlinear_model.hpp"

namespace eomc {

// Emits the model's solver, compiles it with the system compiler ($CXX or c++) into a shared
// library under the cache ($EOMC_CACHE_DIR, else $XDG_CACHE_HOME/eomc, else ~/.cache/eomc)
// named by the hash of the emitted text and the compile command, loads it and returns the
// model. A cached library is reused without compiling. The library stays loaded while the
// returned pointer lives. Compiler failures are ModelErrors naming the command. Concurrent
// builds of one model into one cache (processes or threads) each compile in a build directory of
// their own and rename the library into place atomically, so both succeed; a cached library that
// does not load (truncated, corrupt, without its factory) is rebuilt once.
std::shared_ptr<rt::GeneratedModel> compile_and_load(const Derivation& d, const std::string& model_path,
                                                     const std::string& model_bytes, std::ostream& log);
// The same for a model with gravity or force laws: its NonlinearSystem (emit_force_laws.hpp).
std::shared_ptr<rt::NonlinearModel> compile_and_load_nonlinear(const Derivation& d, const std::string& model_path, const std::string& model_bytes,
                                                               std::ostream& log);

// The same for a large-motion model: its emitted MultibodySystem (emit_multibody.hpp), with the
// model's parameter values. `model_path` names it in the banner and in diagnostics.
std::shared_ptr<rt::MultibodyModel> compile_and_load_multibody(const MultibodyEquations& eq, const std::string& model_path,
                                                               const std::string& model_bytes, std::ostream& log);

}  // namespace eomc
