cmake_minimum_required(VERSION 3.22)
project(kgrasp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # base_dir makes the cache hit across clones in different folders (CI
  # builds a fresh clone elsewhere on the same machine).
  set(KG_CCACHE ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${KG_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${KG_CCACHE})
endif()

include(cmake/kg.cmake)
include(cmake/dependencies.cmake)

add_subdirectory(viz)
add_subdirectory(runtime)
add_subdirectory(models)
add_subdirectory(learn)
add_subdirectory(grasp_db)
add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(cli)

enable_testing()
add_subdirectory(tests)

kg_write_target_manifest(${CMAKE_BINARY_DIR}/kg_targets.txt)
