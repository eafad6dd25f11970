# glTF import, validation, hostile files and round trips (core/io).
add_library(rigscope_io_fixtures STATIC io_fixtures.cpp io_fixtures.h)
target_link_libraries(rigscope_io_fixtures PUBLIC rigscope_test_support PRIVATE rigscope_warnings TinyGLTF::TinyGLTF)
target_include_directories(rigscope_io_fixtures SYSTEM PUBLIC /usr/include/stb)
set_target_properties(rigscope_io_fixtures PROPERTIES AUTOMOC OFF)

foreach(name import validation hostile fuzz roundtrip real_characters writer malformed shared_data)
  rigscope_add_test(NAME test_io_${name} SOURCES test_io_${name}.cpp LIBS rigscope_io_fixtures TinyGLTF::TinyGLTF)
endforeach()
