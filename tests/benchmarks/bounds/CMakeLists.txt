rigscope_add_benchmark(NAME rigscope_bench_bounds
                       SOURCES bench_bounds.cpp ${CMAKE_SOURCE_DIR}/tests/core/skinning/random_rig.cpp)
