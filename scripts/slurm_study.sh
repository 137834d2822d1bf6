#!/usr/bin/env bash
# Runs a `codrive study` as SHARDS shards on a Slurm cluster and merges them into OUT/study.json:
#   scripts/slurm_study.sh [--launcher slurm|parallel] TRACK RUNS LAPS SHARDS OUT [codrive study options...]
# slurm (default): one job array `sbatch --array=1-SHARDS`, task K running
#   `codrive study --shard K/SHARDS --out OUT/shard_K`, then a merge job that depends on the whole
#   array (afterok; killed if a shard fails); the script waits for it (polling scontrol each second,
#   as `sbatch --wait` does more slowly) and returns when OUT/study.json is there (exit 0) or a
#   shard or the merge failed (exit 3).
# parallel: the same shards on this machine through GNU parallel, then the merge.
# The options after OUT go to every shard (e.g. --stack both --seed 7 --jobs 1; the default here is
# --jobs 1 per shard, so the shards fill the cores). The codrive binary: $CODRIVE, else the build
# tree's build/apps/codrive/codrive. Extra sbatch options (partition, time, account): $SBATCH_ARGS.
# Shard logs: OUT/logs/shard_K.log. Tested on a single-node Slurm 22.05 (Debian slurm-wlm, munge)
# started on localhost by tests/apps/slurm_local.sh (tests/apps/study_slurm_test.cpp).
set -euo pipefail
launcher=slurm
if [ "${1:-}" = "--launcher" ]; then launcher=$2; shift 2; fi
if [ $# -lt 5 ]; then
  sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
track=$1 runs=$2 laps=$3 shards=$4 out=$5
shift 5
here=$(cd "$(dirname "$0")/.." && pwd)
codrive=${CODRIVE:-$here/build/apps/codrive/codrive}
[ -x "$codrive" ] || { echo "slurm_study.sh: no codrive binary at $codrive (set CODRIVE)" >&2; exit 2; }
case "$shards" in ''|*[!0-9]*) echo "slurm_study.sh: SHARDS must be a positive number" >&2; exit 2 ;; esac
[ "$shards" -ge 1 ] || { echo "slurm_study.sh: SHARDS must be >= 1" >&2; exit 2; }
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)
[ -e "$track" ] && track=$(realpath "$track")   # else the name of a bundled track
extra=(--jobs 1 "$@")   # a later --jobs in "$@" wins
study_cmd() {  # the shard command with the task's index as $1 (quoted for a shell)
  printf '%q ' "$codrive" study --track "$track" --runs "$runs" --laps "$laps" "${extra[@]}"
  printf -- '--shard %s/%s --out %q/shard_%s' "$1" "$shards" "$out" "$1"
}
merge_cmd() {
  printf '%q ' "$codrive" study merge
  for k in $(seq 1 "$shards"); do printf '%q ' "$out/shard_$k"; done
  printf -- '--out %q' "$out"
}

case "$launcher" in
  slurm)
    command -v sbatch >/dev/null || { echo "slurm_study.sh: sbatch not found" >&2; exit 2; }
    # shellcheck disable=SC2086
    array=$(sbatch --parsable ${SBATCH_ARGS:-} --job-name=codrive-study --array="1-$shards" --cpus-per-task=1 \
            --output="$out/logs/shard_%a.log" --chdir="$out" \
            --wrap="$(study_cmd '$SLURM_ARRAY_TASK_ID')")
    array=${array%%;*}
    echo "slurm_study.sh: shards in job array $array" >&2
    # shellcheck disable=SC2086
    merge=$(sbatch --parsable ${SBATCH_ARGS:-} --job-name=codrive-study-merge --dependency="afterok:$array" \
            --kill-on-invalid-dep=yes --output="$out/logs/merge.log" --chdir="$out" --wrap="$(merge_cmd)")
    merge=${merge%%;*}
    # wait for the merge (like sbatch --wait, which polls only every few seconds)
    while :; do
      state=$(scontrol -o show job "$merge" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)
      case "$state" in
        COMPLETED) break ;;
        PENDING|CONFIGURING|RUNNING|COMPLETING|SUSPENDED|REQUEUED|RESIZING) sleep 1 ;;
        '') [ -f "$out/study.json" ] && break   # the job's record is gone already
            echo "slurm_study.sh: merge job $merge vanished without OUT/study.json" >&2; exit 3 ;;
        *) echo "slurm_study.sh: merge job $merge ended $state (a shard failed?); logs in $out/logs" >&2; exit 3 ;;
      esac
    done
    ;;
  parallel)
    command -v parallel >/dev/null || { echo "slurm_study.sh: GNU parallel not found" >&2; exit 2; }
    seq 1 "$shards" | parallel --will-cite --halt now,fail=1 --jobs "$(nproc)" \
      "$(study_cmd '{}') > $(printf %q "$out")/logs/shard_{}.log 2>&1"
    eval "$(merge_cmd)" > "$out/logs/merge.log" 2>&1
    ;;
  *) echo "slurm_study.sh: --launcher is slurm or parallel, not '$launcher'" >&2; exit 2 ;;
esac
echo "slurm_study.sh: merged study in $out/study.json" >&2
