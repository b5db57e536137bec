#!/usr/bin/env python3
"""Summarises bench/run_planners_suite.py output as Markdown for
docs/benchmarks.md, "Centralized planners against CBSH2-RTC, EECBS and lacam3": solved counts per
map and solver, runtime and search-tree ratios against the peers on the instances both solved,
cost checks. Exits 1 if a plan was invalid, two optimal solvers disagree on a cost, or a
bounded-suboptimal plan (either solver's) costs more than w times the best lower bound any
solver proved for its instance (an optimal cost of the optimal suite counts as one).

    bench/summarize_planners.py optimal.jsonl bounded.jsonl fast.jsonl anytime.jsonl
"""
import math
import sys
from collections import defaultdict

from summarize_cbs import read_runs  # bench/, next to this script

PEER = {"optimal": ("mrp-cbs-all", "cbsh2rtc"), "bounded": ("mrp-eecbs", "eecbs"),
        "fast": ("mrp-lacam", "lacam3-first"), "anytime": ("mrp-lacam-star", "lacam3")}


def geomean(xs):
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else float("nan")


def solved_table(runs, suite):
    by = defaultdict(lambda: defaultdict(int))
    largest = defaultdict(lambda: defaultdict(dict))
    solvers = sorted({r["solver"] for r in runs})
    for r in runs:
        by[r["map"]][r["solver"]] += bool(r.get("solved"))
        if r.get("solved"):
            best = largest[r["map"]][r["solver"]]
            best[r["scen"]] = max(best.get(r["scen"], 0), r["K"])
    print(f"\n#### {suite}: solved runs (each ladder of K stops at its first failure)\n")
    print("| map | " + " | ".join(solvers) + " |")
    print("|---" * (len(solvers) + 1) + "|")
    totals = defaultdict(int)
    for m in sorted(by):
        cells = []
        for s in solvers:
            totals[s] += by[m][s]
            ks = largest[m][s]
            cells.append(f"{by[m][s]} (largest K per scen: "
                         f"{','.join(str(ks.get(i, 0)) for i in sorted({r['scen'] for r in runs}))})")
        print(f"| {m} | " + " | ".join(cells) + " |")
    print("| total | " + " | ".join(str(totals[s]) for s in solvers) + " |")


def compare(runs, suite, problems):
    mine, peer = PEER[suite]
    key = lambda r: (r["map"], r["scen"], r["K"])
    a = {key(r): r for r in runs if r["solver"] == mine}
    b = {key(r): r for r in runs if r["solver"] == peer}
    both = [k for k in a if k in b and a[k].get("solved") and b[k].get("solved")]
    if not b:
        return
    slow = [a[k]["cpu_s"] / b[k]["cpu_s"] for k in both
            if max(a[k]["cpu_s"], b[k]["cpu_s"]) > 0.05 and b[k]["cpu_s"] > 0 and a[k]["cpu_s"] > 0]
    print(f"\n{suite}: {mine} vs {peer} on the {len(both)} runs both solved: CPU time ratio "
          f"{geomean(slow):.2f} (geometric mean over the {len(slow)} runs where either took "
          f"> 50 ms; < 1: {mine} faster)")
    if suite == "bounded":
        costs = [a[k]["sum_of_costs"] / b[k]["sum_of_costs"] for k in both]
        print(f"sum of costs, {mine}/{peer}: geometric mean {geomean(costs):.4f}; each within w of "
              f"the best lower bound of any solver (checked below)")
    if suite == "optimal":
        hl = [(a[k]["hl_expanded"], b[k]["hl_expanded"]) for k in both]
        more = sum(1 for x, y in hl if x > y)
        fewer = sum(1 for x, y in hl if x < y)
        ratio = [(x + 1) / (y + 1) for x, y in hl]
        print(f"high-level nodes expanded: {sum(x for x, _ in hl)} against {sum(y for _, y in hl)} "
              f"in total; (mrp + 1) / (peer + 1) geometric mean {geomean(ratio):.2f}; mrp more on "
              f"{more} runs, fewer on {fewer}, equal on {len(hl) - more - fewer}")
        mismatch = [k for k in both if a[k]["sum_of_costs"] != b[k]["sum_of_costs"]]
        print(f"sum of costs equal on {len(both) - len(mismatch)} of {len(both)}")
        for k in mismatch:
            problems.append(f"optimal cost mismatch at {k}: {a[k]['sum_of_costs']} vs "
                            f"{b[k]['sum_of_costs']}")
        only_peer = [k for k in b if b[k].get("solved") and not a.get(k, {}).get("solved")]
        only_mine = [k for k in a if a[k].get("solved") and not b.get(k, {}).get("solved")]
        print(f"solved by {peer} only: {sorted(only_peer)}; by {mine} only: {sorted(only_mine)}")
    if suite in ("fast", "anytime"):
        first = [(a[k]["first_sum_of_loss"], b[k]["first_sum_of_loss"]) for k in both
                 if a[k].get("first_sum_of_loss", -1) > 0 and b[k].get("first_sum_of_loss", -1) > 0]
        worse = [k for k in both if a[k].get("first_sum_of_loss", 0) > b[k].get("first_sum_of_loss", 1e18)]
        print(f"first solution, sum of loss: mrp/peer geometric mean "
              f"{geomean([x / y for x, y in first]):.3f}; mrp higher on {len(worse)} of {len(first)}")
        final = [(a[k]["sum_of_costs"], b[k]["sum_of_costs"]) for k in both]
        print(f"returned solution, sum of costs (validator): mrp/peer geometric mean "
              f"{geomean([x / y for x, y in final]):.3f}")


