# rigscope-cli on the malformed corpus, full disks, read-only folders and a full stdout (issue 12).
rigscope_add_test(NAME test_cli_robustness SOURCES test_cli_robustness.cpp)
# Names with control characters, bidirectional overrides and %N placeholders in every table (issue 18).
rigscope_add_test(NAME test_cli_hostile_names SOURCES test_cli_hostile_names.cpp LIBS TinyGLTF::TinyGLTF)
target_include_directories(test_cli_hostile_names SYSTEM PRIVATE /usr/include/stb)
