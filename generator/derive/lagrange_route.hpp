// The Lagrange route: energies T, V, F and generalized forces Q, then Lagrange's equation.
#pragma once

#include <vector>

#include <ginac/ginac.h>

#include "derive/kinematics.hpp"
#include "derive/linear_system.hpp"
#include "model/symbols.hpp"

namespace eomc {

// What one body, element or load puts into the energies; the check uses the parts to name
// the model items behind an entry where the routes differ.
struct EnergyPart {
  std::string kind;  // "body", "element" or "load"
  std::string name;
  SourceLoc loc;
  GiNaC::ex T, V, F;
  std::vector<GiNaC::ex> Q;
};

struct Energies {
  GiNaC::ex T;               // kinetic energy, quadratic in the rates
  GiNaC::ex V;               // potential energy of springs and sections, with road inputs
  GiNaC::ex F;               // Rayleigh dissipation function
  std::vector<GiNaC::ex> Q;  // generalized forces by virtual work of the loads
  std::vector<EnergyPart> parts;  // T, V, F, Q are the sums of these
};

// Forms the energies from body motions and element deflections. Explicit deflections in the
// model are used where given (else computed from the points). Throws ModelError when an
// energy would not be a quadratic form, naming the element and its line.
Energies lagrange_energies(const SymbolTable& symbols, const Kinematics& kin);

// Applies Lagrange's equation for non-conservative systems (thesis eq 101),
// d/dt(dT/dq') - dT/dq + dF/dq' + dV/dq = Q, and collects M, C, K and the input matrices.
LinearSystem lagrange_equations(const SymbolTable& symbols, const Energies& energies);
LinearSystem lagrange_equations(const SymbolTable& symbols, const GiNaC::ex& T, const GiNaC::ex& V,
                                const GiNaC::ex& F, const std::vector<GiNaC::ex>& Q);

// A spring's elongation: its explicit deflection, else the points' relative motion along its
// direction, plus the road input that moves a ground end; checked to be a linear form.
GiNaC::ex spring_elongation(const SymbolTable& symbols, const Kinematics& kin, const Element& e, const Spring& s);

// The stiffness of a torsion element: `stiffness`, or JG/L of a section.
GiNaC::ex torsion_stiffness(const SymbolTable& symbols, const Torsion& t, const std::string& who);

// The 4x4 stiffness of a two-node shear-corrected beam (shuttle report Appendix A).
GiNaC::matrix beam2_stiffness(const SymbolTable& symbols, const Beam2& b, const std::string& who);

}  // namespace eomc
