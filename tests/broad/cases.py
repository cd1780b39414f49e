"""The broad sets' cases, generated from a seed: random loops over the face, the fat-grafting
sites, and the cheek + sites on open copies of each head. Writes models and marker files into the
work folder and returns one dict per case."""
import os

import numpy as np
import trimesh

import open_heads
from markups import write_closed_curve
from sites import KINDS, LANDMARKS, SITES
from surface import closest, load_mm, local_normal, project_along, tangent_basis

CHEEK = ("cheek", 22.0, 18.0, 60.0, 6.0, 10)   # the open-head check: ~4.4 x 3.6 cm, 6 cm3


def ellipse_markers(mesh_mm, centre_mm, major, minor, axis_dir, count, rng=None, jitter=0.0):
    """count markers on an ellipse in the tangent plane at the surface point nearest centre,
    projected onto the surface along the local normal, in order (counter-clockwise seen from
    outside). axis_dir: a 3D direction the major axis follows (projected into the plane)."""
    c, _, _ = closest(mesh_mm, [centre_mm])
    c = c[0]
    n = local_normal(mesh_mm, c, radius_mm=max(6.0, 0.5 * minor))
    u, v = tangent_basis(n, np.asarray(axis_dir, float))
    angles = 2 * np.pi * np.arange(count) / count
    radii = np.ones(count)
    if rng is not None and jitter > 0:
        angles = angles + rng.uniform(-jitter, jitter, count) * 2 * np.pi / count
        radii = radii * rng.uniform(1 - jitter * 0.5, 1 + jitter * 0.5, count)
    planar = c + (major * radii * np.cos(angles))[:, None] * u + (minor * radii * np.sin(angles))[:, None] * v
    return project_along(mesh_mm, planar, n), c, n


def _front_samples(mesh_mm, rng, count, y_range):
    """Random surface points on the front and sides of the head (not the back, not the neck)."""
    pts, fid = trimesh.sample.sample_surface(mesh_mm, 20000, seed=int(rng.integers(1 << 31)))
    nz = mesh_mm.face_normals[fid][:, 2]
    ok = (nz > -0.1) & (pts[:, 1] > y_range[0]) & (pts[:, 1] < y_range[1])
    return pts[rng.choice(np.flatnonzero(ok), count, replace=False)]


def _write_case(cases, work, head, model, set_name, case_id, markers, volume, kind, extra=None):
    path = os.path.join(work, "markers", f"{case_id}.mrk.json")
    write_closed_curve(path, markers)
    case = {"id": case_id, "set": set_name, "head": head.name, "model": model, "units": head.units,
            "scale": head.scale, "mm_per_unit": head.mm_per_file_unit, "markers": path,
            "volume_cm3": round(float(volume), 2), "kind": kind}
    case.update(extra or {})
    cases.append(case)


def random_cases(head, mesh_mm, work, rng, count=40):
    """Loops of 6-12 markers on random ellipses (semi-axes 10-35 mm), the first ones centred on
    the eyes, nose, lips, ears and cheeks, the rest anywhere on the front of the head."""
    s = head.mm_per_file_unit
    marks = {k: np.array(p) * s for k, p in LANDMARKS[head.name].items()}
    # the face band: from below the chin to the top of the forehead
    y_range = (marks["mouth"][1] - 2.2 * (marks["eye_L"][1] - marks["mouth"][1]),
           marks["eye_L"][1] + 1.6 * (marks["eye_L"][1] - marks["mouth"][1]))
    centres = list(marks.items())
    rand = _front_samples(mesh_mm, rng, count - len(centres), y_range)
    centres += [(f"r{i:02d}", p) for i, p in enumerate(rand)]
    out = []
    for i, (where, centre) in enumerate(centres[:count]):
        a, b = sorted(rng.uniform(10.0, 35.0, 2))[::-1]
        k = int(rng.integers(6, 13))
        phi = rng.uniform(0, np.pi)
        axis = np.array([np.cos(phi), np.sin(phi), 0.3 * rng.uniform(-1, 1)])
        markers, _, _ = ellipse_markers(mesh_mm, centre, a, b, axis, k, rng, jitter=0.3)
        area_cm2 = np.pi * a * b / 100.0
        volume = max(0.3, area_cm2 * rng.uniform(0.15, 0.35))   # a cap 1.5-3.5 mm high on average
        _write_case(out, work, head, head.path, "random", f"{head.name}-random-{i:02d}-{where}", markers, volume,
                    where, {"markers_n": k, "semi_axes_mm": [round(float(a), 1), round(float(b), 1)]})
    return out


