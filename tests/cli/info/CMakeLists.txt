# rigscope-cli info, run as a program.
rigscope_add_test(NAME test_cli_info SOURCES test_cli_info.cpp LIBS rigscope_io_fixtures)
