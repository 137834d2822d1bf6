#!/usr/bin/env bash
# Builds codrive with AddressSanitizer + UndefinedBehaviorSanitizer (gcc, -O2, assertions and
# the standard library's bounds checks on; any report is fatal) into ./build-asan and runs the
# tests there, less the long closed-loop runs: multi-lap drives on the four-wheel car
# (FullStackOnCar.*, BaselineOnCar.*), the planning-model laps
# (MpcDefaultTrack.FiveLaps*), the closed-loop CLI run (Cli.SimulateSummary*), the Monte Carlo
# studies (StudyCli.*, StudySlurm.*) and the report's browser test of a compare and a study
# (ReportBrowser.*; the report's own code runs here on synthetic runs). They drive the same code
# as the tests kept, for minutes instead of seconds (scripts/test.sh runs them without sanitizers).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
long_closed_loop='^(FullStackOnCar|BaselineOnCar|StudyCli|StudySlurm|ReportBrowser)\.|^MpcDefaultTrack\.FiveLaps|^Cli\.SimulateSummary'
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" \
  -DCODRIVE_SANITIZE=ON -DCODRIVE_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd build-asan && ctest --output-on-failure -j"$(nproc)" --timeout 1800 -E "$long_closed_loop"
