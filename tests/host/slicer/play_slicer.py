#!/usr/bin/env python3
"""Plays 3D Slicer's part in running planner-cli as a CLI module (the Slicer Execution Model):
reads `planner-cli run MODULE --xml`, checks it the way Slicer's ModuleDescriptionParser reads
it, writes the inputs as Slicer does (models as legacy .vtk with "3D Slicer output. SPACE=LPS",
markups as .mrk.json), launches planner-cli with the command line Slicer builds from the XML
(every parameter with its value or default, booleans as bare flags, hidden ones too, and
--returnparameterfile), follows the <filter-progress> lines, and reads the return-parameter file.
Runs fat grafting and then compare on its result.

Slicer runs the module's own executable: bin/slicer-modules/MODULE beside planner-cli.

usage: play_slicer.py PLANNER_CLI SOURCE_DIR WORK_DIR
"""
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import trimesh

cli, src, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
modules = Path(cli).parent / "slicer-modules"
work.mkdir(parents=True, exist_ok=True)
failures, checks = [], 0


def check(ok, what):
    global checks
    checks += 1
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


HEAD = ["category", "title", "description", "version", "documentation-url", "license", "contributor"]
SCALARS = {"integer", "double", "float", "boolean", "string"}
ENUMS = {"string-enumeration", "integer-enumeration", "double-enumeration", "float-enumeration"}
FILES = {"geometry", "image", "file", "pointfile", "transform", "table"}
KNOWN = SCALARS | ENUMS | FILES | {"directory", "point", "region"}


def read_description(module):
    done = subprocess.run([str(modules / module), "--xml"], capture_output=True, text=True)
    check(done.returncode == 0, f"{module} --xml exits 0")
    root = ET.fromstring(done.stdout)
    check(root.tag == "executable", f"{module}: root is <executable>")
    tags = [c.tag for c in root]
    check(tags[:len(HEAD)] == HEAD and all(t == "parameters" for t in tags[len(HEAD):]),
          f"{module}: {', '.join(HEAD)} and then <parameters> groups")
    params = []
    for group in root.iter("parameters"):
        check(group.find("label") is not None and group.find("description") is not None, f"{module}: a group has label and description")
        for p in group:
            if p.tag in ("label", "description"):
                continue
            name = p.findtext("name", "")
            check(p.tag in KNOWN, f"{module}: <{p.tag}> {name} is a parameter type Slicer knows")
            check(re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", name) is not None, f"{module}: name '{name}' is an identifier")
            check(p.findtext("label") and p.find("description") is not None, f"{module}: {name} has a label and a description")
            channel = p.findtext("channel")
            output = channel == "output"
            check(output or p.findtext("longflag"), f"{module}: {name} has a longflag (or is an output)")
            if p.tag in FILES:
                check(channel in ("input", "output") and p.get("fileExtensions"), f"{module}: {name} has a channel and fileExtensions")
            c = p.find("constraints")
            if c is not None:
                check([e.tag for e in c] == ["minimum", "maximum", "step"], f"{module}: {name}'s constraints are minimum, maximum, step")
                lo, hi = float(c.findtext("minimum")), float(c.findtext("maximum"))
                d = p.findtext("default")
                check(lo <= hi and (d is None or lo <= float(d) <= hi), f"{module}: {name}'s default lies in [{lo:g}, {hi:g}]")
            if p.tag in ENUMS:
                elements = [e.text for e in p.findall("element")]
                check(elements and p.findtext("default") in elements, f"{module}: {name}'s default is one of its elements")
            params.append(p)
    return params


def command_line(module, params, values, returns_file):
    """The arguments Slicer passes: each input parameter with a value, in the XML's order."""
    args = [str(modules / module)]
    for p in params:
        if p.findtext("channel") == "output" and p.tag not in FILES:
            continue  # a returned value
        name, flag = p.findtext("name"), "--" + p.findtext("longflag").lstrip("-")
        value = values.get(name, p.findtext("default"))
        if value is None or value == "":
            continue
        if p.tag == "boolean":
            if str(value).lower() == "true":
                args.append(flag)
        else:
            args += [flag, str(value)]
    return args + ["--returnparameterfile", str(returns_file)]


def launch(module, params, values):
    returns = work / f"{module}.returns.txt"
    returns.unlink(missing_ok=True)
    done = subprocess.run(command_line(module, params, values, returns), capture_output=True, text=True)
    check(done.returncode == 0, f"{module} runs as Slicer launches it (exit {done.returncode}) {done.stderr[-300:]}")
    progress = [float(x) for x in re.findall(r"<filter-progress>([0-9.eE+-]+)</filter-progress>", done.stdout)]
    check(len(progress) >= 2 and progress == sorted(progress) and progress[-1] == 1.0 and 0 <= progress[0],
          f"{module}: <filter-progress> rises to 1 ({len(progress)} lines)")
    check("<filter-start>" in done.stdout and "<filter-end>" in done.stdout, f"{module}: <filter-start> and <filter-end>")
    got = {}
    for line in returns.read_text().splitlines():
        key, _, value = line.partition(" = ")
        got[key.strip()] = float(value)
    wanted = [p.findtext("name") for p in params if p.findtext("channel") == "output" and p.tag not in FILES]
    return got, wanted


def write_slicer_vtk(mesh, path, space="LPS"):
    """A model as Slicer 5 saves it: legacy VTK 4.2 ASCII, "3D Slicer output. SPACE=..." header."""
    v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    with open(path, "w") as out:
        out.write(f"# vtk DataFile Version 4.2\n3D Slicer output. SPACE={space}\nASCII\nDATASET POLYDATA\n")
        out.write(f"POINTS {len(v)} double\n")
        out.writelines(f"{x!r} {y!r} {z!r}\n" for x, y, z in v.tolist())
        out.write(f"POLYGONS {len(f)} {4 * len(f)}\n")
        out.writelines(f"3 {a} {b} {c}\n" for a, b, c in f.tolist())


phantom = trimesh.load(src / "resources/models/phantom-head.ply", process=False, force="mesh")
model = work / "phantom.vtk"
write_slicer_vtk(phantom, model)
markers = src / "resources/models/phantom-left-cheek.mrk.json"

params = read_description("fat-grafting")
got, wanted = launch("fat-grafting", params, {"model": model, "markers": markers, "out": work / "fat-grafting",
                                              "volume_cm3": "10", "force": "true"})
check(sorted(got) == sorted(wanted), f"fat-grafting returns {sorted(got)}")
check(abs(got.get("injected_cm3", 0) - 10) < 1e-6, f"injected_cm3 = {got.get('injected_cm3')}")
result = work / "fat-grafting" / "result.vtk"
check(result.exists(), "the result is a .vtk, as the model Slicer passed")
check("SPACE=LPS" in result.read_bytes()[:200].decode(errors="replace"), "result.vtk says SPACE=LPS, as its input")

params = read_description("compare")
got, wanted = launch("compare", params, {"a": model, "b": result, "markers": markers, "out": work / "compare",
                                         "injected_cm3": "10", "force": "true"})
check(sorted(got) == sorted(wanted), f"compare returns {sorted(got)}")
check(abs(got.get("volume_between_everywhere_cm3", 0) - 10) < 0.1,
      f"compare finds the 10 cm3 again over the whole face: {got.get('volume_between_everywhere_cm3')}")

print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
