#!/usr/bin/env python3
"""Run time against error, per solver and preset, on the fat-grafting module as a surgeon runs it
(planner-cli, 10 cm³ into the left cheek; the phantom, and the shared head where ../shared is).

  python3 tests/benchmarks/solver_presets/run_solver_presets.py [--cli build/bin/planner-cli]
      [--work DIR] [--volume-cm3 10] [--head phantom|shared|both]

Error = distance (mm) from each result's moved skin to the surface of the reference: `equilibrium`
with the `clinical` preset at tolerance 1e-10 (max and mean over the result's vertices that moved,
closest point on the reference, trimesh). A row of another model (xpbd: column load, no deep
layer; the thesis preset: membrane, polygon outline, no band) shows model and solver error
together; `vs own model` is its distance to the equilibrium solve of the same parameters.
Time = the solver's own seconds (report.json), one run each, on whatever the machine is doing."""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
import trimesh

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "models", "lee-perry-smith-head.ply"))

HEADS = {
    "phantom": dict(model=os.path.join(ROOT, "resources/models/phantom-head.ply"), units="mm", scale="1",
                    markers=os.path.join(ROOT, "resources/models/phantom-left-cheek.mrk.json"), mm=1.0),
    "shared": dict(model=SHARED, units="dm", scale="0.5",
                   markers=os.path.join(ROOT, "tests/fixtures/head-left-cheek.mrk.json"), mm=50.0),
}

# (label, flags); the same-model reference of a row is the equilibrium run with its model flags.
XPBD_MODEL = ["--hydrostatic-load", "column", "--deep-layer", "off"]
ROWS = [
    ("equilibrium clinical tol 1e-4", ["--solver", "equilibrium", "--tolerance", "1e-4"], []),
    ("equilibrium clinical tol 1e-6", ["--solver", "equilibrium", "--tolerance", "1e-6"], []),
    ("equilibrium clinical tol 1e-8 (default)", ["--solver", "equilibrium"], []),
    ("xpbd clinical (bending; column load, no deep layer) tol 1e-3",
     ["--solver", "xpbd", "--tolerance", "1e-3"] + XPBD_MODEL, XPBD_MODEL),
    ("xpbd clinical tol 1e-4", ["--solver", "xpbd", "--tolerance", "1e-4"] + XPBD_MODEL, XPBD_MODEL),
    ("equilibrium thesis preset", ["--preset", "thesis", "--solver", "equilibrium"], ["--preset", "thesis"]),
    ("pbd-thesis thesis preset", ["--preset", "thesis", "--solver", "pbd-thesis"], ["--preset", "thesis"]),
]


def run(cli, head, flags, out, volume):
    h = HEADS[head]
    cmd = [cli, "run", "fat-grafting", "--model", h["model"], "--units", h["units"], "--scale", h["scale"],
           "--markers", h["markers"], "--volume-cm3", str(volume), "--out", out, "--force"] + flags
    p = subprocess.run(cmd, capture_output=True, text=True)
    rep = os.path.join(out, "report.json")
    if not os.path.exists(rep):
        return None, p.returncode, p.stderr.strip().splitlines()[-1:] or [""]
    return json.load(open(rep)), p.returncode, ""


def moved_distance(out, ref, mm, inp):
    """max / mean mm from the moved vertices of out/result.ply to ref/result.ply's surface; inp is
    the input model (the result's first vertices are its vertices)."""
    a = trimesh.load(os.path.join(out, "result.ply"), process=False)
    r = trimesh.load(os.path.join(ref, "result.ply"), process=False)
    n = len(inp.vertices)
    V = np.asarray(a.vertices) * mm
    used = np.zeros(len(V), bool)
    used[np.asarray(a.faces).ravel()] = True
    moved = used.copy()
    moved[:n] &= np.linalg.norm(V[:n] - np.asarray(inp.vertices) * mm, axis=1) > 1e-6
    # appended vertices: those off the input surface (the region's and band's new vertices that moved)
    if len(V) > n:
        d_in = trimesh.proximity.closest_point(inp, V[n:] / mm)[1] * mm
        moved[n:] &= d_in > 1e-6
    if not moved.any():
        return 0.0, 0.0
    d = trimesh.proximity.closest_point(r, V[moved] / mm)[1] * mm
    return float(d.max()), float(d.mean())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "bin", "planner-cli"))
    ap.add_argument("--work", default="/tmp/solver-presets")
    ap.add_argument("--volume-cm3", type=float, default=10.0)
    ap.add_argument("--head", choices=["phantom", "shared", "both"], default="both")
    a = ap.parse_args()
    heads = ["phantom", "shared"] if a.head == "both" else [a.head]
    heads = [h for h in heads if os.path.exists(HEADS[h]["model"])]
    print("| head | solver, preset | status | Newton steps / iterations | s | max mm | mean mm | vs own model max / mean mm |")
    print("|---|---|---|---|---|---|---|---|")
    for head in heads:
        base = os.path.join(a.work, head)
        os.makedirs(base, exist_ok=True)
        h = HEADS[head]
        inp = trimesh.load(h["model"], process=False, force="mesh")
        refs = {}

        def reference(model_flags):
            key = " ".join(model_flags)
            if key not in refs:
                out = os.path.join(base, "ref-" + (key.replace(" ", "_").replace("-", "") or "clinical"))
                rep, rc, err = run(a.cli, head, ["--solver", "equilibrium", "--tolerance", "1e-10"] + model_flags,
                                   out, a.volume_cm3)
                if rep is None or rc != 0:
                    sys.exit(f"{head}: the reference run failed ({rc}): {err}")
                refs[key] = out
            return refs[key]

        clinical = reference([])
        for k, (label, flags, model) in enumerate(ROWS):
            out = os.path.join(base, f"row{k}")
            rep, rc, err = run(a.cli, head, flags, out, a.volume_cm3)
            if rep is None:
                print(f"| {head} | {label} | no result (exit {rc}: {err[0][:60]}) | | | | | |")
                continue
            mx, mean = moved_distance(out, clinical, h["mm"], inp)
            own = reference(model)
            omx, omean = moved_distance(out, own, h["mm"], inp) if own != clinical else (mx, mean)
            print(f"| {head} | {label} | {rep['status']} | {rep['iterations']} | {rep['seconds']:.3f} | "
                  f"{mx:.3f} | {mean:.3f} | {omx:.3f} / {omean:.3f} |", flush=True)


if __name__ == "__main__":
    main()
