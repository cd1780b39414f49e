#!/usr/bin/env python3
"""compare_reports.py REFERENCE.json CANDIDATE.json: the same fat-grafting report from two trees.

Two installs of the same binaries must give the same result, so every field is compared: numbers
to 9 significant digits (the runs are deterministic; the margin only keeps a last-bit difference in
a libm from failing), everything else exactly. Left out: what names the run, not its result
(input paths and their hashes, which differ when the inputs are copies elsewhere, and the run time).
"""
import json
import math
import sys

IGNORED_KEYS = {"path", "sha256", "seconds"}
# Fields a package check must see, so that an empty or truncated report cannot pass.
REQUIRED = ["status", "area_cm2", "injected_cm3", "volume_before_cm3", "volume_after_cm3",
            "target_volume_cm3", "requested_cm3"]


def differences(ref, new, where=""):
    if isinstance(ref, dict) and isinstance(new, dict):
        for key in sorted(set(ref) | set(new)):
            if key in IGNORED_KEYS:
                continue
            if key not in ref or key not in new:
                yield f"{where}/{key}: only in {'reference' if key in ref else 'candidate'}"
                continue
            yield from differences(ref[key], new[key], f"{where}/{key}")
    elif isinstance(ref, list) and isinstance(new, list):
        if len(ref) != len(new):
            yield f"{where}: {len(ref)} items against {len(new)}"
            return
        for i, (a, b) in enumerate(zip(ref, new)):
            yield from differences(a, b, f"{where}/{i}")
    elif isinstance(ref, bool) or isinstance(new, bool) or not (
            isinstance(ref, (int, float)) and isinstance(new, (int, float))):
        if ref != new:
            yield f"{where}: {ref!r} against {new!r}"
    elif not math.isclose(ref, new, rel_tol=1e-9, abs_tol=1e-12):
        yield f"{where}: {ref!r} against {new!r}"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        ref = json.load(f)
    with open(sys.argv[2]) as f:
        new = json.load(f)
    missing = [k for k in REQUIRED if k not in ref]
    if missing:
        sys.exit(f"the reference report lacks {missing}")
    if ref["status"] != "converged":
        sys.exit(f"the reference run did not converge: {ref['status']}")
    diffs = list(differences(ref, new))
    for d in diffs[:20]:
        print("differs:", d)
    if diffs:
        sys.exit(f"{len(diffs)} fields differ")
    print(f"same report: area {ref['area_cm2']:.4f} cm2, injected {ref['injected_cm3']:.4f} cm3, "
          f"volume {ref['volume_before_cm3']:.4f} -> {ref['volume_after_cm3']:.4f} cm3, "
          f"{ref['iterations']} iterations")


if __name__ == "__main__":
    main()
