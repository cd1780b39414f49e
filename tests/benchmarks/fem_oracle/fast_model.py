"""Runs the fast model (planner-cli, the C++ pipeline) on the same model, outline and volume and
reads its result: result.ply is the whole model with the region deformed, in the input's unit."""
import json
import os
import shutil
import subprocess
import time

import mesh_files


def run_fast_model(cli, model, units, scale, markers, volume_cm3, out_dir, extra=()):
    """Returns (V_mm #V x 3, F #F x 3, report dict, wall seconds)."""
    if os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    cmd = [cli, "run", "fat-grafting", "--model", model, "--units", units, "--scale", repr(scale),
           "--markers", markers, "--volume-cm3", repr(volume_cm3), "--out", out_dir, *extra]
    t = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.perf_counter() - t
    if done.returncode != 0:
        raise RuntimeError(f"planner-cli failed ({done.returncode}): {done.stderr.strip()[-500:]}")
    V, F = mesh_files.read_model_mm(os.path.join(out_dir, "result.ply"), units, scale)
    report = json.load(open(os.path.join(out_dir, "report.json")))
    return V, F, report, seconds
