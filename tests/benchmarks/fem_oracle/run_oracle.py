#!/usr/bin/env python3
"""Accuracy oracle: the fast model (planner-cli) against a volumetric neo-Hookean reference, per site.

    python3 tests/benchmarks/fem_oracle/run_oracle.py [--quick] [--cli build/bin/planner-cli]
        [--csv docs/benchmarks/fem-oracle.csv] [--h 6] [--volume-cm3 10] [--fast-args "..."] [--skip-flat]

--quick runs only the oracle's own check (flat layer: refinement and volume), under a minute; it
exits non-zero when the check fails (CTest runs it). The full run adds the sites and the table.
"""
import argparse
import os
import shlex
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fast_model  # noqa: E402
import flat_case  # noqa: E402
import mesh_files  # noqa: E402
import reference_model  # noqa: E402
import sparse_solver  # noqa: E402
import surface_compare  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
SHARED_HEAD = os.path.join(ROOT, "..", "shared", "models", "lee-perry-smith-head.ply")

SITES = [  # name, model, units, scale, markers
    ("phantom-left-cheek", os.path.join(ROOT, "resources/models/phantom-head.ply"), "mm", 1.0,
     os.path.join(ROOT, "resources/models/phantom-left-cheek.mrk.json")),
    ("head-left-cheek", SHARED_HEAD, "dm", 0.5, os.path.join(ROOT, "tests/fixtures/head-left-cheek.mrk.json")),
]

# The flat check: refinement levels (lattice spacing mm, element layers through skin / fat), the
# pocket's radius, the margin around it and the volume. --quick: a smaller layer, two levels.
FLAT_FULL = dict(levels=[(5.0, 1, 2), (4.0, 1, 2), (3.0, 1, 3)], radius=15.0, margin=15.0, volume_cm3=2.0)
FLAT_QUICK = dict(levels=[(4.0, 1, 2), (3.0, 1, 2)], radius=10.0, margin=10.0, volume_cm3=1.0)
FLAT_TOLERANCE_MM = 0.1


def flat_check(levels, radius, margin, volume_cm3):
    """Returns (rows, ok). Passes when the pocket holds the volume to 1e-6 and the max height
    changes by less than FLAT_TOLERANCE_MM between the last two levels."""
    rows = []
    for h, ns, nf in levels:
        prm = reference_model.ReferenceParams(h=h, skin_layers=ns, fat_layers=nf, margin=margin)
        ref, height = flat_case.run_flat(h, volume_cm3, radius, prm=prm)
        rows.append((h, ns, nf, ref.info["nodes"], ref.info["tets"], height, ref.info["pocket_cm3"],
                     ref.info["pressure_kpa"], ref.info["newton"], ref.seconds))
    print(f"\nflat layer, circular pocket r = {radius:g} mm, margin {margin:g} mm, {volume_cm3} cm3 "
          f"(P2 tets, sparse backend {sparse_solver.backend()})")
    print(f"{'h mm':>5} {'layers':>7} {'nodes':>6} {'tets':>6} {'max height mm':>14} {'change mm':>10} "
          f"{'pocket cm3':>11} {'p kPa':>7} {'newton':>6} {'s':>6}")
    prev = None
    for r in rows:
        change = "" if prev is None else f"{r[5] - prev:+.3f}"
        print(f"{r[0]:5.1f} {r[1]:>3}+{r[2]:<3} {r[3]:6d} {r[4]:6d} {r[5]:14.3f} {change:>10} {r[6]:11.6f} "
              f"{r[7]:7.3f} {r[8]:6d} {r[9]:6.1f}")
        prev = r[5]
    volume_ok = all(abs(r[6] - volume_cm3) < 1e-6 * volume_cm3 for r in rows)
    converged = abs(rows[-1][5] - rows[-2][5]) < FLAT_TOLERANCE_MM
    return rows, volume_ok and converged


def solve_site(model, units, scale, markers, volume_cm3, prm):
    V, F = mesh_files.read_model_mm(model, units, scale)
    M = mesh_files.read_markers_mm(markers)
    return reference_model.solve_reference(V, F, M, volume_cm3 * 1000, prm)


def run_site(name, model, units, scale, markers, volume_cm3, ref, cli, fast_args, work):
    Vf, Ff, report, fast_s = fast_model.run_fast_model(cli, model, units, scale, markers, volume_cm3,
                                                       os.path.join(work, name), fast_args)
    row = {"site": name, "volume_cm3": volume_cm3, "fast_args": " ".join(fast_args)}
    row.update(surface_compare.compare(ref.patch, ref.skin_V, ref.skin_F, Vf, Ff))
    row.update({"fast_injected_cm3": report.get("injected_cm3", float("nan")), "ref_pocket_cm3": ref.info["pocket_cm3"],
                "ref_pressure_kpa": ref.info["pressure_kpa"], "ref_nodes": ref.info["nodes"],
                "ref_tets": ref.info["tets"], "ref_newton": ref.info["newton"], "ref_s": ref.seconds,
                "fast_s": fast_s, "fast_iterations": report.get("iterations", -1),
                "fast_status": report.get("status", report.get("message", ""))})
    return row


