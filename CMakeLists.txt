cmake_minimum_required(VERSION 3.25)
project(frontmesh VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Two-dimensional triangular mesh generator: heap-driven advancing front + frontal Delaunay")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(FRONTMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FRONTMESH_WERROR "Treat warnings as errors" OFF)
option(FRONTMESH_TESTS "Build the GoogleTest suites" ON)
option(FRONTMESH_PYTHON "Build the Python module (needs pybind11)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings and floating point: no -ffast-math anywhere; contractions off so that the exact
# predicates (and everything else) see the IEEE operations the source writes.
add_library(frontmesh_flags INTERFACE)
target_compile_options(frontmesh_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off)
if(FRONTMESH_WERROR)
  target_compile_options(frontmesh_flags INTERFACE -Werror)
endif()
if(FRONTMESH_SANITIZE)
  target_compile_options(frontmesh_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(frontmesh_flags INTERFACE -fsanitize=address,undefined)
endif()

# muparser: only the reference of tests/expression and bench_expression (the library compiles
# MathEval expressions itself, src/sizing/expression.h).
find_package(muparser REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# The library: one folder per pipeline stage under src/ (see docs/architecture.md).
file(GLOB_RECURSE FRONTMESH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(frontmesh ${FRONTMESH_SOURCES})
add_library(frontmesh::frontmesh ALIAS frontmesh)
target_include_directories(frontmesh PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(frontmesh PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(frontmesh PRIVATE fmt::fmt nlohmann_json::nlohmann_json
                                        PkgConfig::CAIRO Threads::Threads
                      PUBLIC $<BUILD_INTERFACE:frontmesh_flags>)
target_compile_definitions(frontmesh PRIVATE FRONTMESH_VERSION="${PROJECT_VERSION}")

if(EXISTS ${PROJECT_SOURCE_DIR}/apps/frontmesh/main.cpp)
  add_executable(frontmesh_cli apps/frontmesh/main.cpp)
  set_target_properties(frontmesh_cli PROPERTIES OUTPUT_NAME frontmesh)
  target_link_libraries(frontmesh_cli PRIVATE frontmesh CLI11::CLI11 fmt::fmt frontmesh_flags)
  target_compile_definitions(frontmesh_cli PRIVATE FRONTMESH_VERSION="${PROJECT_VERSION}")
endif()

# Installation: headers, the library, the command line, a CMake package and a pkg-config file.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS frontmesh EXPORT frontmeshTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET frontmesh_cli)
  install(TARGETS frontmesh_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY include/frontmesh DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT frontmeshTargets NAMESPACE frontmesh:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/frontmesh)
configure_package_config_file(cmake/frontmeshConfig.cmake.in ${PROJECT_BINARY_DIR}/frontmeshConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/frontmesh)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/frontmeshConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/frontmeshConfig.cmake ${PROJECT_BINARY_DIR}/frontmeshConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/frontmesh)
configure_file(cmake/frontmesh.pc.in ${PROJECT_BINARY_DIR}/frontmesh.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/frontmesh.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(FRONTMESH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
if(FRONTMESH_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
