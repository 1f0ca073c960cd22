# What a target ends up linking, followed through every target on the way
# (LINK_LIBRARIES, INTERFACE_LINK_LIBRARIES, static libraries' private
# links as $<LINK_ONLY:...>, aliases), and a configure-time guard on it.

# The names in one link item: a target, a library, or a generator
# expression around them. Every word that could be a name is kept, so a
# library linked only in some configurations still counts.
function(_malt_link_item_names item out_var)
  string(REGEX MATCHALL "[A-Za-z0-9_.+-]+(::[A-Za-z0-9_.+-]+)*" names "${item}")
  set(${out_var} ${names} PARENT_SCOPE)
endfunction()

# malt_link_closure(TARGET OUT_VAR): every name TARGET links, directly or
# through other targets; for each name N, the variable _malt_via_N in the
# caller holds the chain "TARGET -> ... -> N".
function(malt_link_closure target out_var)
  set(seen ${target})
  set(queue ${target})
  set(_malt_via_${target} "${target}")
  while(queue)
    list(POP_FRONT queue current)
    set(walk ${current})
    if(TARGET ${current})
      get_target_property(aliased ${current} ALIASED_TARGET)
      if(aliased)
        set(walk ${aliased})
      endif()
    endif()
    set(items)
    if(TARGET ${walk})
      get_target_property(imported ${walk} IMPORTED)
      if(NOT imported)  # LINK_LIBRARIES belongs to targets built here
        get_target_property(direct ${walk} LINK_LIBRARIES)
        if(direct)
          list(APPEND items ${direct})
        endif()
      endif()
      get_target_property(interface ${walk} INTERFACE_LINK_LIBRARIES)
      if(interface)
        list(APPEND items ${interface})
      endif()
    endif()
    if(NOT walk STREQUAL current AND NOT walk IN_LIST seen)
      list(APPEND items ${walk})
    endif()
    foreach(item IN LISTS items)
      _malt_link_item_names("${item}" names)
      foreach(name IN LISTS names)
        if(NOT name IN_LIST seen)
          list(APPEND seen ${name})
          set(_malt_via_${name} "${_malt_via_${current}} -> ${name}")
          set(_malt_via_${name} "${_malt_via_${name}}" PARENT_SCOPE)
          if(TARGET ${name})
            list(APPEND queue ${name})
          endif()
        endif()
      endforeach()
    endforeach()
  endwhile()
  list(REMOVE_ITEM seen ${target})
  set(${out_var} ${seen} PARENT_SCOPE)
endfunction()

function(_malt_check_forbidden_links target reason)
  malt_link_closure(${target} linked)
  set(found)
  foreach(name IN LISTS ARGN)
    if(name IN_LIST linked)
      list(APPEND found "  ${_malt_via_${name}}")
    endif()
  endforeach()
  if(found)
    list(JOIN found "\n" chains)
    list(JOIN ARGN ", " forbidden)
    message(FATAL_ERROR "${target} must not link any of ${forbidden} (${reason}). It does:\n${chains}")
  endif()
endfunction()

# malt_forbid_links(TARGET REASON text LIBRARIES name...): the configure
# step fails, naming the chain, when TARGET links any of the LIBRARIES
# directly or through anything it links. Checked once the whole project is
# configured, so links added in any directory count.
function(malt_forbid_links target)
  cmake_parse_arguments(F "" "REASON" "LIBRARIES" ${ARGN})
  if(NOT F_REASON OR NOT F_LIBRARIES OR F_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "malt_forbid_links(${target}): takes REASON text (no ';') and LIBRARIES names, "
                        "got: ${ARGN}")
  endif()
  set(args "[[${target}]] [[${F_REASON}]]")
  foreach(name IN LISTS F_LIBRARIES)
    string(APPEND args " [[${name}]]")
  endforeach()
  cmake_language(EVAL CODE
    "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL _malt_check_forbidden_links ${args})")
endfunction()
