# rigscope-cli links core only: no ui/, no QtGui.
file(GLOB RIGSCOPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(rigscope-cli ${RIGSCOPE_CLI_SOURCES})
target_link_libraries(rigscope-cli PRIVATE rigscope_core rigscope_warnings)
target_compile_definitions(rigscope-cli PRIVATE RIGSCOPE_VERSION="${PROJECT_VERSION}")
set_target_properties(rigscope-cli PROPERTIES AUTOMOC OFF)
