#!/usr/bin/env bash
# Builds codrive with AddressSanitizer + UndefinedBehaviorSanitizer (gcc, -O1 without debug
# information: 40 % less compile time than -O2 -g1 on the heaviest files, reports still name the
# functions; SANITIZE_CXXFLAGS overrides it, e.g. "-O1 -g" for line numbers; assertions and
# the standard library's bounds checks on; any report is fatal) into ./build-asan and runs the
# tests there, less the long closed-loop runs: multi-lap drives on the four-wheel car
# (FullStackOnCar.*, BaselineOnCar.*), the planning-model laps
# (MpcDefaultTrack.FiveLaps*), the closed-loop CLI run (Cli.SimulateSummary*), the report's
# browser test (ReportBrowser.*: a 2-lap compare of both stacks), the Monte Carlo studies (StudyCli.*, StudySlurm.*), and the safety layer's closed-loop stops
# (EmergencyStop.*, SafetyFaults.*, SafetyHealthy.*: 10-40 s drives whose outcome rests on the MPC's 1 s wall-clock limit, which the
# sanitizers' slowdown on a loaded machine can trip), and the dense reference solves of the
# recorded MPC QPs (Dumps/MpcQpDump.*: over two minutes each even without sanitizers; the
# Riccati solver itself is covered by the other QP tests), and the cross-checks against Ipopt
# (TroSolversAgree*, MpcDefaultTrack.ConvergedSqpEqualsIpopt: most of their time is Ipopt's own
# solve; codrive's side of them is in the tests kept), the identified plants' 15 races
# (IdentifiedPlants.*) and the identification's many-seed statistics (IdentifyWithEstimator's
# triple-noise and coverage tests: 23 fits; the three-seed test keeps the same code). They drive the same code as the tests
# kept, for minutes instead of seconds (scripts/test.sh runs them without sanitizers). So are the
# laps on mapping-run maps (and the TRO on a hundred of them, minutes under the sanitizers) and the
# scoring's two drives: real-time MPC, which the sanitizers slow
# past its budget (the scoring's own checks stay, in its off-course test). And the traces of which
# files a run opens (ReadOnce.*: a simulate and a six-run study under strace), which no build changes.
# And the installed package's test (Install.*): its consumer, built without the sanitizers, cannot
# link the instrumented libraries. And the processes over DDS (CarProcesses.*): laps in real time,
# a minute each; their parts (the wall-clock executor, the shared link, the DDS layer, the deploy
# components) are tested here on their own. And, for CI's time, the scan of the sources for file
# access (FileAccess.*: reads text, no build changes it), the TRO of every centre line driven the
# other way (TroSharedTracks.CentreLinesDrivenTheOtherWay*: the same solves as the TRO tests kept)
# and the identification that refuses a worse fit (Cli.IdentifyRefusesAFit*: the fit of the
# identification tests kept).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
long_closed_loop='^(FullStackOnCar|Bundled/FullStackOnAMappingRunsMap|Bundled/TroOnMappingRunMaps|BaselineOnCar|StudyCli|StudySlurm|EmergencyStop|SafetyFaults|SafetyHealthy|ReportBrowser|IdentifiedPlants)\.|^MpcDefaultTrack\.(FiveLaps|ConvergedSqpEqualsIpopt)|^Cli\.SimulateSummary|MpcQpDump|TroSolversAgree|^IdentifyWithEstimator\.(TripleNoise|IntervalsCover)|^Scoring\.(ACarOnItsOwnMap|AMapShifted)|^ReadOnce\.|^Install\.|^CarProcesses\.|^FileAccess\.|^TroSharedTracks\.CentreLinesDrivenTheOtherWay|^Cli\.IdentifyRefusesAFit'
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="${SANITIZE_CXXFLAGS:--O1}" \
  -DCODRIVE_SANITIZE=ON -DCODRIVE_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd build-asan && ctest --output-on-failure -j"$(nproc)" --timeout 1800 -E "$long_closed_loop"
