#!/usr/bin/env python3
"""Chooses each stack's tuning (planning grip share and track margin) by study on tuning seeds.

For every stack named, each candidate (share, margin) becomes a stack of its own in a temporary
stacks file (the stack's LLC and aids, that tuning), and one `codrive study` runs them all on the
same perturbed cars of a tuning seed (config/study.yaml `tuning_seeds`; never a reporting seed).
Per stack the candidate chosen is the one with the most cars on track, then the fastest mean
best lap. It prints the table and the
chosen values; --write records them in the stacks file.

    python3 scripts/tune_stacks.py --stacks paper,baseline --runs 10 --laps 3 --seed 1000 \
        --track data/tracks/default_circuit.csv [--write]
"""
import argparse
import datetime
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import doc_block  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARES = (0.90, 0.94, 0.97, 1.0)
MARGINS = (0.6, 0.8)


def read_stacks(path):
    """The stacks file as {name: text of its block}, in order (a flat YAML map of maps)."""
    blocks, name = {}, None
    for line in open(path):
        m = re.match(r"^([A-Za-z0-9_+\-]+):", line)
        if m:
            name = m.group(1)
            blocks[name] = line
        elif name is not None:
            blocks[name] += line
    return blocks


def with_tuning(block, name, share, margin):
    block = re.sub(r"^[^:\n]+:", name + ":", block, count=1)
    block = re.sub(r"planning_grip_1: [0-9.]+", f"planning_grip_1: {share}", block)
    return re.sub(r"track_margin_m: [0-9.]+", f"track_margin_m: {margin}", block)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stacks", default="paper,baseline")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--laps", type=int, default=3)
    ap.add_argument("--seed", type=int, default=1000)
    ap.add_argument("--track", default=os.path.join(ROOT, "data/tracks/default_circuit.csv"))
    ap.add_argument("--codrive", default=os.path.join(ROOT, "build/apps/codrive/codrive"))
    ap.add_argument("--stacks-config", default=os.path.join(ROOT, "config/stacks.yaml"))
    ap.add_argument("--write", action="store_true", help="record the chosen tuning in the stacks file")
    args = ap.parse_args()

    blocks = read_stacks(args.stacks_config)
    names = args.stacks.split(",")
    with tempfile.TemporaryDirectory() as tmp:
        candidates, text = {}, ""
        for stack in names:
            for share in SHARES:
                for margin in MARGINS:
                    cand = f"{stack.replace('+', 'p')}_g{round(share * 100)}_m{round(margin * 100)}"
                    candidates[cand] = (stack, share, margin)
                    text += with_tuning(blocks[stack], cand, share, margin)
        stacks_file = os.path.join(tmp, "stacks.yaml")
        open(stacks_file, "w").write(text)
        out = os.path.join(tmp, "study")
        cmd = [args.codrive, "study", "--runs", str(args.runs), "--laps", str(args.laps), "--seed", str(args.seed),
               "--track", args.track, "--stacks-config", stacks_file, "--stack", ",".join(candidates), "--out", out]
        done = subprocess.run(cmd, stdout=subprocess.DEVNULL)
        if done.returncode != 0:
            sys.exit(f"tune_stacks: the study failed (exit {done.returncode}): {' '.join(cmd)}")
        study = json.load(open(os.path.join(out, "study.json")))
    if study["settings"].get("seed_purpose", "tuning") != "tuning":
        sys.exit(f"tune_stacks: seed {args.seed} is a reporting seed (config/study.yaml tuning_seeds)")

    rows = {c: {"runs": 0, "on_track": 0, "best": []} for c in candidates}
    for r in study["runs"]:
        row = rows[r["stack"]]
        row["runs"] += 1
        if r["completed"] and not r["left_track"]:
            row["on_track"] += 1
            row["best"].append(r["best_lap_s"])
    print(doc_block.stamp(datetime.date.today().isoformat(),
                          extra=f"{os.path.basename(args.track)}, seed {args.seed}, {args.runs} cars x {args.laps} laps"))
    print()
    print("| candidate | on track | best lap mean |")
    print("| --- | --- | --- |")
    chosen = {}
    for cand, (stack, share, margin) in candidates.items():
        row = rows[cand]
        mean = sum(row["best"]) / len(row["best"]) if row["best"] else float("inf")
        print(f"| {cand} | {row['on_track']}/{row['runs']} | {mean:.3f} s |")
        key = (-row["on_track"], mean)
        if stack not in chosen or key < chosen[stack][0]:
            chosen[stack] = (key, share, margin)
    for stack, (_, share, margin) in chosen.items():
        print(f"{stack}: planning_grip_1 {share}, track_margin_m {margin}")
    if args.write:
        text = open(args.stacks_config).read()
        for stack, (_, share, margin) in chosen.items():
            blocks = read_stacks(args.stacks_config)
            text = text.replace(blocks[stack], with_tuning(blocks[stack], stack, share, margin))
            open(args.stacks_config, "w").write(text)


if __name__ == "__main__":
    main()
