# Google Benchmark programs: every bench/bench_*.cpp becomes a target of the same name.
# Peer programs (CGAL) build only when CGAL is installed (Debian libcgal-dev).
# Plain programs (no Google Benchmark): the paper's Table 1 reproduction.
add_executable(paper_table1 paper_table1.cpp)
target_link_libraries(paper_table1 PRIVATE frontmesh)
target_compile_definitions(paper_table1 PRIVATE FRONTMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_package(benchmark QUIET)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(NOT benchmark_FOUND)
  set(BENCH_SOURCES "")
endif()
foreach(source ${BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE frontmesh benchmark::benchmark benchmark::benchmark_main fmt::fmt)
  if(name STREQUAL "bench_expression")
    target_link_libraries(${name} PRIVATE muparser::muparser)
  endif()
endforeach()

find_package(CGAL QUIET)
if(CGAL_FOUND)
  foreach(name cgal_delaunay cgal_points)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE CGAL::CGAL)
  endforeach()
endif()