COLUMNS = ["site", "volume_cm3", "fast_args", "max_mm", "mean_mm", "ref_max_height_mm", "fast_max_height_mm",
           "ref_pocket_cm3", "fast_injected_cm3", "ref_lift_cm3", "fast_lift_cm3", "ref_rim_slope_deg",
           "fast_rim_slope_deg", "ref_rise_at_outline_mm", "ref_feather_mm", "ref_min_height_mm", "fast_min_height_mm", "ref_pressure_kpa", "ref_nodes",
           "ref_tets", "ref_newton", "ref_s", "fast_iterations", "fast_s", "fast_status"]


def print_table(rows):
    print(f"\n{'site':<20} {'fast args':<18} {'max mm':>7} {'mean mm':>7} {'h ref':>6} {'h fast':>6} "
          f"{'V ref':>6} {'V fast':>6} {'lift ref':>8} {'lift fast':>9} {'rim ref':>7} {'rim fast':>8} "
          f"{'ref s':>6} {'fast s':>6}")
    for r in rows:
        print(f"{r['site']:<20} {r['fast_args'] or 'defaults':<18} {r['max_mm']:7.2f} {r['mean_mm']:7.2f} "
              f"{r['ref_max_height_mm']:6.2f} {r['fast_max_height_mm']:6.2f} {r['ref_pocket_cm3']:6.2f} "
              f"{r['fast_injected_cm3']:6.2f} {r['ref_lift_cm3']:8.2f} {r['fast_lift_cm3']:9.2f} "
              f"{r['ref_rim_slope_deg']:6.1f}° {r['fast_rim_slope_deg']:7.1f}° {r['ref_s']:6.1f} {r['fast_s']:6.1f}")


def write_csv(path, rows):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as out:
        out.write(",".join(COLUMNS) + "\n")
        for r in rows:
            cells = []
            for c in COLUMNS:
                v = r.get(c, float("nan"))
                cells.append(f"{v:.4g}" if isinstance(v, (float, np.floating)) else f'"{v}"' if isinstance(v, str) else str(v))
            out.write(",".join(cells) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="only the flat check (two coarse levels), < 1 min")
    ap.add_argument("--cli", default=os.path.join(ROOT, "build/bin/planner-cli"))
    ap.add_argument("--csv", default=os.path.join(ROOT, "docs/benchmarks/fem-oracle.csv"))
    ap.add_argument("--volume-cm3", type=float, default=10.0)
    ap.add_argument("--h", type=float, default=6.0, help="reference lattice spacing at the sites (mm)")
    ap.add_argument("--thickness", type=float, default=10.0)
    ap.add_argument("--E-skin", type=float, default=150.0)
    ap.add_argument("--E-fat", type=float, default=2.0)
    ap.add_argument("--nu", type=float, default=0.45)
    ap.add_argument("--fast-args", action="append", default=None,
                    help='extra planner-cli flags for one fast-model variant, e.g. "--gravity off" (repeatable)')
    ap.add_argument("--skip-flat", action="store_true", help="sites only (no flat check)")
    ap.add_argument("--sites", default="", help="comma-separated subset of site names")
    a = ap.parse_args()
    sys.stdout.reconfigure(line_buffering=True)  # progress shows when run under CTest or a pipe
    t0 = time.perf_counter()
    ok = True
    if not a.skip_flat:
        _, ok = flat_check(**(FLAT_QUICK if a.quick else FLAT_FULL))
    if a.quick:
        print(f"\nflat check {'passed' if ok else 'FAILED'} in {time.perf_counter() - t0:.1f} s")
        return 0 if ok else 1
    prm = reference_model.ReferenceParams(h=a.h, thickness=a.thickness, E_skin=a.E_skin, E_fat=a.E_fat, nu=a.nu)
    variants = [shlex.split(v) for v in (a.fast_args or ["--gravity off", ""])]
    rows = []
    with tempfile.TemporaryDirectory(prefix="fem-oracle-") as work:
        for name, model, units, scale, markers in SITES:
            if a.sites and name not in a.sites.split(","):
                continue
            if not os.path.exists(model):
                print(f"{name}: {model} not present, skipped")
                continue
            try:
                ref = solve_site(model, units, scale, markers, a.volume_cm3, prm)
            except Exception as e:
                print(f"{name}: the reference failed: {e}")
                continue
            for extra in variants:
                try:
                    rows.append(run_site(name, model, units, scale, markers, a.volume_cm3, ref, a.cli, extra, work))
                except Exception as e:  # a failed site is reported, the others still run
                    print(f"{name} {' '.join(extra)}: failed: {e}")
                print_table(rows[-1:]) if rows else None
    print_table(rows)
    write_csv(a.csv, rows)
    print(f"\nwrote {a.csv}; flat check {'passed' if ok else 'FAILED'}; total {time.perf_counter() - t0:.0f} s")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
