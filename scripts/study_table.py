#!/usr/bin/env python3
"""Prints the study tables from codrive study outputs, with the machine and the date they were
made on: the full stack against the baseline (one row per DIR/study.json), then each study's
ladder (every stack paired with the reference on the same cars, 95 % intervals).

    python3 scripts/study_table.py OUT/fsg2019_cones OUT/default_circuit OUT/fsg2023_cones
"""
import datetime
import json
import os
import platform
import sys


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def paired(runs):
    """Mean ratio of baseline to full best lap over the runs both stacks complete."""
    by_id = {}
    for r in runs:
        if r["completed"] and not r["left_track"]:
            by_id.setdefault(r["id"], {})[r["stack"]] = r["best_lap_s"]
    ratios = [v["baseline"] / v["full"] for v in by_id.values() if "full" in v and "baseline" in v]
    return (sum(ratios) / len(ratios) - 1.0) * 100.0 if ratios else float("nan"), len(ratios)


def main(dirs):
    print(f"{os.cpu_count()} cores, {cpu_name()}, {datetime.date.today().isoformat()}")
    print()
    print("| track | full stack: on track, best lap mean (std) | its TRO | baseline: on track, best lap mean (std) "
          "| its TRO | baseline slower (paired) | MPC failures |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for d in dirs:
        with open(os.path.join(d, "study.json")) as f:
            j = json.load(f)
        s = j["stacks"]
        cell = lambda k: (f"{s[k]['completed_runs']} / {s[k]['runs']}, {s[k]['best_lap_mean_s']:.3f} s "
                          f"({s[k]['best_lap_std_s']:.3f})" if s[k].get("best_lap_mean_s") is not None
                          else f"{s[k]['completed_runs']} / {s[k]['runs']}, -")
        slower, n = paired(j["runs"])
        failures = sum(r["mpc_failures"] for r in j["runs"])
        print(f"| {os.path.basename(os.path.normpath(d))} | {cell('full')} | {s['full']['tro_lap_time_s']:.3f} s | "
              f"{cell('baseline')} | {s['baseline']['tro_lap_time_s']:.3f} s | {slower:.1f} % ({n} runs) | {failures} |")
    for d in dirs:
        with open(os.path.join(d, "study.json")) as f:
            j = json.load(f)
        ladder = j.get("ladder")
        if not ladder:
            continue
        seed = j["settings"].get("seed")
        purpose = j["settings"].get("seed_purpose", "")
        print()
        print(f"{os.path.basename(os.path.normpath(d))}, seed {seed} ({purpose}): ladder against {ladder['reference']}")
        print()
        print("| stack | on track | best lap mean | TRO | completion vs reference | best lap vs reference (cars) "
              "| gap to TRO closed |")
        print("| --- | --- | --- | --- | --- | --- | --- |")
        for rung in ladder["rungs"]:
            best = rung.get("best_lap_mean_s")
            cells = [rung["stack"], f"{rung['completed_runs']} / {rung['runs']}",
                     f"{best:.3f} s" if best else "-", f"{rung['tro_lap_time_s']:.3f} s"]
            v = rung.get("vs_reference")
            if v:
                interval = lambda m, scale=1.0, unit="": (
                    f"{scale * m['mean']:+.2f}{unit} [{scale * m['low']:+.2f}, {scale * m['high']:+.2f}]"
                    if m and m.get("mean") is not None and m.get("low") is not None else "-")
                cells += [interval(v.get("completion_diff_1"), 100.0, " %"),
                          interval(v.get("best_lap_diff_s"), 1.0, " s") + f" ({v.get('both_completed', 0)})",
                          interval(v.get("gap_share_closed_1"), 100.0, " %")]
            else:
                cells += ["reference", "", ""]
            print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
