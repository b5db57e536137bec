#!/usr/bin/env python3
"""Teams following their leaders without communication, in one process: the figures of
docs/teams.md.

For each team scenario it runs `mrp-bench teams` fault-free, with 20 % of the perceptions lost,
and with every team's leader killed halfway through its arrival time alone, and prints one
markdown row per team: arrival tick, the leader alone, their ratio, robots where they end (of
those alive; cut off by the dead; beside their slot, which others parked in), slot error mean and max, members that lost sight of their
team, ticks the leaders waited for members, collisions.

  bench/team_figures.py --bench build/bench/mrp-bench scenarios/team-open-4.yaml \\
      scenarios/team-open-8.yaml scenarios/team-open-16.yaml scenarios/team-corridor-6.yaml \\
      scenarios/team-crossing.yaml

Exit status 1 if a robot collided or a run failed otherwise.
"""
import argparse
import json
import subprocess
import sys

RUNS = [("fault-free", []), ("20 % perception loss", ["--perception-loss", "0.2"]),
        ("leader killed halfway", ["--kill-leaders-halfway"])]
# Where halfway falls in a corridor, also a kill past it: the team goes on through the corridor.
EXTRA = {"team-corridor-6": [("leader killed at tick 70", ["--kill", "1:70"])]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bench", required=True, help="the mrp-bench executable")
    ap.add_argument("scenarios", nargs="+", help="team scenarios")
    args = ap.parse_args()
    print("| scenario | run | team | robots | arrival | leader alone | ratio | where they end "
          "| slot error mean / max | lost sight | paced | collisions |")
    print("|---" * 12 + "|")
    failed = 0
    for scenario in args.scenarios:
        stem = scenario.rsplit("/", 1)[-1].removesuffix(".yaml")
        for name, extra in RUNS + EXTRA.get(stem, []):
            p = subprocess.run([args.bench, "teams", "--scenario", scenario] + extra,
                               capture_output=True, text=True)
            if p.returncode not in (0, 1) or not p.stdout:
                print(p.stderr, file=sys.stderr)
                failed += 1
                continue
            for line in p.stdout.splitlines():
                d = json.loads(line)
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
