#!/usr/bin/env python3
"""Summarises run_cbs_suite.sh output: one Markdown table of solved counts and runtimes per map,
solver and K, then the per-instance figures.

    bench/summarize_cbs.py cbs.jsonl [more.jsonl ...]
"""
import json
import statistics
import sys
from collections import defaultdict


def read_runs(files):
    """Every JSON line of the files (other lines are progress); exits if there is none."""
    runs = []
    for name in files:
        with open(name) as f:
            runs += [json.loads(line) for line in f if line.startswith("{")]
    if not runs:
        sys.exit("no runs")
    return runs


def main(files):
    runs = read_runs(files)
    invalid = [r for r in runs if r["solved"] and not r["valid"]]
    for r in runs:  # an ablation names a solver of its own
        r["solver"] += "".join(" -" + name for name in r.get("off", []))
    groups = defaultdict(list)
    for r in runs:
        groups[(r["map"].removesuffix(".map"), r["solver"], r["K"])].append(r)
    print("| map | solver | K | solved | median runtime s (solved) | max runtime s (solved) "
          "| mean SOC (solved) | mean HL expanded (solved) |")
    print("|---|---|---|---|---|---|---|---|")
    for (m, solver, k), rs in sorted(groups.items()):
        ok = [r for r in rs if r["solved"]]
        med = f"{statistics.median(r['runtime_s'] for r in ok):.3f}" if ok else "-"
        mx = f"{max(r['runtime_s'] for r in ok):.3f}" if ok else "-"
        soc = f"{statistics.mean(r['sum_of_costs'] for r in ok):.1f}" if ok else "-"
        hl = f"{statistics.mean(r['hl_expanded'] for r in ok):.0f}" if ok else "-"
        print(f"| {m} | {solver} | {k} | {len(ok)}/{len(rs)} | {med} | {mx} | {soc} | {hl} |")
    print()
    print("| map | scen | K | solver | solved | runtime s | SOC | lower bound | HL expanded "
          "| LL expanded |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in sorted(runs, key=lambda r: (r["map"], r["scen"], r["solver"], r["K"])):
        soc = r["sum_of_costs"] if r["solved"] else "-"
        print(f"| {r['map'].removesuffix('.map')} | {r['scen'].removesuffix('.scen')} | {r['K']} "
              f"| {r['solver']} | {'yes' if r['solved'] else 'no'} | {r['runtime_s']:.3f} | {soc} "
              f"| {r['lower_bound']} | {r['hl_expanded']} | {r['ll_expanded']} |")
    if invalid:
        print(f"\n{len(invalid)} solved runs FAILED validation")
        sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
