#!/usr/bin/env bash
# Sets up a fresh machine and runs the whole test suite:
#   0. every C++ file laid out as .clang-format says (scripts/check_format.sh);
#   1. everything built in Release, every ctest case;
#   2. the orienter's tests (stages, solvers, bad and hostile input, properties, the
#      small end-to-end cases) built with AddressSanitizer and UndefinedBehaviorSanitizer,
#      every report fatal;
#   3. the libFuzzer target (the same sanitizers) on the seed corpus and the
#      regressions, then on new inputs, for a bounded number of inputs (FUZZ_RUNS,
#      default 4000; seed FUZZ_SEED, default 1, so that a run is reproducible),
#      failing on any crash, hang or report.
# Usage: scripts/test.sh [build folder, default: build]; steps 2 and 3 build
# into <build folder>-sanitize and <build folder>-fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
jobs=$(nproc)
bash scripts/install_dependencies.sh

echo "== 0/3: layout of the C++ files"
bash scripts/check_format.sh

echo "== 1/3: Release build, all tests"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON
cmake --build "$build" --parallel "$jobs"
ctest --test-dir "$build" --parallel "$jobs" --output-on-failure --timeout 1500

echo "== 2/3: the orienter's tests under AddressSanitizer and UndefinedBehaviorSanitizer"
sanitized="$build-sanitize"
# -O1 -g1 (line tables, enough for the reports' stacks) build in half the time
# of -O2 -g, and the tests run no slower.
cmake -S . -B "$sanitized" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DBUILD_TESTING=ON -DORIENT_SANITIZE=ON
cmake --build "$sanitized" --parallel "$jobs" \
  --target test_visibility_stages test_open_scan_stages test_smoothing_stages test_large_set_stages test_solvers \
  test_incomplete_cholesky test_bad_input test_properties test_end_to_end test_open_scans
# The 50K-point mesh cases (Data/*) are left to step 1: the rest covers the same
# code. (fuzz_replay's inputs are step 3's first ones.)
ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$sanitized" --parallel "$jobs" --output-on-failure --timeout 1500 -L orienter -E '^Data/'

echo "== 3/3: fuzzing orient_points' reader and the orienter"
fuzz="$build-fuzz"
cmake -S . -B "$fuzz" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
  -DORIENT_FUZZ=ON
cmake --build "$fuzz" --parallel "$jobs" --target fuzz_orient_points_input
rm -rf "$fuzz/corpus" "$fuzz/artifacts"
mkdir -p "$fuzz/corpus" "$fuzz/artifacts"
# New inputs go to the scratch corpus (the first folder); a crash lands in
# artifacts/: copy it to test/fuzz/regressions/ once fixed.
UBSAN_OPTIONS=print_stacktrace=1 "$fuzz/bin/fuzz_orient_points_input" \
  -seed="${FUZZ_SEED:-1}" -runs="${FUZZ_RUNS:-4000}" -max_total_time=300 -timeout=30 -max_len=4096 \
  -rss_limit_mb=4096 -artifact_prefix="$fuzz/artifacts/" -print_final_stats=1 \
  "$fuzz/corpus" test/fuzz/corpus test/fuzz/regressions
