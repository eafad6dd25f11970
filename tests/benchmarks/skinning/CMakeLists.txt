rigscope_add_benchmark(NAME rigscope_bench_skinning
                       SOURCES bench_skinning.cpp ${CMAKE_SOURCE_DIR}/tests/core/skinning/random_rig.cpp)
