# Example application: links the generated tractor solver and runs the bump scenario.
add_executable(tractor_bump tractor_bump.cpp)
target_link_libraries(tractor_bump PRIVATE eomc_model_tractor eomc_runtime)
