# Installing eomc: the command, the runtime library and its headers, cmake/eomc.cmake and the
# CMake package (eomcConfig.cmake, its version file, the exported targets eomc::eomc and
# eomc::runtime), so that a project builds models with find_package(eomc) alone; and the Debian
# package of all that (cpack -G DEB).
include(CMakePackageConfigHelpers)
# `cmake --install` and cpack install what is built; they do not build the tests and benchmarks first.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
set(EOMC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/eomc)

install(TARGETS eomc EXPORT eomc-targets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT eomc-targets NAMESPACE eomc:: DESTINATION ${EOMC_CMAKE_DIR})
configure_package_config_file(cmake/eomcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/eomcConfig.cmake
  INSTALL_DESTINATION ${EOMC_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/eomcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/eomcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/eomcConfigVersion.cmake
              cmake/eomc.cmake
        DESTINATION ${EOMC_CMAKE_DIR})

# The .deb: Depends are the shared libraries the eomc command links, as dpkg-shlibdeps finds
# them (libginac11, libcln6, libfmt9, libstdc++6, ...), and the -dev packages a consumer's build
# needs for eomc::runtime's public dependencies and the generated code (Eigen, fmt, SUNDIALS) and a
# compiler for `eomc simulate --compile`.
set(CPACK_PACKAGE_NAME eomc)
set(CPACK_PACKAGE_VENDOR "eomc")
set(CPACK_PACKAGE_CONTACT "eomc maintainers <eomc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "equations-of-motion compiler for linear lumped-mass vibration models")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_STRIP_FILES ON)  # the command without its debug information (the static library keeps its symbols)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev, libfmt-dev, libsundials-dev, g++")
if(EOMC_PYTHON)  # the Python module (python/CMakeLists.txt) imports NumPy
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3, python3-numpy")
endif()
set(CPACK_GENERATOR DEB)
include(CPack)
