# Debian packages with CPack: `cpack -G DEB` in the build folder (packaging/check-deb.sh does it all).
# One package per install component (packaging/install.cmake): rigscope-cli, and rigscope (the GUI),
# which depends on rigscope-cli for the shared sample character.

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rigscope)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The RigScope developers")
# The Maintainer field is "The RigScope developers <RIGSCOPE_PACKAGE_CONTACT>": a distributor sets its own
# address with -DRIGSCOPE_PACKAGE_CONTACT=packages@example.com, or a whole "Name <address>" (kept as given).
set(RIGSCOPE_PACKAGE_CONTACT "maintainers@rigscope.org" CACHE STRING
    "E-mail address of the Debian packages' maintainer (The RigScope developers), or 'Name <address>'")
if(RIGSCOPE_PACKAGE_CONTACT MATCHES "<.*>")
  set(CPACK_PACKAGE_CONTACT "${RIGSCOPE_PACKAGE_CONTACT}")
else()
  set(CPACK_PACKAGE_CONTACT "The RigScope developers <${RIGSCOPE_PACKAGE_CONTACT}>")
endif()
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL cli)
if(RIGSCOPE_BUILD_GUI)
  list(APPEND CPACK_COMPONENTS_ALL gui)
endif()

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # rigscope_0.1.0_amd64.deb, rigscope-cli_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends: from dpkg-shlibdeps
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_COMPRESSION_TYPE xz)

set(CPACK_DEBIAN_CLI_PACKAGE_NAME rigscope-cli)
set(CPACK_COMPONENT_CLI_DESCRIPTION
    "inspect rigged glTF characters from the command line
rigscope-cli reads rigged glTF 2.0 characters (.gltf, .glb) and reports
what they contain (info), maps their bones onto a humanoid taxonomy and
writes mapping profiles (map), computes the bounding volumes of the
skinned mesh per frame (bounds) and reduces keyframes (optimize). It runs
over many files and folders in parallel and prints JSON Lines for
continuous integration. Includes a sample character.")

set(CPACK_DEBIAN_GUI_PACKAGE_NAME rigscope)
# The libraries (Qt Widgets, OpenGL, Qt Charts for the Bounds plot and the reduction chart: libqt6charts6)
# come from dpkg-shlibdeps (SHLIBDEPS above); naming one here too would repeat it in Depends.
set(CPACK_DEBIAN_GUI_PACKAGE_DEPENDS "rigscope-cli (= ${PROJECT_VERSION})")
set(CPACK_COMPONENT_GUI_DESCRIPTION
    "inspect rigged glTF characters: bone mapping, live bounds, keyframes
RigScope is a desktop tool for character artists and technical artists
who inspect rigged glTF 2.0 characters: a viewport with the skinned mesh
and skeleton, a bone mapping onto 21 humanoid types editable with undo,
mapping profiles, the live bounds of the skinned vertices while a clip
plays, with the clip's bounds plotted over time, and keyframe reduction
statistics with a chart, A/B playback and an optimized copy of the file.")

include(CPack)
