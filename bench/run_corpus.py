#!/usr/bin/env python3
"""The fleet on the corpus of hard instances (docs/corpus.md), in the in-process simulator.

Generates the corpus with mrp-corpus, runs mrp-sim on every instance CBS solves, a few
simulator seeds each, and prints per family: the fraction of runs the fleet completed (every
robot arrived, every task done), collisions, and on completed runs of goal instances with no
late robot the executed sum of costs and makespan over the CBS optimum. The CBS optimum is not
a bound for late robots (they are planned from tick 0) nor for tasks (it is the parking
instance's), so those runs count for completion only. Also why the others did not complete.

    bench/run_corpus.py --mrp-sim build/runner/mrp-sim --mrp-corpus build/bench/mrp-corpus \\
        --families all --seeds 1-20 --sim-seeds 1-3 [--json results.json] [--jobs 2]
"""

import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile


def seed_range(text):
    m = re.fullmatch(r"(\d+)(?:-(\d+))?", text)
    if not m or (m.group(2) and int(m.group(2)) < int(m.group(1))):
        raise argparse.ArgumentTypeError(f"'{text}' is not A-B or A")
    first = int(m.group(1))
    return list(range(first, int(m.group(2) or first) + 1))


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--mrp-sim", required=True)
    p.add_argument("--mrp-corpus", required=True)
    p.add_argument("--families", default="all", help="comma separated, or all")
    p.add_argument("--seeds", default="1-20", help="corpus seeds A-B")
    p.add_argument("--sim-seeds", default="1-3", type=seed_range, help="simulator seeds A-B")
    p.add_argument("--cbs-nodes", type=int, help="CBS node budget per solve (mrp-corpus's default)")
    p.add_argument("--out", help="corpus folder (default: a temporary one)")
    p.add_argument("--reuse", action="store_true",
                   help="use the corpus already in --out (its index.json) instead of writing it")
    p.add_argument("--json", help="also write the results here as JSON (-: to stdout)")
    p.add_argument("--jobs", type=int, default=1, help="simulations at once (the machine is shared)")
    p.add_argument("--timeout", type=float, default=900, help="seconds per simulation")
    p.add_argument("--loss", type=float, help="mrp-sim --loss: each transmission lost with this probability")
    p.add_argument("--kill-random", help="mrp-sim --kill-random COUNT:FROM:TO (seeded by the simulator seed)")
    return p.parse_args()


def cause(failure):
    """The kind of a failure text, to count them: its first clause without numbers."""
    first = failure.split(";")[0]
    first = re.sub(r"\(.*?\)", "", first)
    return re.sub(r"\s+", " ", re.sub(r"\d+", "N", first)).strip()


def simulate(args, folder, instance, sim_seed):
    report = os.path.join(folder, f"{instance['name']}.sim{sim_seed}.json")
    cmd = [args.mrp_sim, os.path.join(folder, instance["file"]), "--seed", str(sim_seed),
           "--quiet", "--report", report]
    if args.loss is not None:
        cmd += ["--loss", str(args.loss)]
    if args.kill_random:
        cmd += ["--kill-random", args.kill_random]
    run = {"name": instance["name"], "family": instance["family"], "sim_seed": sim_seed}
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    except subprocess.TimeoutExpired:
        return {**run, "completed": False, "failure": f"mrp-sim ran over {args.timeout} s"}
    if proc.returncode not in (0, 1) or not os.path.exists(report):
        return {**run, "completed": False,
                "failure": f"mrp-sim exit {proc.returncode}: {proc.stderr.strip()[:200]}"}
    with open(report) as f:
        r = json.load(f)
    if args.kill_random:
        # The dead excuse themselves and whom they cut off from a goal (the simulator's verdict).
        completed = bool(r["success"])
    else:
        completed = r["arrived"] == r["robots_count"] and r["tasks_done"] == r["tasks"]
    return {**run, "completed": completed, "killed": r["killed"], "collisions": r["collisions"],
            "sum_of_costs": r["sum_of_costs"], "makespan": r["makespan"],
            "final_tick": r["final_tick"], "tasks": r["tasks"], "tasks_done": r["tasks_done"],
            "arrived": r["arrived"], "robots": r["robots_count"], "failure": r["failure"],
            "wall_s": r["wall_s"]}


