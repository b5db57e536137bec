#!/usr/bin/env python3
"""Teams following their leaders without communication, in one process or as processes: the
figures of docs/teams.md.

For each team scenario it runs `mrp-bench teams` fault-free, with 20 % of the perceptions lost,
and with every team's leader killed halfway through its arrival time alone, and prints one
markdown row per team: arrival tick, the leader alone, their ratio, robots where they end (of
those alive; cut off by the dead; beside their slot, which others parked in), slot error mean and max, members that lost sight of their
team, ticks the leaders waited for members, collisions.

  bench/team_figures.py --bench build/bench/mrp-bench scenarios/team-open-4.yaml \\
      scenarios/team-open-8.yaml scenarios/team-open-16.yaml scenarios/team-corridor-6.yaml \\
      scenarios/team-crossing.yaml

With --mrp-run, the same runs go through real robot_agent processes with --comm-off (every
datagram from a robot to another robot dropped), the runner playing their sensors; 20 % of the
views the runner sends are lost, and each leader is killed halfway through the team's own
fault-free arrival with processes. The leader alone still comes from mrp-bench.

  bench/team_figures.py --bench build/bench/mrp-bench --mrp-run build/runner/mrp-run \
      scenarios/team-open-4.yaml ...

Exit status 1 if a robot collided or a run failed otherwise.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

RUNS = [("fault-free", []), ("20 % perception loss", ["--perception-loss", "0.2"]),
        ("leader killed halfway", ["--kill-leaders-halfway"])]
# Where halfway falls in a corridor, also a kill past it: the team goes on through the corridor.
EXTRA = {"team-corridor-6": [("leader killed at tick 70", ["--kill", "1:70"])]}


def alone_ticks(bench, scenario):
    """Each team's leader alone, in one process (team order)."""
    p = subprocess.run([bench, "teams", "--scenario", scenario], capture_output=True, text=True)
    return [json.loads(line)["leader_alone_tick"] for line in p.stdout.splitlines()]


def process_run(mrp_run, scenario, extra, alone, communication):
    """One mrp-run of `scenario`: the team lines as mrp-bench prints them."""
    with tempfile.TemporaryDirectory() as d:
        report = os.path.join(d, "report.json")
        comm = [] if communication else ["--comm-off"]
        p = subprocess.run([mrp_run, scenario, "--quiet", "--report", report] + comm + extra,
                           capture_output=True, text=True)
        if not os.path.exists(report):
            print(p.stdout + p.stderr, file=sys.stderr)
            return None
        with open(report) as f:
            r = json.load(f)
    out = []
    for t in r["teams"][:len(alone)]:
        a = alone[t["team"] - 1]
        t.update(scenario=r["scenario"], leader_alone_tick=a, collisions=r["collisions"],
                 arrival_ratio=t["arrival_tick"] / a if a > 0 and t["arrival_tick"] >= 0 else None)
        out.append(json.dumps(t))
    return "\n".join(out)


def run_lines(args, scenario, extra, alone, halfway):
    """The JSON lines of one run, in one process or with processes."""
    if not args.mrp_run:
        p = subprocess.run([args.bench, "teams", "--scenario", scenario] + extra,
                           capture_output=True, text=True)
        if p.returncode not in (0, 1) or not p.stdout:
            print(p.stderr, file=sys.stderr)
            return None
        return p.stdout
    if extra == ["--kill-leaders-halfway"]:
        extra = [a for leader, tick in halfway.items() for a in ("--kill", f"{leader}:{tick}")]
    print(f"  mrp-run {scenario} {' '.join(extra)}", file=sys.stderr)
    return process_run(args.mrp_run, scenario, extra, alone, args.communication)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bench", required=True, help="the mrp-bench executable")
    ap.add_argument("--mrp-run", help="run the robots as processes with this mrp-run")
    ap.add_argument("--communication", action="store_true",
                    help="with --mrp-run: communication on (no --comm-off), and a run with 20 %% "
                         "of the robot-to-robot messages lost")
    ap.add_argument("scenarios", nargs="+", help="team scenarios")
    args = ap.parse_args()
    print("| scenario | run | team | robots | arrival | leader alone | ratio | where they end "
          "| slot error mean / max | lost sight | paced | collisions |")
    print("|---" * 12 + "|")
    failed = 0
    for scenario in args.scenarios:
        stem = scenario.rsplit("/", 1)[-1].removesuffix(".yaml")
        alone = alone_ticks(args.bench, scenario) if args.mrp_run else []
        halfway = {}
        link_loss = [("20 % link loss", ["--loss", "0.2"])] if args.communication else []
        for name, extra in RUNS + link_loss + EXTRA.get(stem, []):
            lines = run_lines(args, scenario, extra, alone, halfway)
            if lines is None:
                failed += 1
                continue
            for line in lines.splitlines():
                d = json.loads(line)
                if name == "fault-free":
                    arrival = d["arrival_tick"] if d["arrival_tick"] >= 0 else 200
                    halfway[d["leader"]] = max(1, arrival // 2)
                failed += 1 if d["collisions"] else 0
                ratio = "" if d["arrival_ratio"] is None else f"{d['arrival_ratio']:.2f}"
                arrival = d["arrival_tick"] if d["arrival_tick"] >= 0 else "-"
                cut = f" ({d['cut_off']} cut off)" if d["cut_off"] else ""
                cut += f" ({d['settled']} beside their slot)" if d["settled"] else ""
                print(f"| {d['scenario']} | {name} | {d['team']} | {d['members'] + 1} | {arrival} "
                      f"| {d['leader_alone_tick']} | {ratio} | {d['arrived']}/{d['alive']}{cut} "
                      f"| {d['slot_error_mean']:.2f} / {d['slot_error_max']:.2f} "
                      f"| {d['lost_sight']} | {d['paced_ticks']} | {d['collisions']} |")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
