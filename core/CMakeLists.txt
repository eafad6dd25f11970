# rigscope_core: the rig model and every computation on it. Links QtCore at most (for QSaveFile and JSON),
# never QtGui or QtWidgets: the top-level CMakeLists.txt does not find those before this folder is added.
# Sources are globbed per concept folder so that adding a file to a concept needs no edit here.
file(GLOB_RECURSE RIGSCOPE_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(rigscope_core STATIC ${RIGSCOPE_CORE_SOURCES})
target_include_directories(rigscope_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rigscope_core
  PUBLIC Qt6::Core glm::glm
  PRIVATE TinyGLTF::TinyGLTF rigscope_warnings)
# tiny_gltf.h includes <nlohmann/json.hpp> and <stb_image.h>; only core/io includes it.
target_include_directories(rigscope_core SYSTEM PRIVATE /usr/include/stb)
target_compile_definitions(rigscope_core PUBLIC GLM_ENABLE_EXPERIMENTAL
                                           QT_NO_KEYWORDS)
set_target_properties(rigscope_core PROPERTIES AUTOMOC OFF)
