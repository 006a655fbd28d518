// libFuzzer target: a model file through the loader, its `when` conditions and the symbol table (no derivation).
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/conditions.hpp"
#include "model/evaluate.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/symbols.hpp"

// Every input either loads or is a ModelError; any other exception or a crash is a bug.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    eomc::Model m = eomc::load_model_from_string(text, "fuzz.toml");
    eomc::apply_conditions(m, {});
    if (m.bonds) return 0;  // the bond stage belongs to the derivation
    eomc::SymbolTable symbols(m);
    GiNaC::exmap values = symbols.parameter_values();
    eomc::require_positive_lengths(symbols, values);
    eomc::require_evaluable_items(symbols, values);
    eomc::require_possible_values(symbols, values);
  } catch (const eomc::ModelError&) {
  }
  return 0;
}
