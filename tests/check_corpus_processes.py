#!/usr/bin/env python3
"""The hard corpus with real processes: mrp-corpus writes a few instances, mrp-run runs each
(one robot_agent process per robot over DDS, a free DDS domain per run), and every run must
complete (every robot arrived, every task done) with 0 collisions. The default suite's cases
(tests/CMakeLists.txt) include ones the fleet did not complete before deadlock repair
(docs/design.md section 10, docs/corpus.md): late-joiners-6, whose late robot starts on another
robot's goal, and a head-on swap.

  tests/check_corpus_processes.py --mrp-corpus build/bench/mrp-corpus \
      --mrp-run build/runner/mrp-run head-on-swap:3 corridor-ring:2 late-joiners:6
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mrp-corpus", required=True)
    p.add_argument("--mrp-run", required=True)
    p.add_argument("cases", nargs="+", help="FAMILY:SEED")
    args = p.parse_args()
    failed = 0
    with tempfile.TemporaryDirectory(prefix="mrp-corpus-run-") as out:
        for case in args.cases:
            family, seed = case.split(":")
            subprocess.run([args.mrp_corpus, "--family", family, "--seeds", seed, "--out", out,
                            "--quiet"], check=True, stdout=subprocess.DEVNULL)
            name = f"{family}-{seed}"
            report = os.path.join(out, f"{name}.run.json")
            proc = subprocess.run([args.mrp_run, os.path.join(out, f"{name}.yaml"), "--report",
                                   report], capture_output=True, text=True, timeout=600)
            r = json.load(open(report)) if os.path.exists(report) else {}
            ok = proc.returncode == 0 and r.get("success") and r.get("collisions") == 0
            print(f"{name}: exit {proc.returncode}, arrived {r.get('arrived')}, collisions "
                  f"{r.get('collisions')}, sum of costs {r.get('sum_of_costs')}"
                  + ("" if ok else f"; FAILED: {r.get('failure', proc.stderr[-300:])}"),
                  flush=True)
            failed += not ok
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
