# rigscope_ui: the Qt Widgets application over core (document, undo commands, item models, delegates,
# panels, the OpenGL viewport, the main window). Sources are globbed per folder, as in core/.
file(GLOB_RECURSE RIGSCOPE_UI_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(rigscope_ui STATIC ${RIGSCOPE_UI_SOURCES})
target_link_libraries(rigscope_ui
  PUBLIC rigscope_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Charts
  PRIVATE rigscope_warnings)
target_compile_definitions(rigscope_ui PRIVATE RIGSCOPE_VERSION="${PROJECT_VERSION}"
  RIGSCOPE_SOURCE_README="${CMAKE_SOURCE_DIR}/README.md") # Help > User Guide falls back to it
set_target_properties(rigscope_ui PROPERTIES AUTOMOC ON)
