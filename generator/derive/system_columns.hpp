// Where each motion symbol's coefficient goes in a LinearSystem, and the sparse collection of
// linear forms into it: one walk over a form's terms instead of a derivative per symbol.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include <ginac/ginac.h>

#include "derive/linear_form.hpp"
#include "derive/linear_system.hpp"
#include "model/symbols.hpp"

namespace eomc {

class SystemColumns {
 public:
  // The columns of `sys` in the sense of the left-hand side M q'' + C q' + K q - B_y y - B_ydot y'
  // - B_F F: q'' -> M, q' -> C, q -> K (sign +1), then one block per input (sign -1).
  SystemColumns(const SymbolTable& s, LinearSystem& sys);

  // Adds `sign` times the coefficients of the expanded linear form `lhs` to row r. False when
  // a term is not a motion symbol times a coefficient free of motion symbols.
  bool add(size_t row, const GiNaC::ex& lhs, int sign = 1);
  // Writes every collected entry into the system (replacing it), expanded if asked, and
  // forgets them.
  void write(bool expand = false);
  // add, then write.
  bool assign(size_t row, const GiNaC::ex& lhs, int sign = 1);

 private:
  struct Column {
    GiNaC::matrix* m;
    unsigned col;
    int sign;
  };
  void block(const std::vector<GiNaC::symbol>& symbols, GiNaC::matrix& m, int sign);

  std::vector<GiNaC::symbol> symbols_;
  std::vector<Column> columns_;  // parallel to symbols_
  SymbolIndex index_{{}};
  std::map<std::pair<size_t, size_t>, GiNaC::exvector> entries_;  // (column, row) -> terms
};

}  // namespace eomc
