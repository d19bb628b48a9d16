// serene_bench's main: Google Benchmark's own (benchmark_main), after
// --version, which prints the line every binary of the project prints
// (experiment/run/version.hpp) and exits before Google Benchmark reads the flags.
#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>

#include "experiment/run/version.hpp"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--version") == 0) {
      std::cout << serene::version_line("serene_bench") << '\n';
      return 0;
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
