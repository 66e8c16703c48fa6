# Tests of the kgrasp commands: they run the executables, so build them first.
kg_add_test(sim_scene_cli_test.cc DEPS kg::bundle kg::cloud_io kg::sim_scene kg_test_cli)
kg_add_test(learn_cli_test.cc DEPS kg::dynamics kg_test_cli)
kg_add_test(learn_real_data_cli_test.cc DEPS Eigen3::Eigen nlohmann_json::nlohmann_json kg::common kg_test_cli)
kg_add_test(models_cli_test.cc DEPS kg::models kg::bundle nlohmann_json::nlohmann_json kg_test_cli)
kg_add_test(detect_cli_test.cc DEPS kg_test_cli kg::learn_ppf kg::bundle kg::cloud_io kg::sim_camera kg::sim_scene kg_ppf_test_shapes
            nlohmann_json::nlohmann_json)
kg_add_test(write_crash_cli_test.cc DEPS kg::common)
kg_add_test(exit_codes_cli_test.cc DEPS kg_test_cli)
kg_add_test(resource_limits_cli_test.cc)
foreach(_t sim_scene_cli_test learn_cli_test learn_real_data_cli_test models_cli_test detect_cli_test
        write_crash_cli_test exit_codes_cli_test resource_limits_cli_test)
  add_dependencies(${_t} kgrasp)
endforeach()
