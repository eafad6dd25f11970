# Mapping profiles (core/profile): the JSON format, malformed files, applying onto other rigs, node extras.
rigscope_add_test(NAME test_profile_format SOURCES test_profile_format.cpp)
rigscope_add_test(NAME test_profile_errors SOURCES test_profile_errors.cpp)
rigscope_add_test(NAME test_profile_apply SOURCES test_profile_apply.cpp)
rigscope_add_test(NAME test_profile_mapping_extras SOURCES test_mapping_extras.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_profile_mapping_extras SYSTEM PRIVATE /usr/include/stb)

# The bone lookup tests live with core/mapping; until tests/core/mapping/CMakeLists.txt adds that folder,
# add it from here so they build and run.
if(NOT TARGET test_mapping_bone_lookup)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../mapping/bone_lookup ${CMAKE_CURRENT_BINARY_DIR}/bone_lookup)
endif()
