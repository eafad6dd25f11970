# Mapping profiles (core/profile): the JSON format, malformed files, applying onto other rigs, node extras.
rigscope_add_test(NAME test_profile_format SOURCES test_profile_format.cpp)
rigscope_add_test(NAME test_profile_errors SOURCES test_profile_errors.cpp)
rigscope_add_test(NAME test_profile_apply SOURCES test_profile_apply.cpp)
rigscope_add_test(NAME test_profile_mapping_extras SOURCES test_mapping_extras.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_profile_mapping_extras SYSTEM PRIVATE /usr/include/stb)

rigscope_add_test(NAME test_profile_export_roundtrip SOURCES test_export_roundtrip.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_profile_export_roundtrip SYSTEM PRIVATE /usr/include/stb)
