# Helpers shared by the estimator's programs and the simulator (host only).
# toml_reader.hpp is header-only; its users add this directory themselves.

# The file contract of every program (docs/files.md): atomic, durable writes
# (temp file, fsync, rename, fsync directory; streams in place), input files
# checked before they are read, and output directories with one writer.
add_library(malt_files atomic_file.cpp input_file.cpp output_directory.cpp file_kind.cpp)
target_include_directories(malt_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
malt_warnings(malt_files)
