# rigscope: the GUI executable. Everything but argument parsing lives in rigscope_ui.
add_executable(rigscope main.cpp)
target_link_libraries(rigscope PRIVATE rigscope_ui rigscope_warnings)
# The sample is found at run time relative to the executable (core/common/bundled_sample.h): installed in
# ../share/rigscope, or in the build tree beside the executable, where it is copied.
target_compile_definitions(rigscope PRIVATE
  RIGSCOPE_VERSION="${PROJECT_VERSION}"
  RIGSCOPE_DATA_DIR_FROM_BIN="${RIGSCOPE_DATA_DIR_FROM_BIN}")
rigscope_use_large_pages(rigscope) # app/common/large_page_allocation.cpp
set_target_properties(rigscope PROPERTIES AUTOMOC ON)
configure_file(${RIGSCOPE_SAMPLE_CHARACTER} ${CMAKE_CURRENT_BINARY_DIR}/rigscope_sample.glb COPYONLY)
install(TARGETS rigscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT gui)
# Help > User Guide opens the README (its "User guide" section); ui/help/user_guide.h looks for it here.
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/rigscope COMPONENT gui)
