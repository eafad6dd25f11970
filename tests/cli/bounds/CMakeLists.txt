rigscope_add_test(NAME test_cli_bounds SOURCES test_cli_bounds.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_cli_bounds SYSTEM PRIVATE /usr/include/stb)
