"""Runs one case through the real planner-cli and records what it did: exit code, stdout, stderr,
wall time, and the export folder (report.json, result.ply, region-*.ply)."""
import json
import os
import shutil
import subprocess
import time


def run_case(cli, case, out_dir, timeout_s=60.0):
    if os.path.exists(out_dir):
        shutil.rmtree(out_dir)
    cmd = [cli, "run", "fat-grafting", "--model", case["model"], "--units", case["units"],
           "--scale", repr(case["scale"]), "--markers", case["markers"],
           "--volume-cm3", repr(case["volume_cm3"]), "--out", out_dir]
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s)
        rc, stdout, stderr, hung = p.returncode, p.stdout, p.stderr, False
    except subprocess.TimeoutExpired as e:
        rc, hung = None, True
        stdout = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        stderr = e.stderr.decode() if isinstance(e.stderr, bytes) else (e.stderr or "")
    wall = time.monotonic() - t0
    report = None
    rp = os.path.join(out_dir, "report.json")
    if os.path.exists(rp):
        try:
            report = json.load(open(rp))
        except ValueError:
            report = None
    return {"rc": rc, "hung": hung, "stdout": stdout, "stderr": stderr, "wall_s": wall, "report": report,
            "out": out_dir, "cmd": cmd}


# Messages that are a C++ exception's own text, not a cause a surgeon can act on: a crash.
INTERNAL = ("Segmentation", "Aborted", "terminate called", "std::", "bad_alloc", "unordered_map::at", "map::at",
            "vector::_M_range_check", "basic_string", "out_of_range",
            "internal error")  # planner-cli's own word for them since issue 12 (exit code 4)


def is_internal(message: str) -> bool:
    return any(w in (message or "") for w in INTERNAL)


def outcome(run):
    """success | refused (non-zero exit or error status, with a message) | crash | hang.
    A success can still be wrong: that is for the measurements to say."""
    if run["hung"]:
        return "hang", ""
    rc = run["rc"]
    msg = (run["stderr"] or "").strip().splitlines()
    msg = msg[-1] if msg else ""
    if rc is not None and rc < 0:
        return "crash", f"signal {-rc}"
    if rc == 0 and run["report"] is not None:
        status = run["report"].get("status", "")
        if status in ("error", "failed", "infeasible"):
            return "refused", run["report"].get("message", "") or status
        return "success", ""
    if rc == 0:
        return "crash", "exit 0 without report.json"
    if not msg:
        return "crash", f"exit {rc} without a message"
    if is_internal(msg):
        return "crash", f"internal error: {msg}"
    return "refused", msg
