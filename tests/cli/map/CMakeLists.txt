# rigscope-cli map, run as a program.
rigscope_add_test(NAME test_cli_map SOURCES test_cli_map.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_cli_map SYSTEM PRIVATE /usr/include/stb)
