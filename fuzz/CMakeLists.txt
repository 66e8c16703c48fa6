# libFuzzer targets, one per parser of outside input. Built only in a clang
# tree configured with -DKG_FUZZ=ON (every library then carries
# -fsanitize=fuzzer-no-link,address,undefined); `make fuzz` and
# scripts/fuzz.sh build them, seed them from the project's own files and run them.
function(kg_add_fuzzer NAME)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${NAME} ${NAME}.cc fuzz_input_file.cc)
  target_include_directories(${NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${NAME} PRIVATE ${ARG_DEPS})
  target_link_options(${NAME} PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY KG_FUZZERS ${NAME})
endfunction()

kg_add_fuzzer(pcd_fuzzer DEPS kg::cloud_io)
kg_add_fuzzer(ply_fuzzer DEPS kg::cloud_io)
kg_add_fuzzer(demo_csv_fuzzer DEPS kg::demos_io)
kg_add_fuzzer(scene_fuzzer DEPS kg::sim_scene)
kg_add_fuzzer(bundle_fuzzer DEPS kg::pipeline)
kg_add_fuzzer(mesh_fuzzer DEPS kg::models)
kg_add_fuzzer(depth_png_fuzzer DEPS kg::cloud_io)
kg_add_fuzzer(intrinsics_fuzzer DEPS kg::cloud_io)

add_executable(make_seeds make_seeds.cc)
target_link_libraries(make_seeds PRIVATE kg::cloud_io kg::demos_io kg::sim_scene kg::bundle kg::models kg::common)

get_property(_kg_fuzzers GLOBAL PROPERTY KG_FUZZERS)
add_custom_target(fuzzers DEPENDS ${_kg_fuzzers} make_seeds)
