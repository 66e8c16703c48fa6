# kg::view: self-contained HTML pages with a 3-D view (three.js) of a bundle,
# of a cloud with what was detected in it, and of a simulated episode, for the
# CLI (never the runtime). It uses the runtime and the simulator's scene and
# episode types.
#
# three.js and esbuild come from the npm registry, pinned in
# third_party/js/package-lock.json and installed into third_party/js/node_modules
# by scripts/install_deps.sh. At build time esbuild bundles js/viewer.js with
# three.js into one minified script, and embed_script.cmake turns it into a
# C++ string (viewer_script.h): the pages inline it and open offline.
set(_js ${PROJECT_SOURCE_DIR}/third_party/js)
set(_esbuild ${_js}/node_modules/.bin/esbuild)
if(NOT EXISTS ${_esbuild} OR NOT EXISTS ${_js}/node_modules/three/package.json)
  message(FATAL_ERROR "view/ needs three.js and esbuild in ${_js}/node_modules: run scripts/install_deps.sh")
endif()
file(READ ${_js}/node_modules/three/package.json _three_package)
string(JSON _three_version GET "${_three_package}" version)

set(_bundle ${CMAKE_CURRENT_BINARY_DIR}/viewer.min.js)
add_custom_command(
  OUTPUT ${_bundle}
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${_js}/node_modules
          ${_esbuild} ${CMAKE_CURRENT_SOURCE_DIR}/js/viewer.js --bundle --minify --format=iife
          --target=es2020 --charset=ascii --legal-comments=none --log-level=warning
          --outfile=${_bundle}
  DEPENDS js/viewer.js ${_js}/package-lock.json ${_js}/node_modules/three/package.json
  COMMENT "Bundling the viewer script with three.js ${_three_version}")
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/viewer_script_data.cc)
add_custom_command(
  OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${_bundle} -DOUTPUT=${_embedded} -DTHREE_VERSION=${_three_version}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_script.cmake
  DEPENDS ${_bundle} embed_script.cmake
  COMMENT "Embedding the viewer script")

kg_add_library(NAME view
  SOURCES ${_embedded} base64.cc view_page.cc bundle_view.cc detection_view.cc episode_view.cc
  PUBLIC_DEPS kg::perception kg::pipeline kg::sim_episode kg::sim_scene kg::grasp kg::geometry
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS kg::bundle kg::common)
