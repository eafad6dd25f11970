# rigscope-cli optimize, run as a program.
rigscope_add_test(NAME test_cli_optimize SOURCES test_cli_optimize.cpp LIBS rigscope_optimize_fixtures TinyGLTF::TinyGLTF)
target_include_directories(test_cli_optimize SYSTEM PRIVATE /usr/include/stb)
