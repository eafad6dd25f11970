# The bundled sample character. resources/sample/rigscope_sample.glb is committed; the generator that
# makes it is built only on request so that the normal build and CI stay lean:
#   cmake -B build -DRIGSCOPE_BUILD_SAMPLE_GENERATOR=ON && cmake --build build --target rigscope-make-sample
#   build/resources/rigscope-make-sample resources/sample/rigscope_sample.glb
# The output is deterministic: running it again must reproduce the committed bytes.
option(RIGSCOPE_BUILD_SAMPLE_GENERATOR "Build rigscope-make-sample, which writes the bundled sample character" OFF)

if(RIGSCOPE_BUILD_SAMPLE_GENERATOR)
  add_executable(rigscope-make-sample
    generator/make_sample_character.cpp
    generator/skeleton.cpp generator/skeleton.h
    generator/body_mesh.cpp generator/body_mesh.h
    generator/clips.cpp generator/clips.h
    generator/glb_writer.cpp generator/glb_writer.h)
  target_link_libraries(rigscope-make-sample PRIVATE TinyGLTF::TinyGLTF glm::glm rigscope_warnings)
  target_include_directories(rigscope-make-sample SYSTEM PRIVATE /usr/include/stb)
  target_compile_definitions(rigscope-make-sample PRIVATE GLM_ENABLE_EXPERIMENTAL)
endif()
