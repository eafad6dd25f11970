# rigscope-cli's outputs as a program (issue 18): inputs and their files never replaced, batch names inside
# --output-dir, images carried to another folder, no temporary file left by a signal.
rigscope_add_test(NAME test_cli_outputs SOURCES test_cli_outputs.cpp)