def site_markers(head, mesh_mm, kind, side):
    s = head.mm_per_file_unit
    if kind == "cheek":
        name, major, minor, angle, _, count = CHEEK
        centre = np.array(LANDMARKS[head.name][f"cheek_{side}"]) * s
    else:
        k = KINDS[kind]
        major, minor, angle, count = k.major_mm, k.minor_mm, k.angle_deg, k.markers
        centre = np.array(SITES[head.name][(kind, side)]) * s
    if side == "R":
        angle = 180.0 - angle   # mirror the left side's orientation
    axis = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle)), 0.0])
    markers, _, _ = ellipse_markers(mesh_mm, centre, major, minor, axis, count)
    return markers


def site_cases(head, mesh_mm, work, rng, model=None, set_name="sites", tag=""):
    out = []
    model = model or head.path
    keys = [("cheek", "L"), ("cheek", "R")] + list(SITES[head.name].keys())
    for kind, side in keys:
        vol = CHEEK[4] if kind == "cheek" else round(float(rng.uniform(*KINDS[kind].volume_cm3)), 1)
        markers = site_markers(head, mesh_mm, kind, side)
        _write_case(out, work, head, model, set_name, f"{head.name}{tag}-{kind}-{side}", markers, vol,
                    f"{kind}-{side}", {"variant": tag.strip("-") or "closed"})
    return out


# Which cases run on which open copy: all sites on the two that differ most (face only; face with
# eye and mouth holes), the two cheeks (the open-scan check) on every copy.
OPEN_PLAN = {"neck-cut": "cheeks", "face": "all", "face-eyes": "cheeks", "face-eyes-mouth": "all", "flipped": "all",
             "face-flipped": "cheeks"}


def open_cases(head, work, site_seed, closed_mm):
    """Per open variant: the model file, and the cheek (+ site) cases on it (markers and volumes
    as on the closed head: the sites' stream `site_seed` again, so the results can be compared)."""
    raw = trimesh.load(head.path, process=False, force="mesh")
    raw = trimesh.Trimesh(np.asarray(raw.vertices, float), np.asarray(raw.faces), process=False)
    out = []
    for variant in open_heads.VARIANTS:
        path = os.path.join(work, "models", f"{head.name}-{variant}.ply")
        open_heads.write_ply(open_heads.open_variant(raw, head.name, variant, head.mm_per_file_unit), path)
        cs = site_cases(head, closed_mm, work, np.random.default_rng(site_seed), model=path, set_name="open",
                        tag=f"-{variant}")
        out += cs if OPEN_PLAN[variant] == "all" else [c for c in cs if c["kind"].startswith("cheek-")]
    return out


def generate(heads, sets, work, seed):
    os.makedirs(os.path.join(work, "markers"), exist_ok=True)
    os.makedirs(os.path.join(work, "models"), exist_ok=True)
    cases = []
    for hi, head in enumerate(heads):
        mesh_mm = load_mm(head.path, head.mm_per_file_unit)
        # one stream per (head, set), so that one set's cases do not change with another's options
        if "random" in sets:
            cases += random_cases(head, mesh_mm, work, np.random.default_rng([seed, hi, 1]))
        if "sites" in sets:
            cases += site_cases(head, mesh_mm, work, np.random.default_rng([seed, hi, 2]))
        if "open" in sets:
            cases += open_cases(head, work, [seed, hi, 2], mesh_mm)
    return cases
