// Emission of a large-motion model's solver: straight-line C++ for M(q), f, the outputs and the
// residual's partials, printed from the model's expression tape (multibody_program.hpp), in a
// class that implements rt::NonlinearModel through rt::MultibodyModel.
#pragma once

#include <string>
#include <vector>

#include "derive/multibody_equations.hpp"
#include "eomc/multibody_model.hpp"
#include "output/emit_cpp.hpp"

namespace eomc {

// <model>_multibody.hpp and <model>_multibody.cpp: namespace eomc::generated::<model> with
// Params (a field per plain parameter, the model's values as defaults), named constants of the
// states, inputs and outputs, and MultibodySystem (an rt::MultibodyModel whose M, f, outputs and
// partials are the emitted code; a `const double` per shared subexpression, each sin and cos
// once); the factory eomc_create_multibody_<model>() returns a new one. Depends only on the
// runtime. Deterministic: the same equations, banner path and bytes give the same text.
// The model, parameter, derived parameter, coordinate and input names must be plain C++
// identifiers and no keyword: anything else is a ModelError. Output names become constants
// with every character outside [A-Za-z0-9_] as '_'.
std::vector<EmittedFile> emit_multibody(const MultibodyEquations& eq, const std::string& banner_path, const std::string& model_bytes);
// The same from a program already built (multibody_program(eq)).
std::vector<EmittedFile> emit_multibody(const rt::MultibodyProgram& program, const std::string& banner_path, const std::string& model_bytes);

}  // namespace eomc
