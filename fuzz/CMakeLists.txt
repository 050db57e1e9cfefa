# libFuzzer targets (docs/robustness.md), built with clang under AddressSanitizer + UBSan:
#   cmake -S fuzz -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && cmake --build build/fuzz
# (or `make fuzz` / `make fuzz-smoke`). The library's sources are compiled here again with clang,
# without the plotting and file-writing folders the targets do not use.
cmake_minimum_required(VERSION 3.25)
project(frontmesh_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g")

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(muparser REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
file(GLOB_RECURSE LIB_SOURCES CONFIGURE_DEPENDS ${ROOT}/src/*.cpp)
list(FILTER LIB_SOURCES EXCLUDE REGEX "/src/(plot|io)/")
# Instrumented for coverage too, so the fuzzer sees inside the library.
add_library(frontmesh_fuzzlib STATIC ${LIB_SOURCES} ${ROOT}/tests/support/random_models.cpp
                                     ${ROOT}/tests/support/mesh_checker.cpp)
target_include_directories(frontmesh_fuzzlib PUBLIC ${ROOT}/include ${ROOT}/src ${ROOT}/tests)
target_compile_options(frontmesh_fuzzlib PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link -ffp-contract=off
                                                -Wall -Wextra -Wpedantic -Wshadow)
target_compile_definitions(frontmesh_fuzzlib PRIVATE FRONTMESH_VERSION="fuzz")
target_link_libraries(frontmesh_fuzzlib PUBLIC muparser::muparser fmt::fmt nlohmann_json::nlohmann_json
                                               Threads::Threads)

foreach(target geo_reader mesh_model expression)
  add_executable(fuzz_${target} ${target}_fuzzer.cpp)
  target_link_libraries(fuzz_${target} PRIVATE frontmesh_fuzzlib)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE ${SANITIZE} -fsanitize=fuzzer)
endforeach()
