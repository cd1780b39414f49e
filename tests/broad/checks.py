"""The pass/fail rules of the broad sets, as levels a run can be held to (--check LEVEL).

  base     must hold on main today: nothing crashes or hangs, every refusal names its cause, and a
           success on a CLOSED head injects the requested volume within 0.1 %.
  regions  base, and what the smooth outline, the hole and leak refusals and the closed-patch
           volumes brought: no leak, every success within 0.1 % on open heads too, >= 90 % of the
           random loops and all sites succeed (the CTest subset runs at this level).
  issue10  the whole 'done when' of issue 10, which still FAILS (it did on main before the regions work) (polygon outline, sliver rim,
           leaks, whole-model volumes on open scans); the lead switches it on as the fixes land:
           no leak; every success within 0.1 % also on open heads; >= 90 % of the random loops and
           all sites succeed; open results match the closed head's within 0.1 mm; min angle of the
           region + 2 mm ring >= 20° before and >= 10° after; the region boundary within 0.5 mm of
           the smooth curve the module declares (report: region.outline_curve_mm), which passes
           within 0.5 mm of every marker and within 0.1 mm of the surface. Leaks are measured
           against the module's declared outline loop (measure.py says why).
Each failure is one line naming the case and the rule."""
import numpy as np

LEVELS = ("none", "base", "regions", "issue10")


def _f(r, k):
    v = r.get(k)
    return v if v is not None and np.isfinite(v) else None


def failures(rows, level):
    if level == "none":
        return []
    out = []
    for r in rows:
        o = r["outcome"]
        if o in ("crash", "hang"):
            out.append(f"{r['id']}: {o} {r.get('message', '')}")
        if o == "refused" and not r.get("message"):
            out.append(f"{r['id']}: refused without a message")
        if o != "success":
            continue
        err = _f(r, "vol_err_pct")
        closed = r.get("variant", "closed") == "closed"
        if err is None:
            out.append(f"{r['id']}: success but the volume could not be measured")
        elif abs(err) > 0.1 and (closed or level != "base"):
            out.append(f"{r['id']}: success with the volume {err:+.3f} % off the request")
        if level == "base":
            continue
        if (r.get("leak_vertices") or 0) > 0:
            out.append(f"{r['id']}: leak, {r['leak_vertices']} vertices moved > 3 mm outside the outline "
                       f"(max {r.get('max_disp_outside_mm', 0):.2f} mm)")
        if level != "issue10":
            continue
        a_b, a_a = _f(r, "min_angle_before_deg"), _f(r, "min_angle_after_deg")
        if a_b is not None and a_b < 20.0:
            out.append(f"{r['id']}: min angle before {a_b:.2f}° < 20°")
        if a_a is not None and a_a < 10.0:
            out.append(f"{r['id']}: min angle after {a_a:.2f}° < 10°")
        b = _f(r, "bnd_to_curve_max_mm")
        if b is not None and b > 0.5:
            out.append(f"{r['id']}: region boundary {b:.2f} mm from the smooth outline (> 0.5 mm)")
        k = _f(r, "curve_to_markers_mm")
        if k is not None and k > 0.5:
            out.append(f"{r['id']}: the outline passes {k:.2f} mm from a marker (> 0.5 mm)")
        o = _f(r, "curve_off_surface_mm")
        if o is not None and o > 0.1:
            out.append(f"{r['id']}: the outline runs {o:.2f} mm off the surface (> 0.1 mm)")
        c = _f(r, "closed_diff_mm")
        if c is not None and c > 0.1:
            out.append(f"{r['id']}: result differs from the closed head's by {c:.3f} mm (> 0.1 mm)")
    if level != "base":
        for s, need in (("random", 0.9), ("sites", 1.0)):
            rs = [r for r in rows if r["set"] == s]
            if rs:
                rate = sum(r["outcome"] == "success" for r in rs) / len(rs)
                if rate < need - 1e-9:
                    out.append(f"set {s}: {100 * rate:.0f} % succeeded (< {100 * need:.0f} %)")
    return out
