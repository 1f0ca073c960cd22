# cmake -DMALT_CMAKE_DIR=... -DBINARY_DIR=... -DGENERATOR=... -P check_link_guard.cmake
# The link guard (cmake/link_closure.cmake) lets a clean link closure
# through and refuses every way of reaching a forbidden library, naming it.
set(source ${CMAKE_CURRENT_LIST_DIR}/link_guard)

function(configure scenario result_var output_var)
  set(bin ${BINARY_DIR}/${scenario})
  file(REMOVE_RECURSE ${bin})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -S ${source} -B ${bin} -G ${GENERATOR} -DMALT_CMAKE_DIR=${MALT_CMAKE_DIR}
            -DSCENARIO=${scenario}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${result_var} ${result} PARENT_SCOPE)
  set(${output_var} "${out}${err}" PARENT_SCOPE)
endfunction()

configure(clean result output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the guard refused a clean node:\n${output}")
endif()

foreach(case "direct|node -> replay" "private_of_static|node -> config -> core -> replay"
             "alias|node -> config -> vendor::replay -> replay" "imported|node -> config -> core -> wrapper -> json"
             "later_directory|node -> config -> replay")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 scenario)
  list(GET parts 1 chain)
  configure(${scenario} result output)
  if(result EQUAL 0)
    message(FATAL_ERROR "the guard let '${scenario}' through:\n${output}")
  endif()
  string(REGEX REPLACE "[ \t\r\n]+" " " flat "${output}")
  if(NOT flat MATCHES "node must not link any of replay, json" OR NOT flat MATCHES "${chain}")
    message(FATAL_ERROR "'${scenario}': refused, but without the message naming '${chain}':\n${output}")
  endif()
  message(STATUS "${scenario}: refused (${chain})")
endforeach()
file(REMOVE_RECURSE ${BINARY_DIR})
