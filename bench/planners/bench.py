"""Runs planner, Fast Downward lama-first and pyperplan on the instances, validates every plan
with `planner validate`, and prints a Markdown table (see run.sh). With `--optimal PROBLEM...`,
runs `planner plan --optimal` (A* with LM-cut) and Fast Downward's `astar(lmcut())` on those
problems instead and compares expansions per second of search."""

import argparse
import glob
import json
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

# pyperplan reads STRIPS with typing only: no action costs, no ADL.
PYPERPLAN_DOMAINS = {"blocksworld", "gripper", "logistics"}


def timed(cmd, cwd, limit):
    """(wall seconds, exit code or None on a kill, output). The command runs in its own
    process group, killed whole at the limit: Fast Downward's driver bounds its search process
    by CPU time, so under load the search outlived a killed driver and ran beside later runs."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=limit + 5)
        code = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        code = None
    return time.perf_counter() - start, code, out


def validate(planner, domain, problem, plan):
    proc = subprocess.run([planner, "validate", "--json", "--domain", domain, problem, plan],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        verdict = json.loads(proc.stdout)
    except json.JSONDecodeError:
        return False, None
    return verdict.get("valid", False), verdict.get("cost")


def run_one(name, args, domain, problem, work):
    """(wall seconds, solved, valid, cost) of one planner on one problem."""
    plan = os.path.join(work, "plan.txt")
    if os.path.exists(plan):
        os.remove(plan)
    limit = args.time_limit
    if name == "planner":
        cmd = [args.planner, "plan", "--domain", domain, problem, "-o", plan,
               "--timeout", str(limit)]
    elif name == "lama-first":
        fd = fast_downward(args.venv)
        cmd = [os.path.join(args.venv, "bin", "python"), fd, "--overall-time-limit",
               f"{limit:g}s", "--plan-file", plan, "--alias", "lama-first", domain, problem]
    else:
        d = os.path.join(work, "domain.pddl")
        p = os.path.join(work, "problem.pddl")
        shutil.copy(domain, d)
        shutil.copy(problem, p)
        if os.path.exists(p + ".soln"):
            os.remove(p + ".soln")
        cmd = [os.path.join(args.venv, "bin", "pyperplan"), "-H", "hff", "-s", "gbf", d, p]
    seconds, code, _ = timed(cmd, work, limit)
    if name == "pyperplan" and os.path.exists(os.path.join(work, "problem.pddl.soln")):
        shutil.move(os.path.join(work, "problem.pddl.soln"), plan)
    solved = code == 0 and os.path.exists(plan) and seconds <= limit
    if not solved:
        return seconds, False, False, None
    valid, cost = validate(args.planner, domain, problem, plan)
    return seconds, True, valid, cost


def fast_downward(venv):
    return glob.glob(os.path.join(venv, "lib", "python*", "site-packages", "up_fast_downward",
                                  "downward", "fast-downward.py"))[0]


def run_optimal(name, args, domain, problem, work):
    """A* with LM-cut: wall seconds, search seconds, expansions, evaluations, valid, cost."""
    plan = os.path.join(work, "plan.txt")
    if os.path.exists(plan):
        os.remove(plan)
    limit = args.time_limit
    if name == "planner":
        cmd = [args.planner, "plan", "--domain", domain, problem, "-o", plan, "--optimal",
               "--stats", "--timeout", str(limit)]
    else:
        cmd = [os.path.join(args.venv, "bin", "python"), fast_downward(args.venv),
               "--overall-time-limit", f"{limit:g}s", "--plan-file", plan, domain, problem,
               "--search", "astar(lmcut())"]
    wall, code, out = timed(cmd, work, limit)
    row = {"time": wall, "solved": code == 0 and os.path.exists(plan) and wall <= limit}
    if name == "planner":
        m = re.search(r"search \(astar with lmcut\): (\d+) expanded, \d+ generated, (\d+) "
                      r"evaluated.*?, ([0-9.]+) s,", out)
        if m:
            row.update(expanded=int(m[1]), evaluated=int(m[2]), search=float(m[3]))
    else:
        exp = re.findall(r"Expanded (\d+) state", out)
        ev = re.findall(r"Evaluated (\d+) state", out)
        st = re.findall(r"Search time: ([0-9.]+)s", out)
        if exp and ev and st:
            row.update(expanded=int(exp[-1]), evaluated=int(ev[-1]), search=float(st[-1]))
    row["valid"], row["cost"] = (validate(args.planner, domain, problem, plan)
                                 if row["solved"] else (False, None))
    return row


def optimal_main(args):
    work = tempfile.mkdtemp(prefix="bench-optimal-")
    results = []
    for problem in args.optimal:
        problem = os.path.abspath(problem)
        domain = os.path.join(os.path.dirname(problem), "domain.pddl")
        name = os.path.join(os.path.basename(os.path.dirname(problem)), os.path.basename(problem))
        row = {"problem": name}
        for planner in ["planner", "astar(lmcut())"]:
            row[planner] = run_optimal(planner, args, domain, problem, work)
            print(f"{name} {planner}: {row[planner]}", file=sys.stderr, flush=True)
        results.append(row)
    shutil.rmtree(work, ignore_errors=True)
    with open(args.results, "w") as f:
        json.dump(results, f, indent=1)
    print(f"\nA* with LM-cut, time limit {args.time_limit:g} s per run. Search s: the search alone "
          "(Fast Downward's `Search time`, planner's `--stats` search line); expansions/s = "
          "expanded / search s.\n")
    print("| problem | cost planner / FD | expanded planner / FD | search s planner / FD | "
          "wall s planner / FD | expansions/s planner / FD | ratio |")
    print("|---|---|---|---|---|---|---|")
    rates = []
    for r in results:
        p, f = r["planner"], r["astar(lmcut())"]

        def cell(x, k, fmt="{}"):
            return fmt.format(x[k]) if x.get("solved") and k in x else "-"

        def rate(x):
            return x["expanded"] / x["search"] if x.get("solved") and x.get("search") else None
        rp, rf = rate(p), rate(f)
        ratio = rp / rf if rp and rf else None
        if ratio:
            rates.append(ratio)
        invalid = "" if (not p["solved"] or p["valid"]) and (not f["solved"] or f["valid"]) \
            else " INVALID"
        print(f"| {r['problem']}{invalid} | {cell(p, 'cost')} / {cell(f, 'cost')} | "
              f"{cell(p, 'expanded')} / {cell(f, 'expanded')} | "
              f"{cell(p, 'search', '{:.3f}')} / {cell(f, 'search', '{:.3f}')} | "
              f"{p['time']:.3f} / {f['time']:.3f} | "
              f"{(f'{rp:.0f}' if rp else '-')} / {(f'{rf:.0f}' if rf else '-')} | "
              f"{(f'{ratio:.1f}x' if ratio else '-')} |")
    print(f"\nMedian ratio of expansions/s (planner / Fast Downward): {median(rates):.1f}x "
          f"over {len(rates)} problems both solve.")


def run_anytime(name, args, domain, problem, work):
    """The cheapest valid plan either anytime planner has at the time limit: (cost, wall s)."""
    for old in glob.glob(os.path.join(work, "plan*")):
        os.remove(old)
    plan = os.path.join(work, "plan")
    limit = args.time_limit
    if name == "planner":
        cmd = [args.planner, "plan", "--domain", domain, problem, "-o", plan, "--anytime",
               "--timeout", str(limit)]
    else:
        cmd = [os.path.join(args.venv, "bin", "python"), fast_downward(args.venv),
               "--overall-time-limit", f"{limit:g}s", "--plan-file", plan, "--alias", "lama",
               domain, problem]
    seconds, _, _ = timed(cmd, work, limit)
    # Fast Downward's lama writes plan.1, plan.2, ... (each cheaper); planner writes `plan`.
    files = sorted(glob.glob(os.path.join(work, "plan*")),
                   key=lambda f: int(f.rsplit(".", 1)[1]) if "." in os.path.basename(f) else 0)
    best = None
    for f in files:
        valid, cost = validate(args.planner, domain, problem, f)
        if not valid:
            return {"time": seconds, "cost": None, "invalid": True}
        best = cost if best is None else min(best, cost)
    return {"time": seconds, "cost": best, "invalid": False}


def anytime_main(args):
    work = tempfile.mkdtemp(prefix="bench-anytime-")
    results = []
    for domain_dir in sorted(glob.glob(os.path.join(args.instances, "*"))):
        dname = os.path.basename(domain_dir)
        domain = os.path.join(domain_dir, "domain.pddl")
        for problem in sorted(glob.glob(os.path.join(domain_dir, "p*.pddl"))):
            row = {"domain": dname, "problem": os.path.basename(problem)}
            for name in ["planner", "lama"]:
                row[name] = run_anytime(name, args, domain, problem, work)
                print(f"{dname} {row['problem']} {name}: {row[name]}", file=sys.stderr,
                      flush=True)
            results.append(row)
    shutil.rmtree(work, ignore_errors=True)
    with open(args.results, "w") as f:
        json.dump(results, f, indent=1)
    print(f"\nAnytime: `planner plan --anytime` and Fast Downward `--alias lama`, {args.time_limit:g} s "
          "each; the cheapest valid plan each wrote by then.\n")
    print("| domain | n | solved planner / lama | invalid | mean cost planner/lama |")
    print("|---|---|---|---|---|")
    for d in sorted({r["domain"] for r in results}) + ["all"]:
        rows = [r for r in results if d == "all" or r["domain"] == d]
        ratios = [r["planner"]["cost"] / r["lama"]["cost"] for r in rows
                  if r["planner"]["cost"] and r["lama"]["cost"]]
        solved = {k: sum(1 for r in rows if r[k]["cost"] is not None) for k in ["planner", "lama"]}
        invalid = sum(1 for r in rows for k in ["planner", "lama"] if r[k]["invalid"])
        mean = statistics.mean(ratios) if ratios else float("nan")
        print(f"| {d} | {len(rows)} | {solved['planner']} / {solved['lama']} | {invalid} | "
              f"{mean:.3f} |")
    print("\n| domain | problem | cost planner | cost lama |\n|---|---|---|---|")
    for r in results:
        print(f"| {r['domain']} | {r['problem']} | {r['planner']['cost']} | {r['lama']['cost']} |")


def adl_domain_file(domain_dir, problem):
    """The domain of an IPC problem as Fast Downward's driver finds it: domain.pddl beside it,
    else pNN-domain.pddl (psr-small's p01-s2-n1-l2-f50.pddl has p01-domain.pddl) or
    domain-pNN.pddl (flashfill)."""
    stem = os.path.splitext(os.path.basename(problem))[0]
    prefix = stem.split("-")[0]
    for name in ("domain.pddl", f"{stem}-domain.pddl", f"{prefix}-domain.pddl",
                 f"domain-{stem}.pddl", f"domain_{stem}.pddl"):
        path = os.path.join(domain_dir, name)
        if os.path.exists(path):
            return path
    return None


def run_adl(name, args, domain, problem, work):
    """(wall seconds, solved, valid, cost, peak RSS MiB, refused) of one planner on one
    problem, under GNU time for the peak resident set size (the largest of the process tree's
    waited-for processes, so Fast Downward's translator and search both count)."""
    plan = os.path.join(work, "plan.txt")
    for old in glob.glob(plan + "*"):
        os.remove(old)
    limit = args.time_limit
    if name == "planner":
        cmd = [args.planner, "plan", "--domain", domain, problem, "-o", plan,
               "--timeout", str(limit)]
    else:
        fd = fast_downward(args.venv)
        cmd = [os.path.join(args.venv, "bin", "python"), fd, "--overall-time-limit",
               f"{limit:g}s", "--plan-file", plan, "--alias", "lama-first", domain, problem]
    seconds, code, out = timed(["/usr/bin/time", "-f", "maxrss_kb=%M"] + cmd, work, limit)
    rss = re.findall(r"maxrss_kb=(\d+)", out or "")
    mib = int(rss[-1]) / 1024 if rss else None
    # Exit 34: planner refused the task as unsupported (what this benchmark must never see).
    refused = name == "planner" and code == 34
    solved = code == 0 and os.path.exists(plan) and seconds <= limit
    if not solved:
        return seconds, False, False, None, mib, refused
    valid, cost = validate(args.planner, domain, problem, plan)
    return seconds, True, valid, cost, mib, refused


def adl_main(args):
    """planner against lama-first on IPC ADL domains: the instances directory holds one
    directory per domain (as in aibasel/downward-benchmarks); `--problems N` takes the first N
    problems of each in name order."""
    results = []
    work = tempfile.mkdtemp(prefix="bench-adl-")
    for domain_dir in sorted(glob.glob(os.path.join(args.instances, "*"))):
        dname = os.path.basename(domain_dir)
        problems = [p for p in sorted(glob.glob(os.path.join(domain_dir, "*.pddl")))
                    if "domain" not in os.path.basename(p)][:args.problems]
        for problem in problems:
            domain = adl_domain_file(domain_dir, problem)
            if domain is None:
                continue
            row = {"domain": dname, "problem": os.path.basename(problem)}
            for name in ("planner", "lama-first"):
                seconds, solved, valid, cost, mib, refused = run_adl(name, args, domain,
                                                                     problem, work)
                row[name] = {"time": seconds, "solved": solved, "valid": valid, "cost": cost,
                             "mib": mib, "refused": refused}
                print(f"{dname} {row['problem']} {name}: "
                      f"{'solved' if solved else 'unsolved'} {'valid' if valid else ''} "
                      f"cost={cost} {seconds:.3f}s {mib and round(mib)} MiB"
                      f"{' REFUSED' if refused else ''}", file=sys.stderr, flush=True)
            results.append(row)
    shutil.rmtree(work, ignore_errors=True)
    with open(args.results, "w") as f:
        json.dump(results, f, indent=1)
    print(f"\nTime limit {args.time_limit:g} s per run; wall time includes process start, "
          "parsing and (for Fast Downward) the Python translator; memory is the peak resident "
          "set size GNU time reports.\n")
    print("| domain | n | coverage planner / lama-first | refused (exit 34) | invalid plans | "
          "median s planner | median s lama-first | median time ratio planner/lama | "
          "median cost ratio planner/lama | median MiB planner | median MiB lama-first |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for d in sorted({r["domain"] for r in results}):
        rows = [r for r in results if r["domain"] == d]
        cov = {k: sum(r[k]["solved"] for r in rows) for k in ("planner", "lama-first")}
        refused = sum(r["planner"]["refused"] for r in rows)
        invalid = sum(r[k]["solved"] and not r[k]["valid"] for r in rows
                      for k in ("planner", "lama-first"))
        both = [r for r in rows if r["planner"]["solved"] and r["lama-first"]["solved"]]
        ratio = [r["planner"]["time"] / r["lama-first"]["time"] for r in both]
        cost = [r["planner"]["cost"] / r["lama-first"]["cost"] for r in both
                if r["lama-first"]["cost"]]
        mib = {k: [r[k]["mib"] for r in rows if r[k]["mib"]] for k in ("planner", "lama-first")}
        print(f"| {d} | {len(rows)} | {cov['planner']} / {cov['lama-first']} | {refused} | "
              f"{invalid} | {median([r['planner']['time'] for r in both]):.3f} | "
              f"{median([r['lama-first']['time'] for r in both]):.3f} | {median(ratio):.3f} | "
              f"{median(cost):.3f} | {median(mib['planner']):.0f} | "
              f"{median(mib['lama-first']):.0f} |")


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--planner", required=True)
    ap.add_argument("--venv", required=True)
    ap.add_argument("--instances", required=True)
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--results", required=True)
    ap.add_argument("--optimal", nargs="*", metavar="PROBLEM",
                    help="compare A* with LM-cut on these problems (domain.pddl beside each)")
    ap.add_argument("--anytime", action="store_true",
                    help="compare --anytime with Fast Downward's lama alias on the instances")
    ap.add_argument("--adl", action="store_true",
                    help="compare with lama-first on IPC ADL domain directories (with memory)")
    ap.add_argument("--problems", type=int, default=5,
                    help="with --adl: the first N problems of each domain")
    args = ap.parse_args()
    if args.adl:
        adl_main(args)
        return
    if args.anytime:
        anytime_main(args)
        return
    if args.optimal:
        optimal_main(args)
        return

    results = []
    work = tempfile.mkdtemp(prefix="bench-planners-")
    for domain_dir in sorted(glob.glob(os.path.join(args.instances, "*"))):
        dname = os.path.basename(domain_dir)
        domain = os.path.join(domain_dir, "domain.pddl")
        for problem in sorted(glob.glob(os.path.join(domain_dir, "p*.pddl"))):
            row = {"domain": dname, "problem": os.path.basename(problem)}
            planners = ["planner", "lama-first"]
            if dname in PYPERPLAN_DOMAINS:
                planners.append("pyperplan")
            for name in planners:
                seconds, solved, valid, cost = run_one(name, args, domain, problem, work)
                row[name] = {"time": seconds, "solved": solved, "valid": valid, "cost": cost}
                print(f"{dname} {row['problem']} {name}: "
                      f"{'solved' if solved else 'unsolved'} {'valid' if valid else ''} "
                      f"cost={cost} {seconds:.3f}s", file=sys.stderr, flush=True)
            results.append(row)
    shutil.rmtree(work, ignore_errors=True)
    with open(args.results, "w") as f:
        json.dump(results, f, indent=1)

    print(f"\nTime limit {args.time_limit:g} s per run; wall time includes process start, "
          "parsing and (for Fast Downward) the Python translator.\n")
    print("| domain | n | coverage planner / lama-first / pyperplan | invalid plans | "
          "median s planner | median s lama-first | median s pyperplan | "
          "median ratio lama/planner | median ratio lama/planner where lama-first > 1 s (n) | "
          "median ratio pyperplan/planner | mean cost planner/lama |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    domains = sorted({r["domain"] for r in results})
    all_rows = {"lama": [], "pyp": [], "cost": []}
    cov_total = {"planner": 0, "lama-first": 0, "pyperplan": 0}
    n_total = 0
    for d in domains + ["all"]:
        rows = [r for r in results if d == "all" or r["domain"] == d]
        n = len(rows)
        cov = {k: sum(1 for r in rows if k in r and r[k]["solved"]) for k in cov_total}
        has_pyp = any("pyperplan" in r for r in rows)
        invalid = sum(1 for r in rows for k in cov_total
                      if k in r and r[k]["solved"] and not r[k]["valid"])
        both_lama = [r for r in rows if r["planner"]["solved"] and r["lama-first"]["solved"]]
        both_pyp = [r for r in rows if "pyperplan" in r and r["planner"]["solved"]
                    and r["pyperplan"]["solved"]]
        lama_ratio = [r["lama-first"]["time"] / r["planner"]["time"] for r in both_lama]
        # Above 1 s, lama-first's Python start-up no longer dominates the ratio.
        slow_ratio = [r["lama-first"]["time"] / r["planner"]["time"] for r in both_lama
                      if r["lama-first"]["time"] > 1.0]
        pyp_ratio = [r["pyperplan"]["time"] / r["planner"]["time"] for r in both_pyp]
        cost_ratio = [r["planner"]["cost"] / r["lama-first"]["cost"] for r in both_lama
                      if r["lama-first"]["cost"]]
        pyp_cov = f"{cov['pyperplan']}" if has_pyp else "n/a"
        print(f"| {d} | {n} | {cov['planner']} / {cov['lama-first']} / {pyp_cov} | {invalid} | "
              f"{median([r['planner']['time'] for r in both_lama]):.3f} | "
              f"{median([r['lama-first']['time'] for r in both_lama]):.3f} | "
              f"{median([r['pyperplan']['time'] for r in both_pyp]):.3f} | "
              f"{median(lama_ratio):.1f}x | {median(slow_ratio):.1f}x ({len(slow_ratio)}) | "
              f"{median(pyp_ratio):.1f}x | "
              f"{(statistics.mean(cost_ratio) if cost_ratio else float('nan')):.3f} |")
    print("\nPer instance (seconds; cost):\n")
    print("| domain | problem | planner | lama-first | pyperplan |")
    print("|---|---|---|---|---|")
    for r in results:
        def cell(k):
            if k not in r:
                return "n/a"
            x = r[k]
            if not x["solved"]:
                return f"- ({x['time']:.2f})"
            return f"{x['time']:.3f}; {x['cost']}" + ("" if x["valid"] else " INVALID")
        print(f"| {r['domain']} | {r['problem']} | {cell('planner')} | {cell('lama-first')} | "
              f"{cell('pyperplan')} |")


if __name__ == "__main__":
    main()
