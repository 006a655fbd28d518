// The Newton-Euler route: force and moment balances of every body, with the forces of the
// elements at their attachment points (lever arms from the points' positions), reactions at
// connections, massless beam sections in compliance form, Hooke's law for springs.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "derive/gauss_jordan.hpp"
#include "derive/kinematics.hpp"
#include "derive/linear_system.hpp"
#include "model/symbols.hpp"

namespace eomc {

// One body's, element's or load's share of a derived system, to name the model items behind
// an entry where the two routes differ.
// The share is built when asked (only where the routes differ, or for a body's kinetic
// energy): a dense system per part would cost O(n^2) for each of a large model's parts. It
// refers to the SymbolTable the route was derived with.
struct RoutePart {
  std::string kind;  // "body", "element" or "load"
  std::string name;
  std::function<LinearSystem()> contribution;
};

// A sparse matrix of expressions: its size and, per row, the nonzero entries by column.
struct SparseExMatrix {
  SparseExMatrix() = default;
  SparseExMatrix(unsigned rows, unsigned cols) : cols_(cols), rows_(rows) {}
  unsigned rows() const { return static_cast<unsigned>(rows_.size()); }
  unsigned cols() const { return cols_; }
  const std::map<unsigned, GiNaC::ex>& row(unsigned i) const { return rows_[i]; }
  GiNaC::ex operator()(unsigned i, unsigned j) const;
  void add(unsigned i, unsigned j, const GiNaC::ex& v);  // entry (i, j) += v
  GiNaC::matrix dense() const;

 private:
  unsigned cols_ = 0;
  std::vector<std::map<unsigned, GiNaC::ex>> rows_;
};

// A reaction that would do work: the body motions let a connection (or the axially rigid
// direction of a beam section) move in a direction it is declared to constrain.
struct WorkingReaction {
  std::string owner;      // connection or element name
  std::string direction;  // "FX".."MZ" or "axial"
  GiNaC::ex relative_motion;
  SourceLoc loc;
};

// The thesis's eqs 97-98: E z = H w with z = [interaction forces and moments; accelerations]
// and w = [q; q'; y; y'; F]. Rows: body balances, static balances of massless sections,
// compliance of sections, Hooke's law of springs and torsion elements.
struct InteractionSystem {
  std::vector<std::string> unknowns;   // interaction names, then "<coordinate>_ddot"
  std::vector<std::string> equations;  // a label per row
  SparseExMatrix E, H;  // sparse: a large model has tens of thousands of rows, a few entries each
  size_t n_interactions = 0;
};

struct NewtonEulerResult {
  // The balances projected on the coordinates (virtual power of the forces at their points;
  // reactions drop out because they do no work): the same form as the Lagrange route's result.
  LinearSystem system;
  std::vector<RoutePart> parts;
  std::vector<WorkingReaction> working_reactions;
  // The thesis-style system of interaction forces; formed only when every element acts at
  // points on bodies and no coordinate is massless (full_system), otherwise the route is the
  // projection alone.
  bool full_system = true;
  InteractionSystem interactions;
  // Per body, in model order, its six balances "sum of forces - m a = 0" (X, Y, Z) and
  // "sum of moments about G - J alpha = 0" (X, Y, Z), in interaction and acceleration symbols.
  std::vector<std::array<GiNaC::ex, 6>> body_balances;
};

NewtonEulerResult derive_newton_euler(const SymbolTable& symbols, const Kinematics& kin);

// The interaction system solved exactly at numeric parameter values by Gauss-Jordan
// (thesis eqs 99-100): every unknown as a linear function of w.
struct SolvedInteractions {
  std::vector<std::string> unknowns;
  GiNaC::matrix Z;  // rows: unknowns; columns: w, as in SolvedSystem::G
  GiNaC::matrix G;  // the acceleration rows of Z
  size_t n_interactions = 0;
};

// Throws ModelError when the system is singular (a mechanism, or a reaction that no body can
// carry), naming the unknown without a pivot.
SolvedInteractions solve_interactions(const SymbolTable& symbols, const InteractionSystem& sys,
                                      const GiNaC::exmap& values);
// The acceleration rows G alone (what the route check compares): the interaction rows of Z
// are never formed densely.
GiNaC::matrix solve_interaction_accelerations(const SymbolTable& symbols, const InteractionSystem& sys,
                                              const GiNaC::exmap& values);

}  // namespace eomc
