#!/usr/bin/env python3
"""The centralized planners' benchmark suites (docs/planners.md section 7): JSON lines on stdout,
one per run, progress on stderr. Every plan, mrp's and the peers', goes through mrp's validator.

    bench/run_planners_suite.py BENCH_DIR --suite optimal|bounded|fast|anytime \\
        [--scens 1-10] [--maps M,...] [--time-limit 30] [--nice 19] [--mrp-bench PATH] \\
        [--cbsh2rtc PATH] [--eecbs PATH] [--lacam3 PATH] > suite.jsonl

BENCH_DIR holds the MovingAI maps/ and scen/ folders. Suites and their solvers:
  optimal  K = 10..50:         mrp cbs-all;  CBSH2-RTC (--cbsh2rtc)
  bounded  K = 10..100, w 1.2: mrp eecbs;    EECBS (--eecbs)
  fast     K = 100..1000:      mrp lacam (first solution), pp (prioritized, restarts), rpp;
                               lacam3 --no-star (--lacam3)
  anytime  the scen's full K:  mrp lacam-star; lacam3 (its default: improves until the limit)
For each map, scen and solver the ladder of K stops at its first failure; at each K the solvers
run one after the other (peer and mrp interleaved). Time limits are CPU seconds (the peers
measure CPU time too, except lacam3, whose -t is wall time; its threads' CPU time is counted in
process_cpu_s). The peers are run, never built, here; which commits and commands built them:
docs/benchmarks.md, "Centralized planners against CBSH2-RTC, EECBS and lacam3".
"""
import argparse
import json
import os
import re
import resource
import subprocess
import sys
import tempfile

MAPS = ["empty-8-8", "random-32-32-10", "maze-32-32-2", "room-32-32-4", "den312d",
        "warehouse-10-20-10-2-1"]
FAST_MAPS = ["warehouse-10-20-10-2-1", "den312d"]
LADDERS = {"optimal": list(range(10, 51, 10)), "bounded": list(range(10, 101, 10)),
           "fast": list(range(100, 1001, 100))}


