# rigscope-cli batch runs (several files and folders, --jobs, --output-dir, JSON Lines), run as a program.
rigscope_add_test(NAME test_cli_batch SOURCES test_cli_batch.cpp LIBS rigscope_io_fixtures)
