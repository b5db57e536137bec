#!/usr/bin/env python3
"""Soak test of the fault-tolerant fleet: seeded random runs with message loss,
killed robots and partitions, each checked from the executed trajectory logs. About a third of
the fleet seeds run on test hosts (--hosts netns, as root), where the faults are the kernel's.

One seed is one run: the seed fixes the scenario, the fleet size, the loss, the kills and the
partition, and the command is printed, so a failing seed reproduces with
    tests/soak.py --mrp-run build/runner/mrp-run --seed S
Checks per run: the runner's exit code and report, and, independently of the runner, the logs:
0 vertex or swap collisions (a killed robot stays in its last logged cell for ever), every
surviving robot at its goal unless the report says dead robots made it unreachable, and no run
past its deadline. Results are JSON lines (--results), a summary line at the end."""

import argparse
import json
import os
import pathlib
import random
import shutil
import subprocess
import sys
import tempfile
import time

SOURCE = pathlib.Path(__file__).resolve().parent.parent
# (scenario, most robots it has)
SCENARIOS = [("scenarios/random-30.yaml", 30), ("scenarios/warehouse-demo.yaml", 20)]


def run_parameters(seed, quick, market=False, explore=False):
    """Everything a run does, drawn from its seed."""
    rng = random.Random(seed)
    if explore:
        # Exploration: the 3 robots of scenarios/explore-rooms.yaml, loss, at most one kill,
        # sometimes a partition.
        partition = None
        if rng.random() < 0.3:
            start = rng.randint(2, 10)
            partition = ([1], [2, 3], start, start + rng.randint(2, 10))
        return {"seed": seed, "scenario": "scenarios/explore-rooms.yaml", "agents": 3,
                "loss": rng.choice([0.0, 0.1, 0.2, 0.3]),
                "kills": 1 if rng.random() < 0.5 else 0, "kill_window": [4, 30],
                "partition": partition}
    if market:
        # The task market: all 8 robots of the demo, loss and at most one kill.
        return {"seed": seed, "scenario": "scenarios/tasks-demo.yaml", "agents": 8,
                "loss": rng.choice([0.0, 0.1, 0.2, 0.3]),
                "kills": 1 if rng.random() < 0.5 else 0, "kill_window": [4, 20],
                "partition": None}
    scenario, most = rng.choice(SCENARIOS)
    n = rng.randint(5, 10 if quick else min(30, most))
    loss = rng.choice([0.0, 0.1, 0.2, 0.3] if quick else [0.0, 0.1, 0.2, 0.3, 0.4])
    kills = int(n * rng.uniform(0.0, 0.2) + 0.5) if rng.random() < 0.7 else 0
    partition = None
    if rng.random() < 0.5:
        robots = list(range(1, n + 1))
        rng.shuffle(robots)
        cut = rng.randint(1, n - 1)
        start = rng.randint(1, 8)
        partition = (sorted(robots[:cut]), sorted(robots[cut:]), start, start + rng.randint(2, 10))
    # A share of the seeds on test hosts (one network namespace per process, kernel faults;
    # docs/networking.md). Drawn last, so that the other parameters of a seed stay as they were.
    hosts = "netns" if rng.random() < 0.3 else "one"
    if hosts == "netns" and os.geteuid() != 0:
        hosts = "one (netns needs root)"
    return {"seed": seed, "scenario": scenario, "agents": n, "loss": loss, "kills": kills,
            "kill_window": [2, 12], "partition": partition, "hosts": hosts}


def command(mrp_run, p, out_dir, faults=True):
    cmd = [str(mrp_run), str(SOURCE / p["scenario"]), "--agents", str(p["agents"]),
           "--seed", str(p["seed"]), "--quiet", "--start-timeout", "120",
           "--report", str(out_dir / "report.json"), "--log-dir", str(out_dir / "logs")]
    if p.get("hosts") == "netns":
        cmd += ["--hosts", "netns"]
    if faults:
        if p["loss"] > 0:
            cmd += ["--loss", str(p["loss"])]
        if p["kills"] > 0:
            cmd += ["--kill-random", "{}:{}:{}".format(p["kills"], *p["kill_window"])]
        if p["partition"]:
            a, b, t1, t2 = p["partition"]
            cmd += ["--partition", "{}/{}:{}:{}".format(
                ",".join(map(str, a)), ",".join(map(str, b)), t1, t2)]
    return cmd


