#!/usr/bin/env bash
# Regenerates the measured tables of docs/ on this machine: short runs of codrive and of the
# benchmarks into OUT (default out/docs), then the table scripts write each page's generated
# block in place (docs/results.md, docs/performance.md); the runs' stderr goes to OUT/stderr.log.
# Needs a build with the benchmarks (bash scripts/build.sh -DCODRIVE_BUILD_BENCH=ON).
#   bash scripts/docs_tables.sh [PART...]    PART: laps tro maneuver bench study car (default: all)
# On 2 cores: laps 2 min, tro and maneuver under 1 min, bench a few minutes, study 10 min, car 8 min
# (real time)
# quiet (20 min under load). Run it on a quiet machine: the timings and, through MPC-Curv's time budget, the
# closed-loop results depend on the load.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out/docs}
codrive=${CODRIVE:-build/apps/codrive/codrive}
bench=${BENCH_DIR:-build/bench}
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(laps tro maneuver bench study car)
tracks=(default_circuit fsg2019_cones.csv fsg2023_cones.csv)
mkdir -p "$out"

# exit 3 is a run that failed (a stack off the track): its outputs are a result
allow3() { "$@" || { s=$?; [ "$s" -eq 3 ] || exit "$s"; }; }
# the machine's load average over the last minute, when a part starts (the tables say it)
load() { echo "load average $(cut -d' ' -f1 /proc/loadavg) at the start"; }

for part in "${parts[@]}"; do
  case "$part" in
    laps)  # lap times, MPC step times and braking of the three stacks, 10 laps on the car
      note=$(load)
      dirs=()
      for t in "${tracks[@]}"; do
        allow3 "$codrive" compare --track "$t" --laps 10 --out "$out/compare_${t%.*}" 2>>"$out/stderr.log"
        dirs+=("$out/compare_${t%.*}")
      done
      python3 scripts/run_table.py laps "${dirs[@]}" --note "$note" --write docs/results.md
      python3 scripts/run_table.py braking "${dirs[@]}" --note "$note" --write docs/results.md
      python3 scripts/run_table.py mpc "${dirs[@]}" --note "$note" --write docs/performance.md
      ;;
    tro)  # TRO's solve and its accuracy, with and without the low-speed substeps
      note=$(load)
      sed 's/^  substeps_below_mps: [0-9.]*/  substeps_below_mps: 0.0/' config/tro.yaml > "$out/tro_no_substeps.yaml"
      dirs=()
      for t in "${tracks[@]}"; do
        allow3 "$codrive" optimize --track "$t" --out "$out/optimize_${t%.*}" 2>>"$out/stderr.log"
        allow3 "$codrive" optimize --track "$t" --tro-config "$out/tro_no_substeps.yaml" \
          --out "$out/optimize_${t%.*}_no_substeps" 2>>"$out/stderr.log"
        dirs+=("$out/optimize_${t%.*}" "$out/optimize_${t%.*}_no_substeps")
      done
      python3 scripts/run_table.py tro "${dirs[@]}" --note "$note" --write docs/performance.md
      ;;
    maneuver)  # the bundled car's launch, skidpad and coast-down
      allow3 "$codrive" maneuver --type launch --out "$out/maneuver_launch" 2>>"$out/stderr.log"
      allow3 "$codrive" maneuver --type launch --traction-control off --out "$out/maneuver_launch_no_tc" 2>>"$out/stderr.log"
      allow3 "$codrive" maneuver --type skidpad --out "$out/maneuver_skidpad" 2>>"$out/stderr.log"
      allow3 "$codrive" maneuver --type coastdown --out "$out/maneuver_coastdown" 2>>"$out/stderr.log"
      python3 scripts/run_table.py maneuver "$out"/maneuver_{launch,launch_no_tc,skidpad,coastdown} --write docs/results.md
      ;;
    bench)  # solver benchmarks (Google Benchmark JSON; their stamp has the load average)
      mkdir -p "$out/bench"
      "$bench/bench_tro" --benchmark_filter='BM_TroSolvers|BM_TroLongCircuit' --benchmark_format=json \
        > "$out/bench/tro.json"
      "$bench/bench_mpc" --benchmark_format=json > "$out/bench/mpc.json"
      "$bench/bench_solver_qp" --benchmark_filter='BM_QpSolveCold|BM_RiccatiFactorizeSolve' \
        --benchmark_format=json > "$out/bench/qp.json"
      python3 scripts/bench_table.py tro "$out/bench/tro.json" --write docs/performance.md
      python3 scripts/bench_table.py mpc "$out/bench/mpc.json" --write docs/performance.md
      python3 scripts/bench_table.py generic "$out/bench/qp.json" --block qp --write docs/performance.md
      ;;
    study)  # the ladder on the shipped ranges, the same cars without the safety layer, a corners study
      note=$(load)
      sed '/^emergency:/,/^[a-z]/ s/^  enabled: true/  enabled: false/' config/mpc.yaml > "$out/mpc_no_safety.yaml"
      for t in default_circuit fsg2019_cones.csv; do
        "$codrive" study --track "$t" --runs 20 --laps 3 --seed 1 --out "$out/study_${t%.*}" 2>>"$out/stderr.log"
        "$codrive" study --track "$t" --runs 20 --laps 3 --seed 1 --mpc-config "$out/mpc_no_safety.yaml" \
          --out "$out/study_${t%.*}_no_safety" 2>>"$out/stderr.log"
      done
      "$codrive" study --track fsg2019_cones.csv --mode corners --runs 64 --laps 3 --stack paper,full --seed 1 \
        --out "$out/study_corners_fsg2019_cones" 2>>"$out/stderr.log"
      python3 scripts/study_table.py --note "$note" --table ladder "$out"/study_{default_circuit,fsg2019_cones} --write docs/results.md
      python3 scripts/study_table.py --note "$note" --table safety "$out"/study_default_circuit{,_no_safety} \
        "$out"/study_fsg2019_cones{,_no_safety} --write docs/results.md
      python3 scripts/study_table.py --note "$note" --table effects "$out/study_corners_fsg2019_cones" --write docs/results.md
      ;;
    car)  # the stack as two processes over DDS on the wall clock beside the in-process loop, 5 laps
      export CYCLONEDDS_URI='<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'
      dirs=()
      # each track on the normal scheduler, FSG 2019 also with real-time priority (the car above its computer)
      for run in default_circuit:0:0 fsg2019_cones:0:0 fsg2019_cones:60:50; do
        IFS=: read -r t plant_prio drive_prio <<< "$run"
        d="$out/car_${t}_fifo$drive_prio"
        allow3 "$codrive" simulate --track "$t" --laps 5 --mpc-delay fixed --out "$d/simulate" 2>>"$out/stderr.log"
        "$codrive" plant serve --track "$t" --laps 5 --domain 77 --rt-priority "$plant_prio" --out "$d/plant" \
          2>>"$out/stderr.log" &
        allow3 "$codrive" drive --track "$t" --laps 5 --mpc-delay fixed --domain 77 --rt-priority "$drive_prio" \
          --out "$d/drive" 2>>"$out/stderr.log"
        wait $! || true
        dirs+=("$d")
      done
      python3 scripts/car_table.py laps "${dirs[@]}" --write docs/deployment.md
      python3 scripts/car_table.py timing "${dirs[@]}" --write docs/deployment.md
      ;;
    *) echo "docs_tables.sh: unknown part '$part' (laps tro maneuver bench study car)" >&2; exit 2 ;;
  esac
done
