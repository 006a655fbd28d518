// A large-motion model's equations M(q) q'' = f(q, q', t) for people (a listing of every nonzero
// entry, LaTeX, Markdown) and programs (JSON), with sin and cos of each angle named s_q, c_q.
#pragma once

#include <string>

#include "derive/multibody_derivation.hpp"
#include "model/model_ir.hpp"

namespace eomc {

std::string multibody_listing(const Model& model, const MultibodyDerivation& d);
std::string multibody_latex(const Model& model, const MultibodyDerivation& d);
std::string multibody_markdown(const Model& model, const MultibodyDerivation& d);
std::string multibody_json(const Model& model, const MultibodyDerivation& d);

}  // namespace eomc
