# The command-line front end: `kgrasp` (the lean runtime's commands, and the
# dispatcher) and four helper executables it hands the other commands to,
# git-style (cli/command_table.h). Each cmd_*.cc parses arguments, calls the
# libraries and prints; each executable links only the libraries its
# commands use.
kg_add_library(NAME cli
  SOURCES command_registry.cc command_table.cc progress_line.cc
  PUBLIC_DEPS CLI11::CLI11
  PRIVATE_DEPS kg::bundle kg::common)

# kg_add_cli(<program> SOURCES <cmd_*.cc...> DEPS <targets...>)
function(kg_add_cli PROGRAM)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${PROGRAM} ${ARG_SOURCES})
  target_compile_options(${PROGRAM} PRIVATE ${KG_WARNINGS})
  target_link_libraries(${PROGRAM} PRIVATE kg::cli ${ARG_DEPS})
  set_target_properties(${PROGRAM} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()

kg_add_cli(kgrasp-build
  SOURCES helper_main.cc mesh_flags.cc cmd_models.cc cmd_mesh_info.cc cmd_bundle_build.cc cmd_bundle_inspect.cc
          cmd_graspdb_build.cc
  DEPS kg::models kg::bundle_compiler kg::graspdb kg::grasp kg::bundle kg::common nlohmann_json::nlohmann_json)
kg_add_cli(kgrasp-learn
  SOURCES helper_main.cc cmd_learn_seds.cc cmd_learn_cds.cc cmd_learn_verify.cc cmd_demos_reach.cc
          cmd_demos_clean.cc cmd_cds_rollout.cc cmd_ds_evaluate.cc cmd_ds_rollout.cc
  DEPS kg::seds kg::lpvds kg::cds kg::demos_io kg::dynamics kg::bundle kg::common)
kg_add_cli(kgrasp-sim
  SOURCES helper_main.cc cmd_sim_scene.cc cmd_sim_grasp.cc cmd_run.cc cmd_view.cc
  DEPS kg::view kg::perception kg::bench_experiment kg::bench_sim kg::sim_episode kg::sim_physics kg::sim_camera kg::sim_scene
       kg::pipeline kg::arm kg::grasp kg::bundle kg::cloud_io kg::common nlohmann_json::nlohmann_json)
kg_add_cli(kgrasp-bench
  SOURCES helper_main.cc cmd_experiment.cc cmd_bench_ppf.cc cmd_bench_lasa.cc cmd_bench_cds.cc
          cmd_bench_graspdb.cc cmd_bench_sim.cc cmd_bench_bundles.cc cmd_bench_kill.cc cmd_bench_openset.cc
  DEPS kg::bench_experiment kg::bench_ppf kg::bench_lasa kg::bench_cds kg::bench_graspdb kg::bench_sim
       kg::bench_corruption
       kg::pipeline kg::arm kg::common)
kg_add_cli(kgrasp
  SOURCES main.cc cmd_detect.cc
  DEPS kg::perception kg::ppf kg::segmentation kg::cloud_io kg::common nlohmann_json::nlohmann_json)
# `kgrasp` runs the helpers: building it builds them.
add_dependencies(kgrasp kgrasp-build kgrasp-learn kgrasp-sim kgrasp-bench)
