#!/usr/bin/env bash
# Builds the libFuzzer targets of the file readers (fuzz/, clang with ASan + UBSan) into
# ./build-fuzz and runs them one after the other, SECONDS_PER_TARGET each (default 600).
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     e.g. bash scripts/fuzz.sh 60 cone_csv
# Seeds: fuzz/corpus/TARGET/ (small well-formed and malformed files) and the bundled tracks and
# config files; what the fuzzer adds goes to build-fuzz/corpus/TARGET/. A crash, sanitizer
# report, exception other than codrive::InputError, an input taking over HANG_CPU_S seconds of
# CPU time (default 10; the bundled cone maps take about 1.5 s in this build) or a process above
# RSS_MB megabytes (default 2048) is a finding: its input is saved as
# build-fuzz/findings/TARGET/KIND-HASH (crash-, timeout-, oom-, leak-), and the script exits 1
# after all targets ran. libFuzzer's own timeout is wall-clock, 3 x HANG_CPU_S: on a loaded
# machine an input can pass it without being slow, so every timeout is replayed under a CPU-time
# limit and moved to build-fuzz/findings/TARGET/load/ (not a finding) when it finishes within it.
# Each target runs in libFuzzer's fork mode with one worker, so a finding does not end its run:
# the whole time is spent and every distinct finding is kept.
# Reproduce one with: build-fuzz/fuzz/TARGET_fuzz build-fuzz/findings/TARGET/FILE
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
all_targets=(centreline_csv cone_csv cone_yaml vehicle_yaml mpc_yaml tro_yaml llc_yaml study_yaml log_csv)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")
hang_cpu_s=${HANG_CPU_S:-10}
timeout_s=$((3 * hang_cpu_s))
rss_mb=${RSS_MB:-2048}

bash scripts/install_deps.sh
fuzz_packages=(clang libclang-rt-14-dev)  # Debian 12's clang 14 with libFuzzer and the sanitizer runtimes
missing=()
for p in "${fuzz_packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# -O1 with assertions kept (Eigen's index checks, _GLIBCXX_ASSERTIONS from CODRIVE_BUILD_FUZZ).
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCODRIVE_BUILD_FUZZ=ON -DCODRIVE_BUILD_TESTS=OFF -DCODRIVE_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/%/_fuzz}" codrive_settings_dict  # only what runs

# A YAML reader's dictionary: the YAML syntax and the words of its settings tables, which spell
# every key once; the other readers' are written out in fuzz/dict/.
dictionary() {
  case "$1" in
    mpc_yaml|tro_yaml|llc_yaml|vehicle_yaml)
      mkdir -p build-fuzz/dict
      { cat fuzz/dict/yaml_syntax.dict; build-fuzz/apps/settings_dict/codrive_settings_dict "$1"; } \
        >build-fuzz/dict/"$1".dict
      echo build-fuzz/dict/"$1".dict ;;
    *) echo fuzz/dict/"$1".dict ;;
  esac
}

bundled_seeds() {
  case "$1" in
    centreline_csv) ls data/tracks/*centerline*.csv data/tracks/circle_r15.csv data/tracks/default_circuit.csv ;;
    cone_csv) ls data/tracks/*_cones.csv ;;
    cone_yaml) ls data/tracks/*_cones.yaml ;;
    vehicle_yaml) echo config/vehicle.yaml ;;
    mpc_yaml) echo config/mpc.yaml ;;
    tro_yaml) echo config/tro.yaml ;;
    llc_yaml) echo config/llc.yaml ;;
    study_yaml) echo config/study.yaml ;;
    log_csv) ;;
    *) echo "fuzz.sh: unknown target '$1' (one of: ${all_targets[*]})" >&2; return 1 ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
for t in "${targets[@]}"; do
  seeds=$(bundled_seeds "$t")
  corpus=build-fuzz/corpus/$t findings=build-fuzz/findings/$t seed_dir=build-fuzz/seeds/$t
  rm -rf "$seed_dir" "$findings"
  mkdir -p "$corpus" "$findings" "$seed_dir"
  cp fuzz/corpus/"$t"/* "$seed_dir"/
  for f in $seeds; do cp "$f" "$seed_dir"/; done
  echo "== $t: ${seconds} s, hang above ${hang_cpu_s} s CPU, rss limit ${rss_mb} MB"
  status=0
  build-fuzz/fuzz/"$t"_fuzz -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb="$rss_mb" -malloc_limit_mb="$rss_mb" \
    -max_len=16384 -dict="$(dictionary "$t")" -artifact_prefix="$findings"/ "$corpus" "$seed_dir" \
    >build-fuzz/"$t".log 2>&1 || status=$?
  rm -f "$findings"/slow-unit-*  # libFuzzer's notes on slow inputs: the timeouts below decide
  for f in "$findings"/timeout-*; do
    [ -e "$f" ] || continue
    if (ulimit -t "$hang_cpu_s"; build-fuzz/fuzz/"$t"_fuzz -timeout=0 "$f" >/dev/null 2>&1); then
      mkdir -p "$findings"/load
      mv "$f" "$findings"/load/
      echo "   $(basename "$f"): within ${hang_cpu_s} s CPU on replay (a timeout of the machine's load)"
    fi
  done
  count=$(find "$findings" -maxdepth 1 -type f | wc -l)
  grep -E '^#[0-9]+: cov:' build-fuzz/"$t".log | tail -1 || true
  if [ "$status" -ne 0 ] || [ "$count" -gt 0 ]; then
    echo "== $t: $count FINDING(S) (exit $status), see build-fuzz/$t.log and $findings/"
    find "$findings" -maxdepth 1 -type f -printf '   %f\n'
    failed+=("$t")
  else
    echo "== $t: clean"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in ${failed[*]}"
  exit 1
fi
echo "fuzz.sh: ${#targets[@]} targets clean"
