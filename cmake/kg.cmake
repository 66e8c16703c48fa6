# Project-wide CMake helpers: one library target per folder, one test
# executable per *_test.cc file.

set(KG_WARNINGS -Wall -Wextra -Wno-unused-parameter)

# kg_add_library(NAME <name> SOURCES <...> [PUBLIC_DEPS <...>] [PRIVATE_DEPS <...>])
# Builds kg_<name> (alias kg::<name>) with the repository root on the include
# path, so headers are included as "runtime/geometry/pose.h".
function(kg_add_library)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(kg_${ARG_NAME} STATIC ${ARG_SOURCES})
  add_library(kg::${ARG_NAME} ALIAS kg_${ARG_NAME})
  target_include_directories(kg_${ARG_NAME} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(kg_${ARG_NAME} PRIVATE ${KG_WARNINGS})
  target_link_libraries(kg_${ARG_NAME} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# kg_add_subdirectories(): adds every direct subfolder that has a CMakeLists.txt.
macro(kg_add_subdirectories)
  file(GLOB _kg_children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT _kg_children)
  foreach(_kg_child ${_kg_children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_kg_child}
       AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_kg_child}/CMakeLists.txt)
      add_subdirectory(${_kg_child})
    endif()
  endforeach()
endmacro()

# kg_add_test(<file>_test.cc DEPS <targets...> [LABELS <...>] [TIMEOUT s])
# One GoogleTest executable per file; tests are discovered into ctest. The
# working directory is the build tree; KG_SOURCE_DIR and KG_SHARED_DIR are
# compiled in so tests find shipped files and ../shared/data.
function(kg_add_test FILE)
  cmake_parse_arguments(ARG "" "TIMEOUT" "DEPS;LABELS" ${ARGN})
  get_filename_component(_name ${FILE} NAME_WE)
  add_executable(${_name} ${FILE})
  target_compile_options(${_name} PRIVATE ${KG_WARNINGS})
  target_compile_definitions(${_name} PRIVATE
    KG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KG_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    KG_CLI="$<TARGET_FILE:kgrasp>")
  target_link_libraries(${_name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main kg::testing)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${_name}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()

# kg_write_target_manifest(<file>): for each project target a line
# "target <name> <source folder> <linked targets...>" (aliases resolved) and
# a line "source <name> <file>" per source file, for the
# layering test (tests/layering_test.cc), which checks every #include of the
# tree against the folder table and the targets each folder's target links.
function(kg_write_target_manifest FILE)
  set(_dirs ${PROJECT_SOURCE_DIR})
  set(_lines "")
  while(_dirs)
    list(POP_FRONT _dirs _dir)
    get_property(_subdirs DIRECTORY ${_dir} PROPERTY SUBDIRECTORIES)
    list(APPEND _dirs ${_subdirs})
    get_property(_targets DIRECTORY ${_dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(_t ${_targets})
      get_target_property(_type ${_t} TYPE)
      if(_type STREQUAL "INTERFACE_LIBRARY")
        get_target_property(_libs ${_t} INTERFACE_LINK_LIBRARIES)
      else()
        get_target_property(_libs ${_t} LINK_LIBRARIES)
      endif()
      set(_resolved "")
      foreach(_l ${_libs})
        if(TARGET ${_l})
          get_target_property(_aliased ${_l} ALIASED_TARGET)
          if(_aliased)
            set(_l ${_aliased})
          endif()
        endif()
        list(APPEND _resolved ${_l})
      endforeach()
      file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR} ${_dir})
      if(_rel STREQUAL "")
        set(_rel ".")
      endif()
      string(REPLACE ";" " " _resolved "${_resolved}")
      string(APPEND _lines "target ${_t} ${_rel} ${_resolved}\n")
      get_target_property(_sources ${_t} SOURCES)
      if(_sources)
        foreach(_s ${_sources})
          get_filename_component(_abs ${_s} ABSOLUTE BASE_DIR ${_dir})
          file(RELATIVE_PATH _s ${PROJECT_SOURCE_DIR} ${_abs})
          string(APPEND _lines "source ${_t} ${_s}\n")
        endforeach()
      endif()
    endforeach()
  endwhile()
  file(GENERATE OUTPUT ${FILE} CONTENT "${_lines}")
endfunction()
