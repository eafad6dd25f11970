rigscope_add_test(NAME test_cli_bounds SOURCES test_cli_bounds.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_cli_bounds SYSTEM PRIVATE /usr/include/stb)
# The bind box's explanation as a finding (issue 18).
rigscope_add_test(NAME test_cli_bounds_findings SOURCES test_cli_bounds_findings.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_cli_bounds_findings SYSTEM PRIVATE /usr/include/stb)
