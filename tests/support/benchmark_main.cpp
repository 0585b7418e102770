// main() of every Google Benchmark executable of gpgstack: BENCHMARK_MAIN() lets an
// exception from a benchmark's setup (a scenario that does not load, say) end in
// std::terminate; here it ends with its message and exit code 2.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  try {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
