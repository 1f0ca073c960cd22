# Debian packages of a host build (CPack, DEB generator), one per component:
#   cpack --config build/ci/CPackConfig.cmake -B build/ci/packages
# scripts/check_packages.sh builds, inspects and (as root) installs them.
set(CPACK_PACKAGE_NAME malt)
set(CPACK_PACKAGE_VENDOR "MALT-RT")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# No CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPack would put it before every
# package's own first line, which is the synopsis.
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR}/packages)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # the ci build carries debug information
set(CPACK_GENERATOR DEB)
set(CPACK_COMPONENTS_ALL dev tools python)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "MALT-RT developers <malt-rt@example.invalid>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)

set(CPACK_DEBIAN_DEV_PACKAGE_NAME libmalt-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libc6-dev")
set(CPACK_DEBIAN_DEV_DESCRIPTION "MALT-RT estimator core: static library and headers\n\
The penetration resistive force model of Iikawa & Katsuragi (2025) for\n\
controllers: C and C++ headers, libmalt.a (no heap, no exceptions), the\n\
CMake package (find_package(malt) gives malt::malt) and malt.pc.")

set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME malt-tools)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SHLIBDEPS ON)  # liblcm1, libgomp1, ... from the binaries
set(CPACK_DEBIAN_TOOLS_PACKAGE_RECOMMENDS "python3, python3-matplotlib, python3-malt-rt")
set(CPACK_DEBIAN_TOOLS_PACKAGE_SUGGESTS "can-utils")
set(CPACK_DEBIAN_TOOLS_DESCRIPTION "MALT-RT programs: malt, malt-can-node, malt-sim\n\
malt predicts, validates and replays; malt-can-node is the SocketCAN node\n\
(systemd unit malt-can-node.service, example configuration in\n\
/usr/share/malt); malt-sim is the DEM simulator, malt-sim-deck writes\n\
LIGGGHTS decks.")

set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-malt-rt)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_DEBIAN_PYTHON_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "python3")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "MALT-RT LCM messages and log reader for Python 3\n\
The malt_rt LCM types (lcm-gen --python) and maltlog, which reads the\n\
LCM logs the MALT-RT tools write (run.lcm, runs.lcm, estimates.lcm)\n\
without the LCM Python module.")

include(CPack)