def scen_range(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def agents_in(scen):
    with open(scen) as f:
        return sum(1 for line in f if line.strip()) - 1  # first line: "version 1"


class Runner:
    def __init__(self, args):
        self.args = args
        self.tmp = tempfile.mkdtemp(prefix="mrp-suite-")

    def files(self, m, s):
        root = self.args.bench_dir
        return f"{root}/maps/{m}.map", f"{root}/scen/{m}-random-{s}.scen"

    def wall_limit(self):
        """Wall seconds after which a run counts as hung (a loaded machine stretches CPU time)."""
        return self.args.time_limit * self.args.wall_factor + 60

    def timed(self, cmd, wall_limit):
        """Runs cmd; its CPU seconds (user + system, all threads and children)."""
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        try:
            p = subprocess.run(["nice", "-n", str(self.args.nice)] + cmd, capture_output=True,
                               text=True, timeout=wall_limit)
            out, code = p.stdout, p.returncode
        except subprocess.TimeoutExpired:  # a hung run counts as unsolved
            out, code = "", -9
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        return out, code, cpu

    def validate(self, m, s, k, paths):
        """mrp's validator on a peer's paths ([[(x, y), ...] per agent])."""
        mapf, scen = self.files(m, s)
        f = os.path.join(self.tmp, "paths.txt")
        with open(f, "w") as out:
            for p in paths:
                out.write(" ".join(f"{x},{y}" for x, y in p) + "\n")
        r = subprocess.run([self.args.mrp_bench, "validate", "--map", mapf, "--scen", scen,
                            "--agents", str(k), "--paths", f], capture_output=True, text=True)
        return json.loads(r.stdout.splitlines()[-1])

    # --- mrp ---
    def mrp(self, m, s, k, solver):
        mapf, scen = self.files(m, s)
        limit = str(self.args.time_limit)
        common = ["--map", mapf, "--scen", scen, "--agents", str(k), "--time-limit", limit]
        if solver in ("cbs-all", "eecbs"):
            cmd = ["cbs", "--solver", solver, "--w", str(self.args.w)] + common
        elif solver in ("lacam", "lacam-star"):
            cmd = ["lacam"] + common + (["--first"] if solver == "lacam" else [])
        elif solver in ("pp", "rpp"):
            cmd = ["mapf", "--solver", "pp-sipp", "--restarts", "100"] + common + \
                  (["--rpp"] if solver == "rpp" else [])
        out, code, cpu = self.timed([self.args.mrp_bench] + cmd, self.wall_limit())
        lines = [l for l in out.splitlines() if l.startswith("{")]
        r = json.loads(lines[-1]) if lines else {"solved": False, "status": f"exit {code}"}
        r["process_cpu_s"] = cpu
        r["solver"] = "mrp-" + solver
        return r

    # --- peers ---
    def cbsh(self, exe, m, s, k, name, extra):
        mapf, scen = self.files(m, s)
        csv = os.path.join(self.tmp, "stats.csv")
        paths = os.path.join(self.tmp, "peer_paths.txt")
        for f in (csv, paths):
            if os.path.exists(f):
                os.remove(f)
        cmd = [exe, "-m", mapf, "-a", scen, "-k", str(k), "-t", str(self.args.time_limit),
               "-o", csv, "--outputPaths", paths, "-s", "0"] + extra
        _, code, cpu = self.timed(cmd, self.wall_limit())
        r = {"solver": name, "process_cpu_s": cpu, "solved": False}
        if not os.path.exists(csv):
            r["status"] = f"exit {code}"
            return r
        with open(csv) as f:
            rows = f.read().splitlines()
        head, row = rows[0].split(","), rows[-1].split(",")
        stats = dict(zip([h.strip() for h in head], row))
        r["cpu_s"] = float(stats["runtime"])
        r["hl_expanded"] = int(stats["#high-level expanded"])
        cost = int(stats["solution cost"])
        r["lower_bound"] = int(float(stats["min f value"]))
        r["solved"] = cost >= 0 and os.path.exists(paths)
        if r["solved"]:
            agent_paths = []
            with open(paths) as f:
                for line in f:
                    cells = re.findall(r"\((\d+),(\d+)\)", line)
                    agent_paths.append([(int(c), int(rw)) for rw, c in cells])  # (row, col)
            v = self.validate(m, s, k, agent_paths)
            r.update(valid=v["valid"], sum_of_costs=v["sum_of_costs"], reported_cost=cost)
        return r

    def lacam3(self, m, s, k, star):
        mapf, scen = self.files(m, s)
        out = os.path.join(self.tmp, "lacam3.txt")
        if os.path.exists(out):
            os.remove(out)
        cmd = [self.args.lacam3, "-m", mapf, "-i", scen, "-N", str(k), "-t",
               str(self.args.time_limit), "-v", "0", "-o", out] + ([] if star else ["--no-star"])
        _, code, cpu = self.timed(cmd, self.wall_limit())
        r = {"solver": "lacam3" if star else "lacam3-first", "process_cpu_s": cpu,
             "cpu_s": cpu, "solved": False}
        if not os.path.exists(out):
            r["status"] = f"exit {code}"
            return r
        fields, solution = {}, []
        with open(out) as f:
            in_solution = False
            for line in f:
                line = line.strip()
                if line == "solution=":
                    in_solution = True
                elif in_solution and re.match(r"\d+:", line):
                    solution.append([(int(x), int(y)) for x, y in re.findall(r"\((\d+),(\d+)\)", line)])
                elif "=" in line:
                    key, _, value = line.partition("=")
                    fields[key] = value
        r["solved"] = fields.get("solved") == "1" and bool(solution)
        r["first_solution_s"] = int(fields.get("comp_time_initial_solution", -1)) / 1000.0
        r["first_sum_of_loss"] = int(fields.get("cost_initial_solution", -1))
        r["wall_s"] = int(fields.get("comp_time", -1)) / 1000.0
        if r["solved"]:
            paths = [[config[i] for config in solution] for i in range(k)]
            v = self.validate(m, s, k, paths)
            r.update(valid=v["valid"], sum_of_costs=v["sum_of_costs"],
                     sum_of_loss=v["sum_of_loss"])
        return r


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench_dir")
    ap.add_argument("--suite", required=True, choices=["optimal", "bounded", "fast", "anytime"])
    ap.add_argument("--maps", help="comma separated (default: the suite's)")
    ap.add_argument("--scens", default="1-10", help="scen numbers, e.g. 1-10 (keep 11-25 unseen)")
    ap.add_argument("--time-limit", type=float, default=30.0, help="CPU seconds per run")
    ap.add_argument("--w", type=float, default=1.2)
    ap.add_argument("--nice", type=int, default=19, help="niceness of every solver run")
    ap.add_argument("--wall-factor", type=float, default=3.0,
                    help="a run is killed after time-limit * this + 60 wall seconds")
    ap.add_argument("--mrp-bench", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                        "bench", "mrp-bench"))
    ap.add_argument("--cbsh2rtc")
    ap.add_argument("--eecbs")
    ap.add_argument("--lacam3")
    ap.add_argument("--solvers", help="comma separated subset of the suite's solvers")
    args = ap.parse_args()
    if not os.path.isdir(os.path.join(args.bench_dir, "maps")):
        sys.exit(f"{args.bench_dir}: no maps/ folder")
    runner = Runner(args)
    suite = args.suite
    maps = args.maps.split(",") if args.maps else (FAST_MAPS if suite in ("fast", "anytime")
                                                   else MAPS)
    solvers = {
        "optimal": ["mrp-cbs-all"] + (["cbsh2rtc"] if args.cbsh2rtc else []),
        "bounded": ["mrp-eecbs"] + (["eecbs"] if args.eecbs else []),
        "fast": ["mrp-lacam", "mrp-pp", "mrp-rpp"] + (["lacam3-first"] if args.lacam3 else []),
        "anytime": ["mrp-lacam-star"] + (["lacam3"] if args.lacam3 else []),
    }[suite]
    if args.solvers:
        solvers = [s for s in solvers if s in args.solvers.split(",")]

    def run(solver, m, s, k):
        if solver.startswith("mrp-"):
            return runner.mrp(m, s, k, solver[4:])
        if solver == "cbsh2rtc":
            return runner.cbsh(args.cbsh2rtc, m, s, k, "cbsh2rtc", [])
        if solver == "eecbs":
            return runner.cbsh(args.eecbs, m, s, k, "eecbs", ["--suboptimality", str(args.w)])
        return runner.lacam3(m, s, k, solver == "lacam3")

    for m in maps:
        for s in scen_range(args.scens):
            _, scen = runner.files(m, s)
            available = agents_in(scen)
            ladder = [available] if suite == "anytime" else \
                [k for k in LADDERS[suite] if k <= available]
            alive = set(solvers)
            for k in ladder:
                for solver in solvers:
                    if solver not in alive:
                        continue
                    print(f"{suite}: {m} random-{s} K={k} {solver}", file=sys.stderr, flush=True)
                    r = run(solver, m, s, k)
                    r.update(suite=suite, map=m, scen=s, K=k, solver=r["solver"],
                             time_limit=args.time_limit)
                    if suite == "bounded":
                        r["w"] = args.w
                    print(json.dumps(r, sort_keys=True), flush=True)
                    if r.get("solved") and not r.get("valid", False):
                        print(f"INVALID plan: {m} random-{s} K={k} {solver}", file=sys.stderr)
                    if not r.get("solved"):
                        alive.discard(solver)


if __name__ == "__main__":
    main()
