// Human and machine renderings of derived equations: Appendix C listing, LaTeX, Markdown, JSON.
#pragma once

#include <string>

#include "derive/bonds.hpp"
#include "derive/linear_system.hpp"
#include "model/model_ir.hpp"

namespace eomc {

// JSON text of a string (escaped, quoted) and of a list of names.
std::string json_string(const std::string& s);
std::string json_names(const std::vector<std::string>& v);

// Column labels of the listing, as the thesis's TRB printed them: X1, VX1, AX1, FDB1, Y11, YD11.
std::string listing_name_x(const std::string& coordinate);
std::string listing_name_v(const std::string& coordinate);
std::string listing_name_a(const std::string& coordinate);
std::string listing_name_input(const std::string& input);
std::string listing_name_input_rate(const std::string& input);

// The equations solved for the accelerations in the layout of the tractor thesis's Appendix C:
// "EQUATION i", then "1.0 AXi =+(coef)X.. +(coef)VX.. +(coef)FDB.. +(coef)Y.. +(coef)YD..",
// three terms a line, coefficients with four decimals, terms with |coef| <= 0.0001 omitted.
std::string appendix_c_listing(const SolvedSystem& s);

// The interaction forces and moments of the Newton-Euler route (rows of Z named `names`) in the
// same layout: "FORCE i" then "1.0 NAME =+(coef)X.. ...".
std::string interaction_listing(const SolvedSystem& s, const std::vector<std::string>& names, const GiNaC::matrix& Z);

// The same as JSON: {"model", "file", "units", "equation", "forces": {"rows": names, "columns": the
// columns of G, "values": Z}}.
std::string json_interactions(const Model& model, const SolvedSystem& s, const std::vector<std::string>& names, const GiNaC::matrix& Z);

// Symbolic M, C, K and input matrices (nonzero entries), as a LaTeX document body or Markdown;
// for a model with bonds also its bonds, W and the geometric E, D, U, F (print_bonds.cpp).
std::string latex_matrices(const Model& model, const LinearSystem& sys, const BondReduction* bonds = nullptr);
// The same matrices as one display for a notebook (Jupyter's MathJax: no document, no
// \paragraph): each matrix whole as a bmatrix when neither side exceeds `dense_limit`, else its
// nonzero entries as latex_matrices lists them (a 29 x 29 bmatrix is unreadable).
inline constexpr unsigned notebook_dense_limit = 8;
std::string latex_display(const LinearSystem& sys, unsigned dense_limit = notebook_dense_limit);
std::string markdown_matrices(const Model& model, const LinearSystem& sys, const GiNaC::exmap& values,
                              const BondReduction* bonds = nullptr);

// Numeric M, C, K, input matrices and G with names of every row and column (and the bonds').
std::string json_matrices(const Model& model, const SolvedSystem& s, const BondReduction* bonds = nullptr);

// The bond sections of those documents (print_bonds.cpp).
std::string latex_bonds(const BondReduction& b);
std::string markdown_bonds(const BondReduction& b);
std::string json_bonds(const BondReduction& b);  // ',\n  "bonds": {...}\n' members of the top object

// Calls f(i, j, entry) for every nonzero entry of `m`, row by row.
template <class F>
void for_each_nonzero(const GiNaC::matrix& m, F f) {
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j)
      if (!m(i, j).is_zero()) f(i, j, m(i, j));
}

// Rendering helpers shared by the printers.
std::string latex(const GiNaC::ex& e);
std::string plain(const GiNaC::ex& e);
std::string tex_name(const std::string& name);
std::string json_matrix(const GiNaC::matrix& m, const std::string& indent);  // numeric entries

}  // namespace eomc
