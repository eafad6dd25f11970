# tests/benchmarks: Google Benchmark programs, never part of the test run.
