// C++ identifiers for the names a model gives its parameters, states, inputs and outputs in the
// emitted solver (Params fields, the state::, input:: and output:: constants).
#pragma once

#include <string>
#include <vector>

#include "model/model_ir.hpp"

namespace eomc {

// A model's name as the emitted identifier: the name itself, every character outside
// [A-Za-z0-9_] (the dots of an output such as "axle.tip.FX") as '_', "n_" before a leading
// digit, and a trailing '_' when the result is a C++ keyword or alternative token, a macro of the
// C and C++ headers an application may include before the solver's (errno, NULL, M_PI, ...), or
// `also_reserved` in that scope (Params for the fields of struct Params).
std::string emitted_identifier(const std::string& name, const std::vector<std::string>& also_reserved = {});

// The identifiers of one scope's names, in order; two names that come out as one identifier
// (say "k.1" and "k_1", or "new" and "new_") are a ModelError naming both, at the second one's
// entry of `locs` (one per name, or a single location for all).
std::vector<std::string> emitted_identifiers(const std::vector<std::string>& names, const std::string& scope, const std::vector<SourceLoc>& locs,
                                             const std::vector<std::string>& also_reserved = {});

// True for the words emitted_identifier() renames (keywords, alternative tokens, standard macros).
bool is_reserved_in_emitted_code(const std::string& identifier);

}  // namespace eomc
