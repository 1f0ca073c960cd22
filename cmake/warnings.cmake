# Warning sets for the project's own targets (never applied to third-party code).
function(malt_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)
  if(MALT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# firmware_lib: also no silent narrowing or float-to-double promotion.
function(malt_firmware_warnings target)
  malt_warnings(${target})
  target_compile_options(${target} PRIVATE -Wconversion -Wdouble-promotion -Wshadow)
endfunction()
