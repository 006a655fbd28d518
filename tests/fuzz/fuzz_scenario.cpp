// libFuzzer target: a scenario file read against the quarter car, its inputs compiled for the runtime.
#include <cstddef>
#include <cstdint>
#include <string>

#include "analysis/scenario.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "model/source_file.hpp"
#include "model/symbols.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const eomc::Model model = eomc::load_model(EOMC_TEST_DATA "/models/quarter_car.toml");
  static const eomc::SymbolTable symbols(model);
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    eomc::Scenario s = eomc::load_scenario_from_string(text, "fuzz.toml", model);
    eomc::compile_inputs(s, symbols);
  } catch (const eomc::ModelError&) {
  }
  return 0;
}
