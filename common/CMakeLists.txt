# Helpers shared by the estimator's programs and the simulator (host only).
# toml_reader.hpp is header-only; its users add this directory themselves.

# Atomic, durable file writes (temp file, fsync, rename, fsync directory;
# FIFOs and devices in place).
add_library(malt_files atomic_file.cpp file_kind.cpp)
target_include_directories(malt_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
malt_warnings(malt_files)
