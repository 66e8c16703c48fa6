# `kgrasp bench bundles`: corrupted copies of model bundles(a byte changed,
#the file cut short), each loaded by the runtime in a child process.
kg_add_library(NAME bench_corruption SOURCES bundle_corruption.cc PUBLIC_DEPS
                   nlohmann_json::nlohmann_json PRIVATE_DEPS kg::pipeline kg::common)
