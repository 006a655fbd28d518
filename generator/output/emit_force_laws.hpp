// Emission of a model with gravity or force laws (emit_force_laws.cpp).
#pragma once

#include <string>
#include <vector>

#include "derive/pipeline.hpp"
#include "output/emit_cpp.hpp"

namespace eomc {

// The header and source of System (the linear part: the routes' own system, inputs
// [y; y'; F; gravity; tensions]) and NonlinearSystem (System closed by the laws, an
// rt::NonlinearModel; factory eomc_create_nonlinear_<model>).
std::vector<EmittedFile> emit_nonlinear_model(const Derivation& d, const std::string& banner_path, const std::string& model_bytes);

}  // namespace eomc
