kg_add_test(ppf_model_folder_test.cc DEPS kg::perception kg::learn_ppf kg::bundle kg_ppf_test_shapes)
kg_add_test(cloud_detection_test.cc DEPS kg::perception kg::learn_ppf kg::sim_camera kg::sim_scene kg_ppf_test_shapes)
kg_add_test(real_clouds_test.cc DEPS kg::perception kg::learn_ppf kg::models kg::cloud_io)
kg_add_test(scene_fit_test.cc DEPS kg::perception kg::learn_ppf kg::sim_camera kg::sim_scene kg_ppf_test_shapes)
