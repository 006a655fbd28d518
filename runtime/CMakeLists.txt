# The runtime: numeric side of eomc (Eigen, fmt; never GiNaC). Integrators and modal analysis
# arrive with the emitter (issue 4); for now it holds the shared numeric helpers.
add_library(eomc_runtime INTERFACE)
target_include_directories(eomc_runtime INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eomc_runtime INTERFACE Eigen3::Eigen fmt::fmt)
