# `kgrasp bench bundles`: corrupted copies of model bundles (a byte changed,
# the file cut short), each loaded by the runtime in a child process.
# `kgrasp bench kill`: bundle builds killed or stopped by a file-size limit.
kg_add_library(NAME bench_corruption SOURCES bundle_corruption.cc bundle_kill.cc PUBLIC_DEPS
                   nlohmann_json::nlohmann_json PRIVATE_DEPS kg::pipeline kg::bundle kg::viz kg::common)
