# The estimator core: no heap, no exceptions, no RTTI, no I/O.
add_library(malt
  src/coefficients.cpp
  src/gauss_legendre.cpp
  src/geometry.cpp
  src/model.cpp
  src/validate.cpp
  src/field_range.cpp
  src/status.cpp
  src/c_api.cpp
  src/identifier.cpp
  src/identifier_c_api.cpp)
add_library(malt::malt ALIAS malt)
# Installed, the headers are found under the prefix's include/ (packaging/).
target_include_directories(malt PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                PRIVATE src)
# The C++ headers use std::string_view; the library's only dependency is libm.
target_compile_features(malt PUBLIC cxx_std_17)
target_link_libraries(malt PRIVATE m)
target_compile_options(malt PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
malt_firmware_warnings(malt)
if(NOT MALT_FIRMWARE_ONLY)  # hosts may link it into shared objects; MCUs need no PIC
  set_target_properties(malt PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

if(NOT MALT_FIRMWARE_ONLY)
  # Host-only long-double reference quadrature (tests, benchmarks, the table
  # generators in tools/, which sit outside firmware_lib/ because they print).
  add_library(malt_reference reference/reference_coefficients.cpp)
  target_include_directories(malt_reference PUBLIC reference)
  target_link_libraries(malt_reference PUBLIC malt)
  malt_warnings(malt_reference)

  add_executable(gen_slip_line_chebyshev ${PROJECT_SOURCE_DIR}/tools/gen_slip_line_chebyshev.cpp)
  target_link_libraries(gen_slip_line_chebyshev PRIVATE malt_reference)
  add_executable(gen_gauss_legendre ${PROJECT_SOURCE_DIR}/tools/gen_gauss_legendre.cpp)
  # The identifier's error on synthetic runs (docs/identifier.md's table).
  add_executable(identifier_error_table ${PROJECT_SOURCE_DIR}/tools/identifier_error_table.cpp)
  target_include_directories(identifier_error_table PRIVATE ${PROJECT_SOURCE_DIR}/tests/firmware)
  target_link_libraries(identifier_error_table PRIVATE malt)
  malt_warnings(identifier_error_table)
  # Whether σ(φ) covers the error, very cohesive against type C (docs/identifier.md, "Limits").
  add_executable(identifier_coverage ${PROJECT_SOURCE_DIR}/tools/identifier_coverage.cpp)
  target_link_libraries(identifier_coverage PRIVATE malt)
  malt_warnings(identifier_coverage)
endif()

# Bare-metal Cortex-M4F self-test under QEMU (set by the cortex-m4f preset).
if(MALT_SELFTEST_M4)
  add_subdirectory(selftest)
endif()
