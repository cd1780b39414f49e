#!/usr/bin/env python3
"""The compare module's numbers against an independent implementation (trimesh), headless.

A realistic bump: planner-cli's fat-grafting run on the phantom (10 cm3 into the left cheek).
Its result is moved by a known rigid motion and compared with the phantom by planner-cli's
compare run. Checked here, without the module's code:
  - the alignment: the exported surface is back where the fat-grafting result was (RMS over the
    vertices away from the graft <= 0.1 mm);
  - the distance map: every exported "quality" (and CSV distance_mm) equals the distance of that
    vertex to trimesh's closest point on the phantom, with the sign of the face normal there,
    within 1e-5 mm (float32), and the PLY and the CSV agree;
  - the volume: volume_between_everywhere_cm3 equals trimesh's volume difference of the two
    closed meshes (the injected 10 cm3) within 1 %; the volume inside the outline is positive
    and smaller than that (the feathering band lies outside the outline);
  - remeshed and open: B subdivided (another topology), both cropped to the face, compared again:
    the map against trimesh on the crop (1e-5 mm), the volume inside the outline as on the
    closed meshes (1 %);
  - the mirror: the graft on the left cheek is found as the right cheek's deficit against the
    mirrored left, inside the mirrored outline, within 5 % of the graft's own volume inside the
    left outline (the phantom is symmetric; with --with-head, also on the shared head scan, where
    the deficit of the scan without the graft, its natural asymmetry, is subtracted: about 10 s
    more, so not in CTest, where job_test.cpp measures the same on the head with a known bump);
  - map.png is a PNG of the size drawn (its pixels: map_image_test.cpp);
  - the usage errors exit with 2 and an unusable --out with 1.
Usage: independent_check.py --cli PLANNER_CLI --source REPO --work DIR [--with-head]
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

import numpy as np
import trimesh


def run(cmd, expect=0):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != expect:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}, expected {expect}\n{p.stderr[-2000:]}")
    return p


def rotation(axis, degrees):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    a = np.radians(degrees)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(a) * k + (1 - np.cos(a)) * k @ k


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--with-head", action="store_true")
    args = ap.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    phantom = os.path.join(args.source, "resources/models/phantom-head.ply")
    markers = os.path.join(args.source, "resources/models/phantom-left-cheek.mrk.json")
    fg = os.path.join(args.work, "fat-grafting")
    run([args.cli, "run", "fat-grafting", "--model", phantom, "--units", "mm", "--markers", markers,
         "--volume-cm3", "10", "--out", fg])
    grafted = trimesh.load(os.path.join(fg, "result.ply"), process=False)
    before = trimesh.load(phantom, process=False)

    # The known motion: 4 degrees about a tilted axis, 5 mm off.
    R = rotation([0.2, 1.0, 0.3], 4.0)
    t = np.array([5.0, -2.0, 3.0])
    moved = grafted.copy()
    moved.vertices = grafted.vertices @ R.T + t
    moved_path = os.path.join(args.work, "grafted-moved.ply")
    moved.export(moved_path)

    out = os.path.join(args.work, "compare")
    run([args.cli, "run", "compare", "--a", phantom, "--b", moved_path, "--units", "mm", "--markers", markers,
         "--injected-cm3", "10", "--out", out])
    report = json.load(open(os.path.join(out, "report.json")))
    ply = trimesh.load(os.path.join(out, "compared.ply"), process=False)
    quality = np.asarray(ply.metadata["_ply_raw"]["vertex"]["data"]["quality"], float)
    rows = list(csv.DictReader(open(os.path.join(out, "distances.csv"))))
    csv_d = np.array([float(r["distance_mm"]) for r in rows])
    csv_xyz = np.array([[float(r["x"]), float(r["y"]), float(r["z"])] for r in rows])
    failures = []

    # Alignment: back where the fat-grafting result was, away from the graft (the moved patch).
    used = np.unique(grafted.faces)  # the result keeps scan vertices the remeshing took out, unused
    away = np.zeros(len(grafted.vertices), bool)
    away[used] = True
    # Away from the graft: farther than 50 mm from the markers' mean (the patch is ~25 mm across).
    cheek = np.mean([p["position"] for p in json.load(open(markers))["markups"][0]["controlPoints"]], axis=0)
    far = np.linalg.norm(grafted.vertices - cheek, axis=1) > 50.0
    away &= far
    rms = float(np.sqrt(np.mean(np.sum((ply.vertices[away] - grafted.vertices[away]) ** 2, axis=1))))
    print(f"alignment: RMS {rms:.2e} mm over {away.sum()} vertices away from the graft "
          f"(module: icp_rms_mm {report['alignment']['icp_rms_mm']:.2e}, {report['alignment']['icp_iterations']} iterations)")
    if not rms <= 0.1:
        failures.append(f"alignment RMS {rms} mm > 0.1")

    # Distance map: trimesh's closest points on the phantom (its own BVH), signed by the face normal
    # there where that is unambiguous (the offset within 60° of it), else compared unsigned.
    # (trimesh.proximity.signed_distance would take ~8 s for its inside test: CTest time.)
    closest, dist, tri = trimesh.proximity.closest_point(before, ply.vertices[used])
    offset = ply.vertices[used] - closest
    along = np.einsum("ij,ij->i", offset, before.face_normals[tri])
    clear = np.abs(along) > 0.5 * dist
    sd = np.where(clear, np.sign(along) * dist, np.sign(quality[used]) * dist)
    err = float(np.max(np.abs(sd - quality[used])))
    err_csv = float(np.max(np.abs(csv_d - quality)))
    xyz = float(np.max(np.abs(csv_xyz - ply.vertices)))
    print(f"distance map: max |module - trimesh| {err:.2e} mm over {len(used)} vertices ({int(clear.sum())} signed by trimesh) "
          f"(quality is float32: ~1e-6 relative); PLY vs CSV {err_csv:.2e} mm, positions {xyz:.2e} mm")
    tolerance = 1e-6 * max(1.0, float(np.max(np.abs(sd))))
    if not err <= max(tolerance, 1e-5):
        failures.append(f"distance map differs from trimesh by {err} mm")
    if not err_csv <= 1e-5 or not xyz <= 1e-9:
        failures.append("PLY and CSV disagree")

    # Volume: the closed meshes' volume difference (trimesh) is the injected volume.
    truth = (grafted.volume - before.volume) / 1000.0
    everywhere = report["volume_between_everywhere_cm3"]
    inside = report["volume_between_cm3"]
    print(f"volume: trimesh difference {truth:.4f} cm3, module everywhere {everywhere:.4f} cm3 "
          f"({100 * (everywhere - truth) / truth:+.3f} %), inside the outline {inside:.4f} cm3, "
          f"retention {report['follow_up']['retention_percent']:.1f} %")
    if abs(everywhere - truth) > 0.01 * abs(truth):
        failures.append(f"volume everywhere {everywhere} vs trimesh {truth}")
    if not 0 < inside < everywhere:
        failures.append(f"volume inside the outline {inside} not in (0, {everywhere})")

    # The map's picture, drawn headless: a PNG (signature, IHDR first) of the size map_image.h draws.
    png = open(os.path.join(out, "map.png"), "rb").read()
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    print(f"map.png: {len(png)} bytes, {width} x {height}")
    if png[:8] != b"\x89PNG\r\n\x1a\n" or png[12:16] != b"IHDR" or (width, height) != (900, 830):
        failures.append("map.png is not the 900 x 830 PNG expected")

    # Remeshed and open: B subdivided by trimesh (another topology) and both cropped to the face
    # (z > 0, A a little wider), compared again; the map against trimesh on the crop, the volume
    # inside the outline the same as on the closed meshes (within 1 %).
    def crop(mesh, z, any_corner):
        keep = mesh.vertices[mesh.faces][:, :, 2] > z
        keep = keep.any(axis=1) if any_corner else keep.all(axis=1)
        part = trimesh.Trimesh(mesh.vertices, mesh.faces[keep], process=False)
        part.remove_unreferenced_vertices()
        return part
    finer = trimesh.Trimesh(*trimesh.remesh.subdivide(grafted.vertices, grafted.faces), process=False)
    open_b = crop(finer, 0.0, False)
    open_b.vertices = open_b.vertices @ R.T + t
    open_a = crop(before, 0.0, True)
    open_b_path, open_a_path = os.path.join(args.work, "open-b.ply"), os.path.join(args.work, "open-a.ply")
    open_b.export(open_b_path)
    open_a.export(open_a_path)
    out_open = os.path.join(args.work, "compare-open")
    run([args.cli, "run", "compare", "--a", open_a_path, "--b", open_b_path, "--units", "mm", "--markers", markers, "--out", out_open])
    report_open = json.load(open(os.path.join(out_open, "report.json")))
    ply_open = trimesh.load(os.path.join(out_open, "compared.ply"), process=False)
    q_open = np.asarray(ply_open.metadata["_ply_raw"]["vertex"]["data"]["quality"], float)
    rows_open = list(csv.DictReader(open(os.path.join(out_open, "distances.csv"))))
    covered = np.array([r["covered"] == "1" for r in rows_open])
    closest, dist, tri = trimesh.proximity.closest_point(open_a, ply_open.vertices[covered])
    along = np.einsum("ij,ij->i", ply_open.vertices[covered] - closest, open_a.face_normals[tri])
    clear = np.abs(along) > 0.5 * dist
    sd = np.where(clear, np.sign(along) * dist, np.sign(q_open[covered]) * dist)
    err_open = float(np.max(np.abs(sd - q_open[covered])))
    inside_open = report_open["volume_between_cm3"]
    print(f"remeshed ({len(open_b.vertices)} vertices) and open: max |module - trimesh| {err_open:.2e} mm over {int(covered.sum())} "
          f"covered vertices ({int((~covered).sum())} beside A's border); inside the outline {inside_open:.4f} cm3 against "
          f"{inside:.4f} closed ({100 * (inside_open - inside) / inside:+.3f} %); ICP rms {report_open['alignment']['icp_rms_mm']:.2e} mm")
    if not err_open <= 1e-5 * max(1.0, float(np.max(np.abs(sd)))):
        failures.append(f"remeshed/open distance map differs from trimesh by {err_open} mm")
    if abs(inside_open - inside) > 0.01 * abs(inside):
        failures.append(f"remeshed/open volume inside {inside_open} vs {inside}")

    # Mirror: the left graft is the right cheek's deficit.
    def mirrored_markers(src, dst, n, d):
        m = json.load(open(src))
        for p in m["markups"][0]["controlPoints"]:
            x = np.array(p["position"], float)
            p["position"] = list(x - 2 * (np.dot(n, x) - d) * np.asarray(n, float))
        json.dump(m, open(dst, "w"))

    def mirror_case(name, model, left, load, fg_result):
        work = os.path.join(args.work, name)
        os.makedirs(work)
        plain = os.path.join(work, "plain")
        run([args.cli, "run", "compare", "--a", model, "--mirror", *load, "--out", plain])
        plane = json.load(open(os.path.join(plain, "report.json")))["mirror"]
        right = os.path.join(work, "right.mrk.json")
        mirrored_markers(left, right, plane["plane_normal"], plane["plane_offset_mm"])
        deficits = []
        for which, a in (("before", model), ("grafted", fg_result)):
            o = os.path.join(work, "mirror-" + which)
            run([args.cli, "run", "compare", "--a", a, "--mirror", "--markers", right, *load, "--out", o])
            deficits.append(json.load(open(os.path.join(o, "report.json")))["deficit_cm3"])
        g = os.path.join(work, "graft")
        run([args.cli, "run", "compare", "--a", model, "--b", fg_result, "--align", "none", "--markers", left, *load, "--out", g])
        graft = json.load(open(os.path.join(g, "report.json")))["volume_between_cm3"]
        found = deficits[1] - deficits[0]
        print(f"mirror ({name}): deficit {deficits[1]:.4f} cm3 - natural asymmetry {deficits[0]:.4f} = {found:.4f} cm3; "
              f"the graft inside the left outline {graft:.4f} cm3 ({100 * (found - graft) / graft:+.2f} %)")
        if abs(found - graft) > 0.05 * abs(graft):
            failures.append(f"mirror ({name}): {found} vs {graft}")

    mirror_case("mirror-phantom", phantom, markers, ["--units", "mm"], os.path.join(fg, "result.ply"))
    head = os.path.join(args.source, "..", "shared", "models", "lee-perry-smith-head.ply")
    if args.with_head and os.path.exists(head):
        head_markers = os.path.join(args.source, "tests/fixtures/head-left-cheek.mrk.json")
        load = ["--units", "dm", "--scale", "0.5"]
        head_fg = os.path.join(args.work, "fat-grafting-head")
        run([args.cli, "run", "fat-grafting", "--model", head, *load, "--markers", head_markers, "--volume-cm3", "10",
             "--out", head_fg])
        mirror_case("mirror-head", head, head_markers, load, os.path.join(head_fg, "result.ply"))
    else:
        print("mirror (shared head): not run (--with-head, and ../shared/models/lee-perry-smith-head.ply)")

    # Conventions: usage errors exit 2, an unusable --out exits 1 (before any work).
    run([args.cli, "run", "compare", "--a", phantom, "--out", out + "-x"], expect=2)  # neither --b nor --mirror
    run([args.cli, "run", "compare", "--a", phantom, "--b", moved_path, "--keep-fraction", "2", "--out", out + "-x"], expect=2)
    run([args.cli, "run", "compare", "--a", phantom, "--b", moved_path, "--bogus", "1", "--out", out + "-x"], expect=2)
    open(os.path.join(args.work, "a-file"), "w").write("x")
    run([args.cli, "run", "compare", "--a", phantom, "--b", moved_path, "--out", os.path.join(args.work, "a-file")], expect=1)

    if failures:
        sys.exit("FAIL: " + "; ".join(failures))
    print("OK")


if __name__ == "__main__":
    main()
