# Tests of the 3-D viewer's pages (view/); view_browser_test loads them in
# headless chromium.
add_library(kg_view_test_data STATIC view_test_data.cc)
target_include_directories(kg_view_test_data PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kg_view_test_data PRIVATE kg::learn_ppf kg::bundle kg::grasp kg::cloud_io
                      kg::sim_camera kg::sim_scene kg_ppf_test_shapes)
kg_add_test(base64_test.cc DEPS kg::view)
kg_add_test(view_page_test.cc DEPS kg::view kg_ppf_test_shapes)
kg_add_test(bundle_view_test.cc DEPS kg::view kg::bundle kg_view_test_data)
kg_add_test(detection_view_test.cc DEPS kg::view kg_view_test_data)
kg_add_test(view_browser_test.cc DEPS kg::view kg::common kg_view_test_data kg_test_cli kg_ppf_test_shapes kg_png
            TIMEOUT 300)
add_dependencies(view_browser_test kgrasp)
