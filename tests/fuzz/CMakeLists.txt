# libFuzzer targets (EOMC_FUZZ=ON, clang): one per parser, run by scripts/fuzz.sh. The model
# loader, expression and condition targets need only the model stage; the scenario target the
# analysis stage, where the scenario loader lives.
foreach(target model_loader expression conditions scenario)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE EOMC_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
endforeach()
target_link_libraries(fuzz_model_loader PRIVATE eomc_model)
target_link_libraries(fuzz_expression PRIVATE eomc_model)
target_link_libraries(fuzz_conditions PRIVATE eomc_model)
target_link_libraries(fuzz_scenario PRIVATE eomc_analysis)
add_custom_target(eomc_fuzz DEPENDS fuzz_model_loader fuzz_expression fuzz_conditions fuzz_scenario)
