# rigscope-cli tested as a program: one folder per subcommand.
foreach(dir info map bounds optimize batch robustness outputs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