def read_logs(log_dir):
    """robot id -> (goal, {tick: cell}) from the agents' trajectory logs."""
    robots = {}
    for log in sorted(log_dir.glob("robot-*.log")):
        if not log.name.split("-")[1].split(".")[0].isdigit() or log.name.count(".") != 1:
            continue  # robot-ID.tasks.log and the like
        goal, cells = None, {}
        for line in log.read_text().splitlines():
            if line.startswith("# robot"):
                words = line.split()
                goal = int(words[words.index("goal") + 1])
            elif line and not line.startswith("#"):
                tick, cell = line.split()[:2]
                cells[int(tick)] = int(cell)
        robots[int(log.name.split("-")[1].split(".")[0])] = (goal, cells)
    return robots


def task_completions(log_dir):
    """task id -> how often a robot logged it done (robot-ID.tasks.log lines "done TASK TICK")."""
    done = {}
    for log in sorted(log_dir.glob("robot-*.tasks.log")):
        for line in log.read_text().splitlines():
            words = line.split()
            if len(words) == 3 and words[0] == "done":
                done[int(words[1])] = done.get(int(words[1]), 0) + 1
    return done


def collisions_in_logs(robots):
    """Vertex and swap conflicts of the executed paths; after its last line a robot stays put."""
    last = max((max(c) for _, c in robots.values() if c), default=0)
    paths = {}
    for rid, (_, cells) in robots.items():
        path, cell = [], -1
        for t in range(last + 2):
            cell = cells.get(t, cell)
            path.append(cell)
        paths[rid] = path
    found = []
    ids = sorted(paths)
    for t in range(last + 2):
        where = {}
        for rid in ids:
            c = paths[rid][t]
            if c < 0:
                continue  # not on the map yet
            if c in where:
                found.append("tick {}: robots {} and {} in cell {}".format(t, where[c], rid, c))
            where[c] = rid
        if t == 0:
            continue
        for i, a in enumerate(ids):
            for b in ids[i + 1:]:
                pa, pb = paths[a], paths[b]
                if min(pa[t - 1], pa[t], pb[t - 1], pb[t]) >= 0 and pa[t - 1] == pb[t] \
                        and pa[t] == pb[t - 1] and pa[t] != pa[t - 1]:
                    found.append("tick {}: robots {} and {} swap".format(t, a, b))
    return found


def check_run(mrp_run, p, out_dir, timeout_s):
    cmd = command(mrp_run, p, out_dir)
    started = time.monotonic()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
        hung = False
    except subprocess.TimeoutExpired:
        proc, hung = None, True
    result = dict(p, command=" ".join(cmd), wall_s=round(time.monotonic() - started, 1),
                  hung=hung, problems=[])
    if hung:
        result["problems"].append("no result within {} s".format(timeout_s))
        return result
    result["exit_code"] = proc.returncode
    report_file = out_dir / "report.json"
    if not report_file.exists():
        result["problems"].append("no report; stderr: " + proc.stderr.strip()[-300:])
        return result
    report = json.loads(report_file.read_text())
    robots = read_logs(out_dir / "logs")
    conflicts = collisions_in_logs(robots)
    status = {r["id"]: r["status"] for r in report["robots"]}
    not_arrived = [rid for rid, (goal, cells) in robots.items()
                   if status.get(rid) not in ("killed", "goal_unreachable")
                   and (not cells or cells[max(cells)] != goal)]
    result.update(collisions_logs=len(conflicts), collisions_report=report["collisions"],
                  arrived=report["arrived"], killed=report["killed"],
                  goal_unreachable=report["goal_unreachable"], makespan=report["makespan"],
                  sum_of_costs=report["sum_of_costs"], replans=report["replans"],
                  waiting_ticks=report["waiting_ticks"],
                  detection=report["dead_detection_latency"],
                  rtps_out=report["rtps_messages_out"], rtps_dropped=report["rtps_messages_dropped"],
                  rtps_partitioned=report["rtps_messages_partitioned"],
                  failure=report.get("failure", ""))
    if "tasks" in report:
        result.update(tasks=report["tasks"], tasks_done=report["tasks_done"],
                      tasks_lost=report["tasks_lost"], tasks_doubled=report["tasks_doubled"])
        # From the task logs, not the runner's count: every task done once, unless the report
        # names it as made impossible by dead robots (its cell is where one may be).
        done = task_completions(out_dir / "logs")
        impossible = set(report.get("tasks_impossible", []))
        lost = [t for t in range(report["tasks"]) if t not in done and t not in impossible]
        twice = [t for t, k in done.items() if k > 1]
        result.update(tasks_impossible=sorted(impossible))
        if lost or twice or report["tasks_lost"] or report["tasks_doubled"]:
            result["problems"].append("tasks lost {}, done twice {} (report: {} and {})".format(
                lost, twice, report["tasks_lost"], report["tasks_doubled"]))
    if "exploration" in report:
        e = report["exploration"]
        result.update(explored_tick=e["explored_tick"], reachable_cells=e["reachable_cells"])
        wrong = [s["id"] for s in e["survivors"] if s["wrongly_free"] or s["wrongly_blocked"]]
        short = [s["id"] for s in e["survivors"] if s["reachable_known"] < e["reachable_cells"]]
        if wrong or short or not e["complete_and_correct"]:
            result["problems"].append("maps wrong at robots {}, incomplete at robots {}".format(
                wrong, short))
    if conflicts:
        result["problems"].append("collisions in the logs: " + "; ".join(conflicts[:3]))
    if report["collisions"]:
        result["problems"].append("the runner counted {} collisions".format(report["collisions"]))
    if not_arrived:
        result["problems"].append("survivors not at their goal: {}".format(not_arrived))
    if proc.returncode != 0:
        result["problems"].append("mrp-run exit {}: {}".format(proc.returncode,
                                                              report.get("failure", "")))
    return result


