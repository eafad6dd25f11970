# Keyframe reduction throughput: meep/lossless keys per second, lossy scaling with track length.
rigscope_add_benchmark(NAME bench_optimize SOURCES bench_optimize.cpp)
