# Benchmarks and experiments: one library per subfolder, each driven by a
# `kgrasp bench ...` or `kgrasp experiment` command and tested in tests/bench.
# They may use every other part; nothing but cli/ and tests/ uses them.
kg_add_subdirectories()
