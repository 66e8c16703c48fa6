kg_add_library(NAME common
  SOURCES atomic_file.cc bounded_line.cc cpu_clock.cc crc32c.cc file_bytes.cc hash.cc huge_page_heap.cc
  PUBLIC_DEPS Eigen3::Eigen)