def baseline_makespan(mrp_run, p, out_dir, timeout_s):
    """Makespan of the same robots without faults. A fault-free run executes exactly the
    in-process prioritized plan (tests/test_integration.cpp checks this), so mrp-plan gives it
    in milliseconds instead of a second multi-process run."""
    out_dir.mkdir(parents=True, exist_ok=True)
    report = out_dir / "plan.json"
    mrp_plan = pathlib.Path(mrp_run).parent / "mrp-plan"
    try:
        subprocess.run([str(mrp_plan), str(SOURCE / p["scenario"]), "--agents", str(p["agents"]),
                        "--report", str(report)], capture_output=True, timeout=timeout_s)
        return json.loads(report.read_text())["makespan"]
    except (subprocess.TimeoutExpired, FileNotFoundError, json.JSONDecodeError, KeyError):
        return None


def seed_range(text):
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(text)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mrp-run", required=True, help="mrp-run executable")
    ap.add_argument("--seed", type=seed_range, default=[1], help="seed S or range A-B")
    ap.add_argument("--quick", action="store_true", help="smaller fleets (the CI subset)")
    ap.add_argument("--market", action="store_true",
                    help="task-market runs (scenarios/tasks-demo.yaml): every task done once")
    ap.add_argument("--explore", action="store_true",
                    help="exploration runs (scenarios/explore-rooms.yaml): every map true, complete")
    ap.add_argument("--baseline", action="store_true",
                    help="also plan each seed without faults (makespan increase)")
    ap.add_argument("--timeout", type=float, default=400, help="seconds per run before a hang")
    ap.add_argument("--results", help="append one JSON line per run here")
    ap.add_argument("--keep", help="keep each run's logs and report under this directory")
    args = ap.parse_args()
    failed = []
    for seed in args.seed:
        p = run_parameters(seed, args.quick, args.market, args.explore)
        work = pathlib.Path(tempfile.mkdtemp(prefix="mrp-soak-{}-".format(seed)))
        r = check_run(args.mrp_run, p, work, args.timeout)
        if args.baseline:
            r["baseline_makespan"] = baseline_makespan(args.mrp_run, p, work / "baseline",
                                                       args.timeout)
        ok = not r["problems"]
        print("seed {:4d} {} {:2d} robots loss {:.1f} kills {} partition {} hosts {} -> {} ({} s)"
              "{}".format(
            seed, pathlib.Path(p["scenario"]).stem, p["agents"], p["loss"], p["kills"],
            "yes" if p["partition"] else "no ", p.get("hosts", "one"), "ok" if ok else "FAILED",
            r["wall_s"],
            "" if ok else "\n    " + "\n    ".join(r["problems"]) + "\n    repro: " + r["command"]),
            flush=True)
        if args.results:
            with open(args.results, "a") as f:
                f.write(json.dumps(r) + "\n")
        kept = work
        if args.keep:
            kept = pathlib.Path(args.keep) / "seed-{}".format(seed)
            shutil.copytree(work, kept, dirs_exist_ok=True)
        if ok or kept != work:
            shutil.rmtree(work, ignore_errors=True)
        if not ok:
            # A failure of timing may not come back on a re-run: its logs are the evidence.
            print("    logs kept in " + str(kept), flush=True)
            failed.append(seed)
    print("soak: {} runs, {} failed{}".format(len(args.seed), len(failed),
                                             ": seeds " + " ".join(map(str, failed)) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
