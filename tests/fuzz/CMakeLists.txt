# libFuzzer targets (RIGSCOPE_BUILD_FUZZERS=ON, Clang only; ASan and UBSan come from the top level).
# tests/fuzz/run_fuzzers.sh runs each for a bounded time with the seed corpus and the glTF dictionary.
add_library(rigscope_fuzz_support STATIC fuzz_support.cpp fuzz_support.h)
target_link_libraries(rigscope_fuzz_support PUBLIC rigscope_core PRIVATE rigscope_warnings)

foreach(name import pipeline profile engine_mapping vrm_humanoid output_names)
  add_executable(rigscope_fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(rigscope_fuzz_${name} PRIVATE rigscope_fuzz_support rigscope_warnings)
  target_link_options(rigscope_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# readVrmHumanoid's tests look at tinygltf's parsed values.
target_link_libraries(rigscope_fuzz_vrm_humanoid PRIVATE TinyGLTF::TinyGLTF)
target_include_directories(rigscope_fuzz_vrm_humanoid SYSTEM PRIVATE /usr/include/stb)
