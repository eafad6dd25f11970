# Process-wide memory policy of RigScope's executables (rigscope, rigscope-cli, the benchmarks): an object
# library, because a replacement operator new must be linked into the executable itself (from a static
# library the linker would pick it up only by accident of symbol order).
add_library(rigscope_large_pages OBJECT large_page_allocation.cpp)
target_link_libraries(rigscope_large_pages PRIVATE rigscope_warnings)

# rigscope_use_large_pages(<target>): links the policy into an executable, except in sanitizer and fuzzer
# builds, whose runtimes replace operator new themselves.
function(rigscope_use_large_pages target)
  if(NOT RIGSCOPE_SANITIZE AND NOT RIGSCOPE_BUILD_FUZZERS)
    target_link_libraries(${target} PRIVATE rigscope_large_pages)
    target_compile_definitions(${target} PRIVATE RIGSCOPE_LARGE_PAGES=1) # for its test
  endif()
endfunction()
