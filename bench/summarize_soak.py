#!/usr/bin/env python3
"""Summarize tests/soak.py results (JSON lines) as the markdown tables of docs/reliability.md.
Usage: bench/summarize_soak.py soak-results.jsonl"""

import collections
import json
import statistics
import sys


def mean(xs):
    return statistics.mean(xs) if xs else float("nan")


def main(path):
    runs = [json.loads(line) for line in open(path) if line.strip()]
    done = [r for r in runs if "collisions_logs" in r]
    failed = [r for r in runs if r["problems"]]
    print("| runs | passed | collisions (logs) | hung | survivors arrived | goal made unreachable by dead robots |")
    print("|---|---|---|---|---|---|")
    survivors = sum(r["agents"] - r["killed"] for r in done)
    arrived = sum(r["arrived"] for r in done)
    print("| {} | {} | {} | {} | {} / {} | {} |".format(
        len(runs), len(runs) - len(failed), sum(r["collisions_logs"] for r in done),
        sum(r["hung"] for r in runs), arrived, survivors, sum(r["goal_unreachable"] for r in done)))
    print()
    print("By fault mix (runs that finished; makespan increase = executed / fault-free planned):")
    print()
    print("| loss | runs | passed | with kills | with partition | makespan increase mean | "
          "max | RTPS msgs per robot-tick | dropped | partitioned |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    by_loss = collections.defaultdict(list)
    for r in done:
        by_loss[r["loss"]].append(r)
    for loss in sorted(by_loss):
        rs = by_loss[loss]
        ratios = [r["makespan"] / r["baseline_makespan"] for r in rs
                  if r.get("baseline_makespan") and r["makespan"] > 0 and not r["problems"]]
        per_tick = [r["rtps_out"] / (r["agents"] * max(1, r["makespan"])) for r in rs]
        print("| {:.0%} | {} | {} | {} | {} | {:.2f} | {:.2f} | {:.0f} | {:.1%} | {} |".format(
            loss, len(rs), sum(not r["problems"] for r in rs), sum(r["kills"] > 0 for r in rs),
            sum(bool(r["partition"]) for r in rs), mean(ratios), max(ratios, default=float("nan")),
            mean(per_tick),
            sum(r["rtps_dropped"] for r in rs) / max(1, sum(r["rtps_out"] for r in rs)),
            sum(r["rtps_partitioned"] for r in rs)))
    print()
    det = [r["detection"] for r in done if r["detection"].get("detections")]
    if det:
        print("Kill detection: {} detections in {} runs with kills, mean {:.1f} ticks, worst {} "
              "ticks (a survivor's detection tick minus the kill tick).".format(
                  sum(d["detections"] for d in det), len(det),
                  sum(d["mean_ticks"] * d["detections"] for d in det) / sum(d["detections"] for d in det),
                  max(d["max_ticks"] for d in det)))
        print()
    if failed:
        print("Failed runs:")
        print()
        for r in failed:
            print("- seed {} ({} robots, loss {}, kills {}, partition {}): {}".format(
                r["seed"], r["agents"], r["loss"], r["kills"], "yes" if r["partition"] else "no",
                "; ".join(r["problems"])))


if __name__ == "__main__":
    main(sys.argv[1])
