#!/usr/bin/env python3
"""Broad test sets for the fat-grafting region (issue 10, item 6): seeded cases on the phantom and,
where ../shared is present, on the shared head scan; each run through the real planner-cli and
measured independently of the module's code (see measure.py); a table, a summary and CSV.

  python3 tests/broad/broad_sets.py [--set random|sites|open|all] [--head phantom|shared|both]
      [--seed N] [--quick] [--cli PATH] [--work DIR] [--jobs N] [--timeout S] [--check LEVEL]
      [--csv-dir DIR | --no-csv]

--quick runs a handful of cases (the CTest subset); --check base|issue10 (checks.py) makes the exit
code non-zero when a rule fails."""
import argparse
import json
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cases as cases_mod  # noqa: E402
import checks  # noqa: E402
import heads as heads_mod  # noqa: E402
import table  # noqa: E402
from markups import read_points_mm  # noqa: E402
from measure import Outline, measure  # noqa: E402
from run_cli import is_internal, outcome, run_case  # noqa: E402
from surface import load_mm  # noqa: E402

# The quick subset: cheap, and between them they touch every rule (a cheek, a small site, loops
# over the eye and the lips, an open face with eye holes).
QUICK = ("phantom-cheek-L", "phantom-tear_trough-L", "phantom-random-00-eye_L", "phantom-random-05-mouth",
         "phantom-face-eyes-cheek-L", "shared-cheek-L", "shared-face-eyes-cheek-L", "shared-face-eyes-cheek-R")


def parse():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--set", default="all", choices=["random", "sites", "open", "all"])
    p.add_argument("--head", default="both", choices=["phantom", "shared", "both"])
    p.add_argument("--seed", type=int, default=10)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--cli", default=os.path.join(heads_mod.REPO, "build", "bin", "planner-cli"))
    p.add_argument("--work", default=os.path.join(heads_mod.REPO, "build", "broad"))
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--timeout", type=float, default=60.0, help="per case, s; beyond it the case is a hang")
    p.add_argument("--check", default="none", choices=checks.LEVELS)
    p.add_argument("--csv-dir", default=os.path.join(heads_mod.REPO, "docs", "benchmarks"))
    p.add_argument("--no-csv", action="store_true")
    p.add_argument("--only", default="", help="comma-separated case ids (substring match)")
    p.add_argument("--remeasure", action="store_true", help="measure the exports of the last run in --work "
                                                              "again (rows.jsonl, cases.json) without running the CLI")
    p.add_argument("--from-rows", default="", help="print the table, CSV and checks of a saved rows.jsonl "
                                                   "(a run's WORK/rows.jsonl) instead of running")
    return p.parse_args()


class Inputs:
    """Input meshes (mm) and outlines, loaded once per model / case."""

    def __init__(self):
        self.meshes = {}

    def mesh(self, case):
        key = case["model"]
        if key not in self.meshes:
            self.meshes[key] = load_mm(case["model"], case["mm_per_unit"])
        return self.meshes[key]


def closed_difference(case, inputs, closed_case):
    """Max distance (mm) between the open result and the closed head's result, over the open
    model's original vertices (matched to the closed model's by position)."""
    import trimesh
    oi, ci = inputs.mesh(case), inputs.mesh(closed_case)
    d, j = cKDTree(ci.vertices).query(oi.vertices)
    ok = d < 1e-6
    s = case["mm_per_unit"]
    mo = trimesh.load(os.path.join(case["out"], "result.ply"), process=False)
    mc = trimesh.load(os.path.join(closed_case["out"], "result.ply"), process=False)
    ro, rc = np.asarray(mo.vertices) * s, np.asarray(mc.vertices) * s
    n = len(oi.vertices)
    # only vertices of the surface in both results (a remeshed band may take a scan vertex out
    # of the triangles: it then stays where it was, and is no part of the result's surface)
    used_o = np.zeros(len(ro), bool)
    used_o[np.asarray(mo.faces).ravel()] = True
    used_c = np.zeros(len(rc), bool)
    used_c[np.asarray(mc.faces).ravel()] = True
    ok &= used_o[:n] & used_c[j]
    return float(np.linalg.norm(ro[:n][ok] - rc[j[ok]], axis=1).max())


def evaluate(case, run, inputs, closed_by_kind):
    row = {k: case.get(k) for k in ("id", "set", "head", "kind", "volume_cm3", "markers_n", "variant")}
    o, msg = outcome(run)
    rep = run["report"] or {}
    if o == "hang":
        msg = f"no answer in {run['wall_s']:.0f} s"
    row.update(outcome=o, message=msg, cause=table.cause_of(msg) if o != "success" else "",
               status=rep.get("status", ""), wall_s=run["wall_s"], iterations=rep.get("iterations"),
               reported_cm3=rep.get("injected_cm3"))
    if o == "success":
        try:
            mesh = inputs.mesh(case)
            outline = Outline(mesh, read_points_mm(case["markers"]))
            row.update(measure(case, mesh, outline, run["out"]))
            case["out"] = run["out"]
            closed = closed_by_kind.get((case["head"], case["kind"]))
            if case.get("variant") not in (None, "closed") and closed is not None:
                row["closed_diff_mm"] = closed_difference(case, inputs, closed)
        except Exception as e:  # a result the measurements cannot read is itself a finding
            row.update(outcome="crash", message=f"unmeasurable result: {e}", cause="unmeasurable result")
    return row


