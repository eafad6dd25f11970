# rigscope: the GUI executable. Everything but argument parsing lives in rigscope_ui.
add_executable(rigscope main.cpp)
target_link_libraries(rigscope PRIVATE rigscope_ui rigscope_warnings)
# The sample in the source tree is the last fallback; an installed copy next to the executable or in
# ../share/rigscope is preferred (see ui/sample_character.h).
target_compile_definitions(rigscope PRIVATE
  RIGSCOPE_VERSION="${PROJECT_VERSION}"
  RIGSCOPE_SAMPLE_CHARACTER="${RIGSCOPE_SAMPLE_CHARACTER}")
set_target_properties(rigscope PROPERTIES AUTOMOC ON)
install(TARGETS rigscope RUNTIME DESTINATION bin)
# Help > User Guide opens the README (its "User guide" section); ui/help/user_guide.h looks for it here.
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION share/doc/rigscope)
