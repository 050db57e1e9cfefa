# One GoogleTest program per module folder: tests/<module>/*.cpp -> test_<module>.
# tests/support/ holds the shared generators and the mesh validity checker.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(REMOVE_ITEM SUPPORT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/support/paths.cpp)
add_library(frontmesh_test_support STATIC ${SUPPORT_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/paths.cpp)
target_include_directories(frontmesh_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                         ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(frontmesh_test_support PUBLIC frontmesh GTest::gtest fmt::fmt frontmesh_flags)
target_compile_definitions(frontmesh_test_support PUBLIC
  FRONTMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FRONTMESH_CLI="$<$<TARGET_EXISTS:frontmesh_cli>:$<TARGET_FILE:frontmesh_cli>>")

find_library(GMP_LIBRARY gmp)
find_library(GMPXX_LIBRARY gmpxx)
find_path(GMP_INCLUDE_DIR gmpxx.h)

file(GLOB TEST_MODULES LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(module ${TEST_MODULES})
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module} OR module STREQUAL "support"
     OR module STREQUAL "python" OR module STREQUAL "data" OR module STREQUAL "install")
    continue()
  endif()
  file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT module_sources)
    continue()
  endif()
  add_executable(test_${module} ${module_sources})
  target_link_libraries(test_${module} PRIVATE frontmesh_test_support GTest::gtest_main)
  if(module STREQUAL "predicates")
    if(NOT GMP_LIBRARY OR NOT GMPXX_LIBRARY)
      message(FATAL_ERROR "the predicate tests need GMP (Debian: libgmp-dev)")
    endif()
    target_include_directories(test_${module} PRIVATE ${GMP_INCLUDE_DIR})
    target_link_libraries(test_${module} PRIVATE ${GMPXX_LIBRARY} ${GMP_LIBRARY})
  endif()
  if(module STREQUAL "expression")
    target_link_libraries(test_${module} PRIVATE muparser::muparser)
  endif()
  if(module STREQUAL "plot")
    target_link_libraries(test_${module} PRIVATE PkgConfig::CAIRO)
  endif()
  gtest_discover_tests(test_${module} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# The installed tree works for a consumer project (find_package and pkg-config).
set(install_link_flags "")
if(FRONTMESH_SANITIZE)
  set(install_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test "-DLINK_FLAGS=${install_link_flags}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install.consumer PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
