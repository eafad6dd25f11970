# rigscope-cli links core only: no ui/, no QtGui.
file(GLOB RIGSCOPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(rigscope-cli ${RIGSCOPE_CLI_SOURCES})
find_package(Threads REQUIRED)
target_link_libraries(rigscope-cli PRIVATE rigscope_core rigscope_warnings Threads::Threads)
target_compile_definitions(rigscope-cli PRIVATE
  RIGSCOPE_VERSION="${PROJECT_VERSION}"
  RIGSCOPE_DATA_DIR_FROM_BIN="${RIGSCOPE_DATA_DIR_FROM_BIN}")
rigscope_use_large_pages(rigscope-cli) # app/common/large_page_allocation.cpp
set_target_properties(rigscope-cli PROPERTIES AUTOMOC OFF)
# The build tree finds the sample beside the executable (see core/common/bundled_sample.h).
configure_file(${RIGSCOPE_SAMPLE_CHARACTER} ${CMAKE_CURRENT_BINARY_DIR}/rigscope_sample.glb COPYONLY)
install(TARGETS rigscope-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
