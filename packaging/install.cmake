# Install rules for everything that is not an executable (the executables install themselves in
# app/*/CMakeLists.txt). Two components, which the Debian packages follow:
#   cli  -> rigscope-cli: the command line, its man page, the sample character
#   gui  -> rigscope:     the application, its man page, desktop entry, AppStream metainfo, MIME type, icons
# Every path is relative to the install prefix, so `cmake --install build --prefix P` works for any P.

set(_linux ${CMAKE_SOURCE_DIR}/resources/linux)
set(_debian ${CMAKE_SOURCE_DIR}/packaging/debian)
set(_generated ${CMAKE_BINARY_DIR}/packaging)

# Man pages and changelogs are installed gzip-compressed, without a time stamp (reproducible, as Debian
# policy asks). One changelog per package: each package has its own doc folder.
find_program(RIGSCOPE_GZIP gzip REQUIRED)
set(_compressed)
function(rigscope_gzip source output)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_generated}
    COMMAND ${RIGSCOPE_GZIP} -9n -c ${source} > ${output}
    DEPENDS ${source} VERBATIM)
  set(_compressed ${_compressed} ${output} PARENT_SCOPE)
endfunction()
rigscope_gzip(${_linux}/man/rigscope-cli.1 ${_generated}/rigscope-cli.1.gz)
rigscope_gzip(${_debian}/changelog ${_generated}/changelog.gz)
if(RIGSCOPE_BUILD_GUI)
  rigscope_gzip(${_linux}/man/rigscope.1 ${_generated}/rigscope.1.gz)
endif()
add_custom_target(rigscope_compressed_docs ALL DEPENDS ${_compressed})

# cli
install(FILES ${RIGSCOPE_SAMPLE_CHARACTER} DESTINATION ${RIGSCOPE_INSTALL_DATADIR} COMPONENT cli)
install(FILES ${_generated}/rigscope-cli.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT cli)
install(FILES ${_debian}/copyright ${_generated}/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/rigscope-cli COMPONENT cli)

# gui
if(RIGSCOPE_BUILD_GUI)
  set(_id org.rigscope.RigScope)
  install(FILES ${_generated}/rigscope.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT gui)
  install(FILES ${_linux}/${_id}.desktop DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/applications COMPONENT gui)
  install(FILES ${_linux}/${_id}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/metainfo COMPONENT gui)
  install(FILES ${_linux}/rigscope-mime.xml DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/mime/packages
          RENAME rigscope.xml COMPONENT gui)
  install(FILES ${_linux}/icons/${_id}.svg
          DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor/scalable/apps COMPONENT gui)
  foreach(size 16 24 32 48 64 128 256)
    install(FILES ${_linux}/icons/${_id}-${size}.png
            DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor/${size}x${size}/apps RENAME ${_id}.png
            COMPONENT gui)
  endforeach()
  install(FILES ${_debian}/copyright ${_generated}/changelog.gz
          DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/rigscope COMPONENT gui)
endif()
