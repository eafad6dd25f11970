# Opening a character (core/session): the one mapping rule, declared bones first.
rigscope_add_test(NAME test_session_resolve_mapping SOURCES test_resolve_mapping.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_session_resolve_mapping SYSTEM PRIVATE /usr/include/stb)
