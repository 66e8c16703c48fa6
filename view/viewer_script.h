#pragma once
// The viewer's script, embedded at build time: view/js/viewer.js bundled
// with three.js by esbuild into one minified script (view/CMakeLists.txt,
// view/embed_script.cmake). A page that inlines it needs no network.

#include <string_view>

namespace kg::view {

// The minified script (ASCII, about 0.6 MB).
std::string_view ViewerScript();
// The version of three.js inside it, as pinned by third_party/js/package.json.
std::string_view ThreeJsVersion();

}  // namespace kg::view