def mean(values):
    return sum(values) / len(values) if values else None


def summarize(instances, runs):
    by_name = {i["name"]: i for i in instances}
    s = {"instances": len(instances),
         "solvable": sum(i["solvable"] is True for i in instances),
         "unsolvable": sum(i["solvable"] is False for i in instances),
         "unknown": sum(i["solvable"] is None for i in instances),
         "runs": len(runs), "completed": sum(r["completed"] for r in runs),
         "collisions": sum(r.get("collisions", 0) for r in runs)}
    s["completed_fraction"] = s["completed"] / s["runs"] if runs else None
    soc, makespan = [], []
    for r in runs:
        i = by_name[r["name"]]
        optimum = i["cbs_sum_of_costs"]
        if (r["completed"] and not r.get("killed") and i["tasks"] == 0 and i["late_robots"] == 0
                and optimum):
            soc.append(r["sum_of_costs"] / i["cbs_sum_of_costs"])
            makespan.append(r["makespan"] / max(1, i["cbs_makespan"]))
    s["compared"] = len(soc)
    s["soc_over_optimum"] = mean(soc)
    s["makespan_over_optimum"] = mean(makespan)
    causes = {}
    for r in runs:
        if not r["completed"]:
            causes[cause(r["failure"])] = causes.get(cause(r["failure"]), 0) + 1
    s["not_completed_by_cause"] = dict(sorted(causes.items(), key=lambda kv: -kv[1]))
    return s


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def print_table(families, total):
    print("| family | instances | solvable (unknown, unsolvable) | runs | completed | collisions "
          "| SOC / CBS optimum | makespan / CBS | runs compared |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, s in list(families.items()) + [("all", total)]:
        print(f"| {name} | {s['instances']} | {s['solvable']} ({s['unknown']}, {s['unsolvable']}) "
              f"| {s['runs']} | {s['completed']} ({fmt(s['completed_fraction'], '.0%')}) "
              f"| {s['collisions']} | {fmt(s['soc_over_optimum'], '.3f')} "
              f"| {fmt(s['makespan_over_optimum'], '.3f')} | {s['compared']} |")
    print()
    print("Runs not completed, by cause:")
    for c, n in total["not_completed_by_cause"].items():
        print(f"  {n:4d}  {c}")


def main():
    args = parse_args()
    folder = args.out or tempfile.mkdtemp(prefix="mrp-corpus-")
    if args.reuse and not args.out:
        sys.exit("error: --reuse needs --out")
    if not args.reuse:
        cmd = [args.mrp_corpus, "--family", args.families, "--seeds", args.seeds, "--out", folder,
               "--quiet"]
        if args.cbs_nodes:
            cmd += ["--cbs-nodes", str(args.cbs_nodes)]
        gen = subprocess.run(cmd, capture_output=True, text=True)
        if gen.returncode != 0:
            sys.exit(f"error: mrp-corpus failed: {gen.stderr.strip()}")
    with open(os.path.join(folder, "index.json")) as f:
        instances = json.load(f)["instances"]
    # A reused corpus may hold more than asked for.
    wanted = None if args.families == "all" else set(args.families.split(","))
    seeds = set(seed_range(args.seeds))
    instances = [i for i in instances
                 if (wanted is None or i["family"] in wanted) and i["seed"] in seeds]
    jobs = [(i, s) for i in instances if i["solvable"] is True for s in args.sim_seeds]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        runs = list(pool.map(lambda job: simulate(args, folder, *job), jobs))
    families = {}
    for name in dict.fromkeys(i["family"] for i in instances):
        families[name] = summarize([i for i in instances if i["family"] == name],
                                   [r for r in runs if r["family"] == name])
    total = summarize(instances, runs)
    print(f"corpus {folder}: seeds {args.seeds}, simulator seeds {args.sim_seeds[0]}-"
          f"{args.sim_seeds[-1]}")
    print_table(families, total)
    if args.json:
        result = {"command": sys.argv, "families": families, "total": total, "runs": runs}
        if args.json == "-":
            print(json.dumps(result, indent=2))
        else:
            with open(args.json, "w") as f:
                json.dump(result, f, indent=2)
                f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
