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

# The .deb, in three packages: eomc (the command, the runtime library and headers, the CMake
# package; every binary stripped), eomc-dbgsym (the command's debug information, split off by
# CPack under /usr/lib/debug/.build-id) and eomc-dbg (the runtime library with its debug
# information as /usr/lib/debug/lib/libeomc_runtime.a, which eomcConfig.cmake uses for Debug builds).
# Depends of eomc are the shared libraries its binaries link, as dpkg-shlibdeps finds them
# (libginac11, libcln6, libfmt9, libtomlplusplus3, libsundials-cvode6 for nonlinear runs,
# libopenmpi3 when built with MPI for studies over ranks,
# libstdc++6, libgcc-s1, libc6), and the -dev packages a consumer's build needs for
# eomc::runtime's public dependencies and the generated code (Eigen, fmt, SUNDIALS) and a
# compiler for `eomc simulate --compile`. tests/deb_package.sh checks that list against the
# binaries' NEEDED entries.
set(CPACK_PACKAGE_NAME eomc)
set(CPACK_PACKAGE_VENDOR "eomc")
set(CPACK_PACKAGE_CONTACT "eomc maintainers <eomc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "equations-of-motion compiler for linear lumped-mass vibration models")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL eomc dbg)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_EOMC_PACKAGE_NAME eomc)
set(CPACK_DEBIAN_DBG_PACKAGE_NAME eomc-dbg)
set(CPACK_DEBIAN_DBG_PACKAGE_SECTION debug)
set(CPACK_DEBIAN_DBG_PACKAGE_DEPENDS "eomc (= ${PROJECT_VERSION})")
set(CPACK_COMPONENT_DBG_DESCRIPTION "eomc's runtime library with its debug information, for Debug builds of applications")
# Not CPACK_STRIP_FILES: CPack would strip the binaries before the debug-info split saw them.
set(CPACK_DEBIAN_EOMC_DEBUGINFO_PACKAGE ON)
set(CPACK_PRE_BUILD_SCRIPTS ${CMAKE_CURRENT_LIST_DIR}/strip_archives.cmake)
set(CPACK_DEBIAN_EOMC_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_EOMC_PACKAGE_DEPENDS "libeigen3-dev, libfmt-dev, libsundials-dev, g++")
if(EOMC_PYTHON)  # the Python module (python/CMakeLists.txt) imports NumPy
  string(APPEND CPACK_DEBIAN_EOMC_PACKAGE_DEPENDS ", python3, python3-numpy")
endif()
set(CPACK_GENERATOR DEB)
include(CPack)
