# A project outside MALT-RT's tree that uses the installed estimator core:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build/consumer && build/consumer/consumer_c 0.03
# (no CMAKE_PREFIX_PATH once libmalt-dev is installed in /usr). The same two
# programs build from a plain Makefile through pkg-config (Makefile here).
# docs/packaging.md; tests/package/consumer_against_install.sh builds both ways.
cmake_minimum_required(VERSION 3.16)
project(malt_consumer LANGUAGES C CXX)

# MALT_CONSUMER_WANTS lets the test ask for a version that must be refused.
set(MALT_CONSUMER_WANTS 0.2 CACHE STRING "malt version to ask find_package for")
find_package(malt ${MALT_CONSUMER_WANTS} REQUIRED)
message(STATUS "malt ${malt_VERSION} from ${malt_DIR}")

add_executable(consumer_c consumer.c)
target_link_libraries(consumer_c PRIVATE malt::malt)

add_executable(consumer_cpp consumer.cpp)
target_link_libraries(consumer_cpp PRIVATE malt::malt)
