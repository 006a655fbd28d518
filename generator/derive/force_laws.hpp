// Nonlinear springs and gravity in the derivation. Both routes carry the weight and every
// nonlinear spring's tension T as load columns (SymbolTable::loads()): the check then proves
// the lever arms of the tensions and the generalized weights identical. Here: the springs'
// elongations and laws, the static equilibrium, and the linearization about it (each law's
// tangent), which is the model that print, modes and the frequency-domain commands use.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "derive/kinematics.hpp"
#include "derive/linear_system.hpp"
#include "derive/newton_euler_route.hpp"
#include "eomc/force_law.hpp"
#include "model/symbols.hpp"

namespace eomc {

// A spring with a force law (or switched by a contact), symbolic in the parameters.
struct NonlinearElement {
  std::string name;
  SourceLoc loc;
  const Spring* spring = nullptr;  // in the derivation's model
  rt::ForceLaw::Kind kind = rt::ForceLaw::Kind::linear;
  GiNaC::ex k, c;                  // stiffness and damping (0 without)
  GiNaC::ex clearance, bound, rebound;
  std::vector<GiNaC::ex> coefficients;
  GiNaC::symbol e{"e"}, e_dot{"e_dot"};
  GiNaC::ex force;                 // expression law, in e and e_dot
  GiNaC::ex elongation;            // the extension: linear form in the coordinates and road inputs
  size_t column = 0;               // its tension's load column
  int switched_by = -1;            // index of the contact that switches it off
};

// Every nonlinear spring of the model, in model order. Throws ModelError for a law on a spring
// whose elongation moves a massless coordinate, and for laws in a model with [bonds].
std::vector<NonlinearElement> nonlinear_elements(const SymbolTable& symbols, const Kinematics& kin);

// The law of an element at numeric parameter values, for rt::evaluate_law.
rt::ForceLaw numeric_law(const NonlinearElement& el, const GiNaC::exmap& values);

// The static equilibrium under gravity (coordinates from the unstressed reference), with the
// nonlinear springs' laws: K q = W + sum_k b_k T_k(e_k(q), 0), by Newton's method on the exact
// tangent. `q` covers every coordinate (massless ones too).
struct StaticEquilibrium {
  std::vector<double> q;
  std::vector<double> elongation, tension;  // per nonlinear element
  std::vector<std::string> neutral;         // coordinates of the directions held at the reference (nothing loads or holds them)
  int iterations = 0;
};
StaticEquilibrium static_equilibrium(const SymbolTable& symbols, const LinearSystem& routes,
                                     const std::vector<NonlinearElement>& elements, const GiNaC::exmap& values);

// A law's tangent at the static state: T ~ T_s + k (e - e_s) + c e'. `undefined` names why the
// tangent does not exist there (a contact exactly at zero preload; asymmetric damping at rest),
// with the branch used instead.
struct LawTangent {
  GiNaC::ex k, c;
  std::string undefined;
};
std::vector<LawTangent> law_tangents(const std::vector<NonlinearElement>& elements, const StaticEquilibrium& statics,
                                     const GiNaC::exmap& values);

// The system about the static equilibrium: every tension replaced by its tangent's linear form,
// the weight dropped (it is balanced by the static forces), and those load columns removed.
LinearSystem linearize(const LinearSystem& routes, const SymbolTable& symbols, const std::vector<NonlinearElement>& elements,
                       const std::vector<LawTangent>& tangents);
InteractionSystem linearize(const InteractionSystem& sys, const SymbolTable& symbols,
                            const std::vector<NonlinearElement>& elements, const std::vector<LawTangent>& tangents);

}  // namespace eomc
