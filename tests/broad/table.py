"""The broad sets' table: one row per case, a summary per set, and the CSV (case ids and numbers
only: no geometry of the shared head)."""
import csv
import re
from collections import Counter

import numpy as np

COLUMNS = [  # (key, header, format)
    ("id", "case", "{}"), ("outcome", "outcome", "{}"), ("status", "status", "{}"),
    ("volume_cm3", "V_req", "{:.2f}"), ("injected_cm3", "V_meas", "{:.3f}"), ("vol_err_pct", "err%", "{:+.3f}"),
    ("area_module_cm2", "A_mod", "{:.1f}"), ("area_indep_cm2", "A_ind", "{:.1f}"),
    ("leak_vertices", "leakV", "{}"), ("leak_area_cm2", "leakA", "{:.1f}"), ("max_disp_outside_mm", "outMax", "{:.2f}"),
    ("min_angle_before_deg", "angB", "{:.2f}"), ("min_angle_after_deg", "angA", "{:.2f}"),
    ("bnd_to_curve_max_mm", "bnd", "{:.2f}"), ("curve_to_markers_mm", "crvMk", "{:.2f}"),
    ("curve_off_surface_mm", "crvOff", "{:.3f}"), ("curve_turn_max_deg", "crvTurn", "{:.0f}"),
    ("curve_vs_spline_mm", "vsSpl", "{:.1f}"), ("rim_slope_median_deg", "rim°", "{:.1f}"),
    ("max_inward_mm", "inward", "{:.2f}"), ("disp_over_cap", "d/cap", "{:.2f}"),
    ("area_method", "A_how", "{}"), ("closed_diff_mm", "vsClosed", "{:.3f}"),
    ("wall_s", "wall", "{:.1f}"), ("iterations", "iters", "{}"), ("cause", "cause", "{}"),
]


def cause_of(message: str) -> str:
    """A refusal's cause without its numbers (so that equal causes group, and no coordinates leak
    into the CSV)."""
    text = re.sub(r"-?\d+(\.\d+)?(e-?\d+)?", "#", message or "")
    text = re.sub(r"/\S+", "FILE", text)
    return text[:90]


def _fmt(row, key, fmt):
    v = row.get(key)
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return "-"
    try:
        return fmt.format(v)
    except (ValueError, TypeError):
        return str(v)


def print_table(rows, out):
    heads = [h for _, h, _ in COLUMNS]
    cells = [[_fmt(r, k, f) for k, _, f in COLUMNS] for r in rows]
    widths = [max(len(h), *(len(c[i]) for c in cells)) if cells else len(h) for i, h in enumerate(heads)]
    widths[-1] = len(heads[-1])
    line = lambda cs: "  ".join(c.ljust(w) for c, w in zip(cs, widths))  # noqa: E731
    print(line(heads), file=out)
    for c in cells:
        print(line(c), file=out)


def summary(rows):
    """Per set and head ("sites/shared"), and per set over both heads ("sites/all"): counts and
    the worst numbers."""
    out = {}
    groups = []
    for s in sorted({r["set"] for r in rows}):
        hs = sorted({r["head"] for r in rows if r["set"] == s})
        groups += [(f"{s}/{h}", [r for r in rows if r["set"] == s and r["head"] == h]) for h in hs]
        if len(hs) > 1:
            groups.append((f"{s}/all", [r for r in rows if r["set"] == s]))
    for s, rs in groups:
        ok = [r for r in rs if r["outcome"] == "success"]
        val = lambda k: np.array([r[k] for r in ok if r.get(k) is not None and np.isfinite(r[k])])  # noqa: E731
        err = val("vol_err_pct")
        wall = np.array([r["wall_s"] for r in rs])
        out[s] = {
            "cases": len(rs), "success": len(ok),
            "success_rate_pct": 100.0 * len(ok) / len(rs) if rs else 0.0,
            "refused": sum(r["outcome"] == "refused" for r in rs),
            "crash": sum(r["outcome"] == "crash" for r in rs),
            "hang": sum(r["outcome"] == "hang" for r in rs),
            "leak": sum(1 for r in ok if (r.get("leak_vertices") or 0) > 0),
            "vol_off_0.1pct": int((np.abs(err) > 0.1).sum()),
            "worst_vol_err_pct": float(err[np.argmax(np.abs(err))]) if len(err) else None,
            "min_angle_before_deg": float(val("min_angle_before_deg").min()) if len(val("min_angle_before_deg")) else None,
            "min_angle_after_deg": float(val("min_angle_after_deg").min()) if len(val("min_angle_after_deg")) else None,
            "median_bnd_to_curve_mm": float(np.median(val("bnd_to_curve_max_mm"))) if len(val("bnd_to_curve_max_mm")) else None,
            "median_rim_slope_deg": float(np.median(val("rim_slope_median_deg"))) if len(val("rim_slope_median_deg")) else None,
            "max_closed_diff_mm": float(val("closed_diff_mm").max()) if len(val("closed_diff_mm")) else None,
            "median_wall_s": float(np.median(wall)), "max_wall_s": float(wall.max()),
            "refusals_by_cause": dict(Counter(r["cause"] for r in rs if r["outcome"] != "success").most_common()),
        }
    return out


def print_summary(summ, out):
    for s, d in summ.items():
        print(f"\n== set {s}: {d['success']}/{d['cases']} succeeded ({d['success_rate_pct']:.0f} %), "
              f"{d['refused']} refused, {d['crash']} crashed, {d['hang']} hung, {d['leak']} leaked, "
              f"{d['vol_off_0.1pct']} successes with the volume > 0.1 % off", file=out)
        f = lambda v, fmt: "-" if v is None else fmt.format(v)  # noqa: E731
        print(f"   worst volume error {f(d['worst_vol_err_pct'], '{:+.2f}')} %, min angle before "
              f"{f(d['min_angle_before_deg'], '{:.2f}')}° / after {f(d['min_angle_after_deg'], '{:.2f}')}°, "
              f"median boundary-to-spline {f(d['median_bnd_to_curve_mm'], '{:.2f}')} mm, median rim slope "
              f"{f(d['median_rim_slope_deg'], '{:.1f}')}°, open vs closed max {f(d['max_closed_diff_mm'], '{:.3f}')} mm, "
              f"time median {d['median_wall_s']:.1f} s / max {d['max_wall_s']:.1f} s", file=out)
        for cause, n in d["refusals_by_cause"].items():
            print(f"   {n:3d} x {cause}", file=out)


def write_csv(rows, path):
    keys = [k for k, _, _ in COLUMNS] + ["set", "head", "kind", "markers_n"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for r in rows:
            w.writerow(["" if r.get(k) is None else (f"{r[k]:.6g}" if isinstance(r.get(k), float) else r[k])
                        for k in keys])
