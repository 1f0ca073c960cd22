# Installing MALT-RT (docs/packaging.md).
#   dev     firmware_lib: libmalt.a, the C and C++ headers, the CMake package
#           (find_package(malt 0.2) -> malt::malt) and malt.pc (pkg-config)
#   tools   malt, malt-can-node (systemd unit, example config), malt-sim,
#           malt-sim-deck, and what they read at run time
#   python  the LCM types for Python (lcm-gen --python) and maltlog, a reader
#           of the tools' LCM logs
# The Cortex-M4F build (MALT_FIRMWARE_ONLY) installs dev alone, the same way,
# into a sysroot prefix. Host builds also make Debian packages with CPack.
include(CMakePackageConfigHelpers)

set(MALT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/malt CACHE STRING
    "where the CMake package files go, relative to the prefix")
mark_as_advanced(MALT_INSTALL_CMAKEDIR)

# malt_install_configured(TEMPLATE DESTINATION COMPONENT): TEMPLATE (@VAR@
# placeholders) configured at install time, so that @MALT_PREFIX@ is the
# prefix really installed into (cmake --install --prefix, CPack's /usr),
# not the one the build was configured with. Each destination gets its own
# configured copy: installs into two prefixes may run at once (ctest -j).
function(malt_install_configured template destination component)
  get_filename_component(name ${template} NAME)
  string(REGEX REPLACE "\\.in$" "" name ${name})
  install(CODE "
    set(MALT_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
    set(MALT_VERSION \"${PROJECT_VERSION}\")
    set(MALT_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
    set(MALT_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
    set(MALT_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
    set(MALT_DATADIR \"${CMAKE_INSTALL_DATADIR}\")
    string(MD5 _malt_key \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}\")
    set(_malt_out \"${CMAKE_CURRENT_BINARY_DIR}/install-time/\${_malt_key}/${name}\")
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/${template}\" \"\${_malt_out}\" @ONLY)
    file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${destination}\" TYPE FILE FILES \"\${_malt_out}\")"
    COMPONENT ${component})
endfunction()

# --- dev: the library, its headers, the CMake package, pkg-config ----------
install(TARGETS malt EXPORT maltTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/firmware_lib/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
        FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
# malt::malt, as in the build tree (firmware_lib's alias).
install(EXPORT maltTargets NAMESPACE malt:: DESTINATION ${MALT_INSTALL_CMAKEDIR} COMPONENT dev)
configure_package_config_file(malt-config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/maltConfig.cmake
  INSTALL_DESTINATION ${MALT_INSTALL_CMAKEDIR})
# 0.x: a minor release may break the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/maltConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/maltConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/maltConfigVersion.cmake
        DESTINATION ${MALT_INSTALL_CMAKEDIR} COMPONENT dev)
malt_install_configured(malt.pc.in ${CMAKE_INSTALL_LIBDIR}/pkgconfig dev)

if(MALT_FIRMWARE_ONLY OR NOT MALT_BUILD_TOOLS)
  return()
endif()

# --- tools: the programs and what they read at run time ---------------------
install(TARGETS malt_cli malt_can_node malt_sim malt-sim-deck
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
# `malt validate --plot` and `--study-report` run these (estimator/cli/scripts_dir.cpp).
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_validation.py ${PROJECT_SOURCE_DIR}/scripts/plot_study.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/malt/scripts COMPONENT tools)
install(FILES ${PROJECT_SOURCE_DIR}/config/node.example.toml ${PROJECT_SOURCE_DIR}/msgs/can/malt_node.dbc
        DESTINATION ${CMAKE_INSTALL_DATADIR}/malt COMPONENT tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sim/scenes/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/malt/scenes COMPONENT tools FILES_MATCHING PATTERN "*.toml")
set(MALT_INSTALL_SYSTEMDUNITDIR lib/systemd/system CACHE STRING
    "where malt-can-node.service goes, relative to the prefix")
mark_as_advanced(MALT_INSTALL_SYSTEMDUNITDIR)
malt_install_configured(malt-can-node.service.in ${MALT_INSTALL_SYSTEMDUNITDIR} tools)

# --- python: LCM types (generated in msgs/) and the log reader --------------
set(MALT_INSTALL_PYTHONDIR lib/python3/dist-packages CACHE STRING
    "where the Python modules go, relative to the prefix (Debian's python3 path)")
mark_as_advanced(MALT_INSTALL_PYTHONDIR)
install(DIRECTORY ${MALT_MSGS_PYTHON_DIR}/malt_rt DESTINATION ${MALT_INSTALL_PYTHONDIR} COMPONENT python
        FILES_MATCHING PATTERN "*.py")
install(FILES ${PROJECT_SOURCE_DIR}/msgs/python/maltlog.py DESTINATION ${MALT_INSTALL_PYTHONDIR} COMPONENT python)

include(debian_packages.cmake)
