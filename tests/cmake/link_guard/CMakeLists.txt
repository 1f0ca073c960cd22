# A tiny project that cmake/link_closure.cmake's guard must pass or refuse,
# depending on SCENARIO: a stand-in for the CAN node linking a forbidden
# library directly, through a static library's private link, through an
# alias, through an imported target, or not at all. Configured only, never built.
cmake_minimum_required(VERSION 3.25)
project(link_guard_check LANGUAGES C)
include(${MALT_CMAKE_DIR}/link_closure.cmake)

add_library(core STATIC stub.c)
add_library(config STATIC stub.c)
target_link_libraries(config PUBLIC core)
add_library(replay STATIC stub.c)
add_library(json INTERFACE IMPORTED)
add_executable(node stub.c)
target_link_libraries(node PRIVATE config pthread)

if(SCENARIO STREQUAL "direct")
  target_link_libraries(node PRIVATE replay)
elseif(SCENARIO STREQUAL "private_of_static")
  target_link_libraries(core PRIVATE replay)  # reaches node as $<LINK_ONLY:replay>
elseif(SCENARIO STREQUAL "alias")
  add_library(vendor::replay ALIAS replay)
  target_link_libraries(config PUBLIC vendor::replay)
elseif(SCENARIO STREQUAL "imported")
  add_library(wrapper INTERFACE IMPORTED)
  set_target_properties(wrapper PROPERTIES INTERFACE_LINK_LIBRARIES json)
  target_link_libraries(core PUBLIC wrapper)
elseif(SCENARIO STREQUAL "later_directory")
  add_subdirectory(later)
elseif(NOT SCENARIO STREQUAL "clean")
  message(FATAL_ERROR "unknown SCENARIO '${SCENARIO}'")
endif()

malt_forbid_links(node REASON "a test of the guard" LIBRARIES replay json)
