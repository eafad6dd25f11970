# rigscope-cli batch runs (several files and folders, --jobs, --output-dir, JSON Lines), run as a program,
# and the installed CLI finding its sample from any prefix (it runs `cmake --install` of this build).
rigscope_add_test(NAME test_cli_batch SOURCES test_cli_batch.cpp LIBS rigscope_io_fixtures)
target_compile_definitions(test_cli_batch PRIVATE
  RIGSCOPE_CMAKE_COMMAND="${CMAKE_COMMAND}"
  RIGSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(test_cli_batch rigscope_compressed_docs)
