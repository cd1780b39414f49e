#!/usr/bin/env python3
"""list_report_differences.py A.json B.json: every field of two reports that differs at all.

compare_reports.py decides whether two trees gave the same result (numbers to 9 digits, the
run's names left out); this lists, for a person, exactly what differs: the ignored fields
(paths, hashes, seconds) too, and numbers down to the last bit. Always exits 0.
"""
import json
import sys


def walk(a, b, where=""):
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            yield from walk(a.get(key), b.get(key), f"{where}/{key}")
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            yield from walk(x, y, f"{where}/{i}")
    elif a != b or type(a) is not type(b):
        yield f"{where}: {a!r} | {b!r}"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        a = json.load(f)
    with open(sys.argv[2]) as f:
        b = json.load(f)
    diffs = list(walk(a, b))
    print(f"  fields that differ at all (first | second): {len(diffs)}")
    for d in diffs:
        print("    " + d)


if __name__ == "__main__":
    main()