def main():
    a = parse()
    if a.remeasure:
        return remeasure(a)
    if a.from_rows:
        rows = upgrade([json.loads(line) for line in open(a.from_rows) if line.strip()])
        return report(a, rows)
    sets = ["random", "sites", "open"] if a.set == "all" else [a.set]
    if a.quick:
        sets = ["random", "sites", "open"] if a.set == "all" else sets
    if "open" in sets and "sites" not in sets:
        sets = sets + ["sites"]   # the open cases are compared with the closed head's
    hs = heads_mod.heads(a.head)
    if not os.path.exists(a.cli):
        sys.exit(f"no planner-cli at {a.cli} (build it, or pass --cli)")
    t0 = time.monotonic()
    all_cases = cases_mod.generate(hs, sets, a.work, a.seed)
    want = set(a.set for _ in [0]) if a.set != "all" else {"random", "sites", "open"}
    if a.set == "open":
        want = {"open", "sites"}
    todo = [c for c in all_cases if c["set"] in want]
    if a.quick:
        todo = [c for c in todo if c["id"] in QUICK]
    if a.only:
        keys = a.only.split(",")
        todo = [c for c in todo if any(k in c["id"] for k in keys)]
    print(f"{len(todo)} cases ({', '.join(sorted(want))}; heads {', '.join(h.name for h in hs)}; seed {a.seed}), "
          f"generated in {time.monotonic() - t0:.0f} s into {a.work}", flush=True)
    with open(os.path.join(a.work, "cases.json"), "w") as f:
        json.dump(todo, f, indent=1)

    inputs = Inputs()
    closed_by_kind = {}
    rows = []
    stream = open(os.path.join(a.work, "rows.jsonl"), "w")   # as they come: a stopped run keeps its rows

    def one(case):
        return case, run_case(a.cli, case, os.path.join(a.work, "out", case["id"]), a.timeout)

    # closed site cases first: the open ones are compared with them
    todo.sort(key=lambda c: {"sites": 0, "random": 1, "open": 2}[c["set"]])
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for case, run in pool.map(one, todo):
            row = evaluate(case, run, inputs, closed_by_kind)
            if case["set"] == "sites" and row["outcome"] == "success":
                closed_by_kind[(case["head"], case["kind"])] = case
            rows.append(row)
            stream.write(json.dumps(row, default=float) + "\n")
            stream.flush()
            print(f"  {row['id']:<44} {row['outcome']:<8} {row.get('status', ''):<11} "
                  f"err {row.get('vol_err_pct', float('nan')):+9.3f} %  leak {row.get('leak_vertices', '-')!s:>5}  "
                  f"{row['wall_s']:5.1f} s  {row.get('message', '')[:80]}", flush=True)
    return report(a, rows)


def upgrade(rows):
    """Rows saved by an older outcome classification, classified as today."""
    for r in rows:
        if r["outcome"] == "refused" and is_internal(r.get("message", "")):
            r.update(outcome="crash", message="internal error: " + r["message"])
            r["cause"] = table.cause_of(r["message"])
        if r["outcome"] == "hang" and not r.get("message"):
            r.update(message=f"no answer in {r['wall_s']:.0f} s", cause="no answer in # s")
    return rows


def remeasure(a):
    """The measurements of a finished run again, from its exports (after a change to measure.py)."""
    cases = {c["id"]: c for c in json.load(open(os.path.join(a.work, "cases.json")))}
    old = upgrade([json.loads(line) for line in open(os.path.join(a.work, "rows.jsonl")) if line.strip()])
    inputs, closed_by_kind, rows = Inputs(), {}, []
    for r in sorted(old, key=lambda r: {"sites": 0, "random": 1, "open": 2}[r["set"]]):
        case = cases[r["id"]]
        out = os.path.join(a.work, "out", case["id"])
        run = {"hung": r["outcome"] == "hang", "rc": 0 if r["outcome"] == "success" else 1,
               "stderr": r.get("message", ""), "wall_s": r["wall_s"], "out": out,
               "report": json.load(open(os.path.join(out, "report.json"))) if r["outcome"] == "success" else None}
        row = evaluate(case, run, inputs, closed_by_kind) if r["outcome"] == "success" else r
        if case["set"] == "sites" and row["outcome"] == "success":
            closed_by_kind[(case["head"], case["kind"])] = case
        rows.append(row)
    with open(os.path.join(a.work, "rows.jsonl"), "w") as f:
        for row in rows:
            f.write(json.dumps(row, default=float) + "\n")
    return report(a, rows)


def report(a, rows):
    print()
    table.print_table(rows, sys.stdout)
    summ = table.summary(rows)
    table.print_summary(summ, sys.stdout)
    if not a.no_csv and not a.quick:
        os.makedirs(a.csv_dir, exist_ok=True)
        for s in sorted({r["set"] for r in rows}):
            path = os.path.join(a.csv_dir, f"broad-{s}.csv")
            table.write_csv([r for r in rows if r["set"] == s], path)
            print(f"wrote {path}")
    fails = checks.failures(rows, a.check)
    if a.check != "none":
        print(f"\ncheck {a.check}: {len(fails)} failure(s)")
        for f in fails:
            print("  FAIL " + f)
    n_ok = sum(r["outcome"] == "success" for r in rows)
    print(f"broad sets: {n_ok} of {len(rows)} cases succeeded, {len(fails)} check failure(s) at level {a.check}")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