def per_run(runs, suite):
    print(f"\n#### {suite}: per run\n")
    cols = ["map", "scen", "K", "solver", "solved", "cpu_s", "sum_of_costs"]
    extra = {"optimal": ["hl_expanded"], "bounded": ["lower_bound", "hl_expanded"],
             "fast": ["first_solution_s", "first_sum_of_loss"],
             "anytime": ["first_solution_s", "first_sum_of_loss", "sum_of_loss"]}[suite]
    print("| " + " | ".join(cols + extra) + " |")
    print("|---" * len(cols + extra) + "|")
    for r in sorted(runs, key=lambda r: (r["map"], r["scen"], r["K"], r["solver"])):
        def f(c):
            v = r.get(c, "-")
            return f"{v:.3f}" if isinstance(v, float) else str(v)
        print("| " + " | ".join(f(c) for c in cols + extra) + " |")


def main(files):
    runs = read_runs(files)
    problems = []
    # The best lower bound known per instance: every solver's proven bound, and optimal costs.
    key = lambda r: (r["map"], r["scen"], r["K"])
    bound = defaultdict(int)
    for r in runs:
        if r["suite"] in ("optimal", "bounded") and "lower_bound" in r:
            bound[key(r)] = max(bound[key(r)], r["lower_bound"])
        if r["suite"] == "optimal" and r.get("solved"):
            bound[key(r)] = max(bound[key(r)], r["sum_of_costs"])
    for r in runs:
        if r.get("solved") and not r.get("valid"):
            problems.append(f"invalid plan: {r['map']} {r['scen']} K={r['K']} {r['solver']}")
        if r["suite"] == "bounded" and r.get("solved"):
            if r["sum_of_costs"] > r["w"] * bound[key(r)] + 1e-9:
                problems.append(f"bound broken: {r['map']} {r['scen']} K={r['K']} {r['solver']}")
    by_suite = defaultdict(list)
    for r in runs:
        by_suite[r["suite"]].append(r)
    for suite in ("optimal", "bounded", "fast", "anytime"):
        if suite not in by_suite:
            continue
        solved_table(by_suite[suite], suite)
        compare(by_suite[suite], suite, problems)
    for suite in ("optimal", "bounded", "fast", "anytime"):
        if suite in by_suite:
            per_run(by_suite[suite], suite)
    if problems:
        print("\nPROBLEMS:\n" + "\n".join(problems))
        sys.exit(1)


if __name__ == "__main__":
    main(sys.argv[1:])
