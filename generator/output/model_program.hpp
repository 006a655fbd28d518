// A checked derivation as a runtime model program (rt::ModelProgram): the symbolic matrices
// compiled to stack programs of the parameters, so that a study evaluates any number of
// parameter points numerically, on any number of threads, without re-deriving.
#pragma once

#include "derive/pipeline.hpp"
#include "eomc/force_law_model.hpp"
#include "eomc/model_program.hpp"
#include "output/program_compiler.hpp"

namespace eomc {

// Variables: the plain parameters (defaults: the derivation's values), then the derived ones.
rt::ModelProgram compile_model_program(const Derivation& d);

// A model with gravity or force laws as its nonlinear program: the routes' own system (inputs
// [y; y'; F; gravity; tensions]) and every law, for rt::ForceLawModel.
rt::NonlinearProgram compile_nonlinear_program(const Derivation& d);

// The variables of model programs: plain parameters, then derived ones, in model order.
ProgramSymbols parameter_variables(const Derivation& d);

}  // namespace eomc
