// Beam cross-sections evaluated at the parameter values and checked (positive, a wall inside
// the tube), for the stress outputs; the stiffness of a section stays its EI and JG.
#pragma once

#include <ginac/ginac.h>

#include "eomc/section_stress.hpp"
#include "model/model_ir.hpp"

namespace eomc {

class SymbolTable;

// The section of beam element `e` at `values`. Throws ModelError at the offending expression
// (file:line:col): a value that is not a positive real number, a tube wall beyond the outer
// radius (wall = radius is a solid bar).
rt::SectionProperties evaluate_beam_section(const SymbolTable& symbols, const GiNaC::exmap& values, const Element& e,
                                            const BeamSection& s);

// Every beam section of the model evaluated and checked, so that a bad section is an error of
// every command, not only of the one that asks for stresses.
void require_valid_beam_sections(const SymbolTable& symbols, const GiNaC::exmap& values);

}  // namespace eomc
