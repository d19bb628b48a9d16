#!/usr/bin/env bash
# CI's sanitizer job: builds the suite and the Python module with
# AddressSanitizer and UndefinedBehaviorSanitizer (SERENE_SANITIZE) into
# build-sanitize/ and runs the tests labelled "sanitize" (tests/CMakeLists.txt,
# python/CMakeLists.txt). A finding in the test binary, in the module or in any
# binary a test starts stops that process and fails the job.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-sanitize"
"$root/scripts/install-deps.sh"
# Only what the tests run is built (no benchmarks), and the module without
# link-time optimisation, which would compile it whole once more at link time.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSERENE_SANITIZE=ON -DSERENE_BUILD_BENCH=OFF \
  -DSERENE_BUILD_PYTHON=ON -DCMAKE_INTERPROCEDURAL_OPTIMIZATION=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target serene_tests serene_python_core

# Every report goes to a file of its own (log_path, one per process): a test
# that expects its child to fail would not notice a report on the child's
# stderr. abort_on_error: the process dies by SIGABRT, which no test takes
# for a documented exit code.
reports="$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="abort_on_error=1:log_path=$reports/asan"
export UBSAN_OPTIONS="abort_on_error=1:print_stacktrace=1:log_path=$reports/ubsan"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan-suppressions.txt:print_suppressions=0"

status=0
(cd "$build" && ctest --output-on-failure -j"$(nproc)" -L sanitize) || status=$?
if compgen -G "$reports/*" >/dev/null; then
  echo "sanitizer findings:"
  cat "$reports"/*
  status=1
fi
exit "$status"
