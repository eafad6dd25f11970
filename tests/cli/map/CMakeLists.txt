# rigscope-cli map, run as a program.
rigscope_add_test(NAME test_cli_map SOURCES test_cli_map.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_cli_map SYSTEM PRIVATE /usr/include/stb)
# rigscope-cli writing over a VRM (map --write-vrm / --write-extras, optimize -o), run as a program.
rigscope_add_test(NAME test_cli_map_vrm SOURCES test_cli_map_vrm.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_cli_map_vrm SYSTEM PRIVATE /usr/include/stb)
# What map states agrees with itself; profile paths that are not regular files (issue 18).
rigscope_add_test(NAME test_cli_map_findings SOURCES test_cli_map_findings.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_cli_map_findings SYSTEM PRIVATE /usr/include/stb)
