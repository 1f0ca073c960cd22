# Bare-metal float self-test for qemu-system-arm -M mps2-an386 (Cortex-M4F).
# Built by the cortex-m4f preset (MALT_SELFTEST_M4=ON); run it with
# scripts/cross_checks.sh m4.

# Expected values come from Model<double> on the build host, computed at
# build time: tools/gen_selftest_expected.cpp (a host program, outside
# firmware_lib/ because it prints) is compiled with the host C++ compiler
# straight from the library sources, so they always match the code under test.
find_program(MALT_HOST_CXX NAMES c++ g++ clang++ REQUIRED DOC "host C++ compiler for gen_expected")
set(_lib ${PROJECT_SOURCE_DIR}/firmware_lib)
set(_gen_sources ${PROJECT_SOURCE_DIR}/tools/gen_selftest_expected.cpp
    ${_lib}/src/coefficients.cpp ${_lib}/src/gauss_legendre.cpp ${_lib}/src/geometry.cpp
    ${_lib}/src/model.cpp ${_lib}/src/validate.cpp ${_lib}/src/field_range.cpp ${_lib}/src/status.cpp)
file(GLOB _lib_headers CONFIGURE_DEPENDS ${_lib}/include/malt/*.hpp ${_lib}/src/*.hpp ${_lib}/src/*.inc)
set(_expected ${CMAKE_CURRENT_BINARY_DIR}/selftest_expected.inc)
add_custom_command(
  OUTPUT ${_expected}
  # Plain -O2: no -ffast-math or the like, the reference must be IEEE double.
  COMMAND ${MALT_HOST_CXX} -std=c++17 -O2 -I${_lib}/include -I${_lib}/src -I${CMAKE_CURRENT_SOURCE_DIR}
          -o ${CMAKE_CURRENT_BINARY_DIR}/gen_expected ${_gen_sources}
  COMMAND ${CMAKE_CURRENT_BINARY_DIR}/gen_expected ${_expected}
  DEPENDS ${_gen_sources} ${_lib_headers} ${CMAKE_CURRENT_SOURCE_DIR}/selftest_case.hpp
  COMMENT "Host Model<double> reference values for the Cortex-M4F self-test"
  VERBATIM)
# One producer for both executables (generators other than Ninja would
# otherwise run the command once per target, concurrently).
add_custom_target(malt_selftest_expected DEPENDS ${_expected})

set(_ld ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
function(malt_selftest_executable name)
  add_executable(${name} startup.c selftest.cpp)
  add_dependencies(${name} malt_selftest_expected)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(${name} PRIVATE malt)
  # Own vector table and reset handler (startup.c) instead of newlib's crt0.
  target_link_options(${name} PRIVATE -nostartfiles -T${_ld} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${_ld})
  malt_firmware_warnings(${name})
endfunction()

malt_selftest_executable(malt_selftest_m4)
# Negative control: the same program with wrong expected values, which
# cross_checks.sh requires to FAIL (proves failures reach qemu's exit code).
malt_selftest_executable(malt_selftest_m4_negative)
target_compile_definitions(malt_selftest_m4_negative PRIVATE MALT_SELFTEST_NEGATIVE_CONTROL)
