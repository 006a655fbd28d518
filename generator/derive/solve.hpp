// Numeric evaluation of a derived system and its exact solution for the accelerations.
#pragma once

#include <Eigen/Dense>
#include <ginac/ginac.h>

#include "derive/linear_system.hpp"
#include "model/model_ir.hpp"

namespace eomc {

// Substitutes exact parameter values and solves M q'' = [-K, -C, B_y, B_ydot, B_F] [...]
// in exact rational arithmetic. A singular M is a model error naming the coordinates that
// carry no inertia.
// `coordinate_locs` (model order) place the diagnostic at the first coordinate without inertia.
// Massless coordinates (`massless[i]`) are condensed statically first (thesis of the shuttle
// report, eqs 25-29): K_red = K_dd - K_dc K_cc^-1 K_cd and likewise for the inputs; the solved
// system then has the dynamic coordinates only. A massless coordinate that carries damping, or
// a singular K_cc, is a model error naming the coordinates.
SolvedSystem solve_accelerations(const LinearSystem& sys, const GiNaC::exmap& values, const SourceLoc& model_loc,
                                 const std::vector<SourceLoc>& coordinate_locs = {}, const std::vector<bool>& massless = {});
// The same for a system of `model`: its coordinates' locations and massless flags, the model
// file for the diagnostics.
SolvedSystem solve_accelerations(const LinearSystem& sys, const Model& model, const GiNaC::exmap& values);

// An exact numeric GiNaC value as a double, and a numeric matrix as an Eigen one.
double to_double(const GiNaC::ex& e);
Eigen::MatrixXd to_eigen(const GiNaC::matrix& m);

// The matrix at numeric parameter values, exact where the values are (evalf where a special
// function leaves a symbolic value).
GiNaC::matrix numeric_matrix(const GiNaC::matrix& m, const GiNaC::exmap& values);

}  // namespace eomc
