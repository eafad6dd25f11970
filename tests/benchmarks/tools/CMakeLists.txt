# Tools that build benchmark inputs (not benchmarks themselves).
add_executable(make_big_character make_big_character.cpp)
target_link_libraries(make_big_character PRIVATE TinyGLTF::TinyGLTF rigscope_warnings)
target_include_directories(make_big_character SYSTEM PRIVATE /usr/include/stb)
set_target_properties(make_big_character PROPERTIES AUTOMOC OFF)
