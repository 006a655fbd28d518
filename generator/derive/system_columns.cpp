// Sparse collection of linear forms into the matrices of a LinearSystem.
#include "derive/system_columns.hpp"

namespace eomc {

SystemColumns::SystemColumns(const SymbolTable& s, LinearSystem& sys) {
  block(s.accelerations(), sys.M, 1);
  block(s.rates(), sys.C, 1);
  block(s.coordinates(), sys.K, 1);
  block(s.road(), sys.B_road, -1);
  block(s.road_rates(), sys.B_road_rate, -1);
  block(s.loads(), sys.B_load, -1);
  index_ = SymbolIndex(symbols_);
}

void SystemColumns::block(const std::vector<GiNaC::symbol>& symbols, GiNaC::matrix& m, int sign) {
  for (size_t k = 0; k < symbols.size(); ++k) {
    symbols_.push_back(symbols[k]);
    columns_.push_back({&m, static_cast<unsigned>(k), sign});
  }
}

bool SystemColumns::add(size_t row, const GiNaC::ex& lhs, int sign) {
  if (lhs.is_zero()) return true;
  for (const GiNaC::ex& t : terms_of(lhs)) {
    std::vector<size_t> in = index_.present_in(t);
    if (in.size() != 1) return false;
    GiNaC::ex c = t.diff(index_[in[0]]);
    if (!index_.present_in(c).empty()) return false;
    entries_[{in[0], row}].push_back(sign * columns_[in[0]].sign > 0 ? c : -c);
  }
  return true;
}

void SystemColumns::write(bool expand) {
  for (auto& [at, terms] : entries_) {
    const Column& col = columns_[at.first];
    GiNaC::ex v = GiNaC::add(terms);
    (*col.m)(static_cast<unsigned>(at.second), col.col) = expand ? v.expand() : v;
  }
  entries_.clear();
}

bool SystemColumns::assign(size_t row, const GiNaC::ex& lhs, int sign) {
  if (!add(row, lhs, sign)) return false;
  write();
  return true;
}

}  // namespace eomc
