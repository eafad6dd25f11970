# rigscope-cli on the malformed corpus, full disks, read-only folders and a full stdout (issue 12).
rigscope_add_test(NAME test_cli_robustness SOURCES test_cli_robustness.cpp)
