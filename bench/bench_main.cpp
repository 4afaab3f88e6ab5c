// The one entry point of fixdec_bench; every bench/*.cpp registers its benchmarks itself.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
