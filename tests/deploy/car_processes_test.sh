#!/usr/bin/env bash
# The stack as processes over DDS on the wall clock (codrive plant serve, codrive drive), on a
# domain and topic prefix of this test's own, on the loopback interface:
#   laps      plant + drive: a lap on track, the mission finished, the car stopped after it
#   split     plant + planner + controller as three processes, on the default circuit (its finish
#             line before a corner: the car drives on until its stop can follow the track)
#   sigkill   drive killed mid-lap: the car's failsafe brakes it to a stop
#   stale     the estimate 100 ms late from mid-lap: drive takes over and stops the car on track
#   estop     drive waits for the go on the mission topic; the emergency stop mid-lap stops the car
#   profiles  a lap with axle torques (no torque vectoring) and one with speed and steering, at once
# usage: car_processes_test.sh CODRIVE CASE [TRACK]
set -euo pipefail
codrive=$1
case_name=$2
track=${3:-fsg2019_cones}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/car_processes.XXXXXX")
cleanup() {
  # every codrive of this test has its topic prefix on its command line
  pkill -f -- "--topic-prefix codrive_test_$$" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
cd "$tmp"

# Cyclone on one machine: loopback has no multicast, so discovery goes by unicast to 127.0.0.1
export CYCLONEDDS_URI='<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>'
dds=(--domain $((10 + $$ % 200)) --topic-prefix "codrive_test_$$/")
run=(--track "$track" --noise on --seed 1)

plant() { "$codrive" plant serve "${run[@]}" "${dds[@]}" "$@" > plant.txt 2>&1; }
drive() { local out=$1; shift; "$codrive" drive "${run[@]}" "${dds[@]}" --out "$out" "$@" > "$out.txt" 2>&1; }

# check.py SUMMARY EXPRESSION...: each expression of s (the summary's JSON) must hold
check() {
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for e in sys.argv[2:]:
    if not eval(e, {"s": s}):
        print(f"{sys.argv[1]}: does not hold: {e}", file=sys.stderr)
        print(json.dumps({k: s.get(k) for k in ("completed", "failure", "laps", "max_abs_n_excess_m", "mission",
                                                 "take_over", "final_speed_mps")}, indent=1), file=sys.stderr)
        sys.exit(1)
PY
}
show() { for f in "$@"; do echo "--- $f"; tail -n 5 "$f"; done; }

case $case_name in
  laps)
    plant --laps 1 --out plant_run &
    plant_pid=$!
    drive drive_run --laps 1 || true
    wait $plant_pid || true
    show plant.txt drive_run.txt
    check plant_run/summary.json 's["completed"]' 'not s["left_track"]' 'len(s["laps"]) == 1' \
      's["final_speed_mps"] < 0.1' 'any(c["name"] == "plant" for c in s["wall_clock"]["components"])' \
      's["wall_clock"]["links"][0]["messages"] > 1000'
    check drive_run/summary.json 's["mission"]["state"] == "finished"' 's["mission"]["laps"] == 1' \
      's["take_over"]["cause"] == "mission_finished"' \
      'set(c["name"] for c in s["wall_clock"]["components"]) >= {"mpc", "safety", "llc", "motor_controller"}' \
      's["wall_clock"]["links"][0]["p50_s"] < 0.05'
    ;;
  split)
    run=(--track default_circuit --noise on --seed 1)
    plant --laps 1 --out plant_run &
    plant_pid=$!
    drive controller_run --laps 1 --run controller &
    controller_pid=$!
    drive planner_run --laps 1 --run planner || true
    wait $plant_pid || true
    wait $controller_pid || true
    show plant.txt planner_run.txt controller_run.txt
    check plant_run/summary.json 's["completed"]' 'not s["left_track"]' 's["max_abs_n_excess_m"] == 0' \
      's["final_speed_mps"] < 0.1'
    check planner_run/summary.json 's["mission"]["state"] == "finished"' \
      'set(c["name"] for c in s["wall_clock"]["components"]) == {"mpc", "mission", "safety"}'
    check controller_run/summary.json \
      'set(c["name"] for c in s["wall_clock"]["components"]) == {"llc", "motor_controller", "actuator_output"}' \
      'any("targets" in l["name"] and l["messages"] > 100 for l in s["wall_clock"]["links"])'
    ;;
  sigkill)
    plant --laps 3 --out plant_run &
    plant_pid=$!
    # started directly, so that $! is codrive's own pid (not a subshell's)
    "$codrive" drive "${run[@]}" "${dds[@]}" --out drive_run --laps 3 > drive_run.txt 2>&1 &
    drive_pid=$!
    # mid-lap, at speed: 8 s after the go
    for _ in $(seq 1 600); do grep -q "drive: go" drive_run.txt 2>/dev/null && break; sleep 0.1; done
    sleep 8
    kill -KILL $drive_pid
    wait $plant_pid || true
    show plant.txt
    check plant_run/summary.json 'not s["completed"]' '"failsafe" in s["failure"]' 's["final_speed_mps"] < 0.1' \
      'any("failsafe" in e for e in s["wall_clock"]["events"])'
    ;;
  stale)
    plant --laps 3 --out plant_run --estimate-delay 0.1 --estimate-delay-from 10 &
    plant_pid=$!
    drive drive_run --laps 3 || true
    wait $plant_pid || true
    show plant.txt drive_run.txt
    check drive_run/summary.json 's["mission"]["state"] == "emergency"' 's["take_over"]["cause"] == "stale_estimate"' \
      's["take_over"]["t_s"] > 5'
    check plant_run/summary.json 'not s["completed"]' 'not s["left_track"]' 's["max_abs_n_excess_m"] == 0' \
      's["final_speed_mps"] < 0.1'
    ;;
  estop)
    plant --laps 3 --out plant_run &
    plant_pid=$!
    drive drive_run --laps 3 --go topic &
    drive_pid=$!
    for _ in $(seq 1 600); do grep -q "drive ready" drive_run.txt 2>/dev/null && break; sleep 0.1; done
    "$codrive" mission go "${dds[@]}"
    sleep 7
    "$codrive" mission stop "${dds[@]}"
    wait $drive_pid || true
    wait $plant_pid || true
    show plant.txt drive_run.txt
    check drive_run/summary.json 's["mission"]["state"] == "emergency"' 's["take_over"]["cause"] == "emergency_stop"' \
      's["take_over"]["t_s"] > 6'
    check plant_run/summary.json 'not s["completed"]' 'not s["left_track"]' 's["final_speed_mps"] < 0.1'
    ;;
  profiles)
    for profile in axle_torques ackermann; do
      p=(--domain $((10 + $$ % 200)) --topic-prefix "codrive_test_$$_$profile/")
      "$codrive" plant serve "${run[@]}" "${p[@]}" --laps 1 --out "plant_$profile" > "plant_$profile.txt" 2>&1 &
      "$codrive" drive "${run[@]}" "${p[@]}" --laps 1 --profile "$profile" --out "drive_$profile" \
        > "drive_$profile.txt" 2>&1 &
    done
    wait || true
    show plant_*.txt drive_*.txt
    for profile in axle_torques ackermann; do
      check "plant_$profile/summary.json" 's["completed"]' 'not s["left_track"]' 's["final_speed_mps"] < 0.1'
      check "drive_$profile/summary.json" 's["mission"]["state"] == "finished"' "s[\"profile\"] == \"$profile\""
    done
    ;;
  *)
    echo "unknown case $case_name" >&2
    exit 2
    ;;
esac
