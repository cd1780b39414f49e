"""Open versions of a head, as 3D photo systems deliver them: made by deleting triangles (and the
vertices no triangle uses) and written as PLY in the file's own unit."""
import numpy as np
import trimesh

from sites import HOLES, LANDMARKS

VARIANTS = ("neck-cut", "face", "face-eyes", "face-eyes-mouth", "flipped", "face-flipped")


def open_variant(mesh_file_units: trimesh.Trimesh, head: str, variant: str, mm_per_unit: float):
    """mesh in the file's unit -> the open copy (file unit). neck-cut: below the neck plane removed;
    face: also the back of the head (and the ears); face-eyes: + holes at both eyes; + mouth.
    flipped: the closed head with every triangle turned the other way (inside out);
    face-flipped: the face so turned (an open scan facing inward)."""
    h = HOLES[head]
    c = mesh_file_units.triangles_center
    if variant == "flipped":
        return trimesh.Trimesh(mesh_file_units.vertices, mesh_file_units.faces[:, ::-1], process=False)
    if variant == "face-flipped":
        face = open_variant(mesh_file_units, head, "face", mm_per_unit)
        return trimesh.Trimesh(face.vertices, face.faces[:, ::-1], process=False)
    drop = c[:, 1] < h["neck_max_y"]
    if variant != "neck-cut":
        drop |= c[:, 2] < h["face_min_z"]
    holes = []
    if variant in ("face-eyes", "face-eyes-mouth"):
        holes += h["eyes"]
    if variant == "face-eyes-mouth":
        holes += h["mouth"]
    for name, radius_mm in holes:
        drop |= np.linalg.norm(c - np.array(LANDMARKS[head][name]), axis=1) < radius_mm / mm_per_unit
    F = mesh_file_units.faces[~drop]
    used = np.unique(F)
    remap = np.full(len(mesh_file_units.vertices), -1)
    remap[used] = np.arange(len(used))
    return trimesh.Trimesh(mesh_file_units.vertices[used], remap[F], process=False)


def write_ply(mesh: trimesh.Trimesh, path: str):
    """Binary PLY, double coordinates (no precision lost against the closed file)."""
    V = np.asarray(mesh.vertices, "<f8")
    F = np.asarray(mesh.faces, "<i4")
    header = ("ply\nformat binary_little_endian 1.0\ncomment broad test set: open copy\n"
              f"element vertex {len(V)}\nproperty double x\nproperty double y\nproperty double z\n"
              f"element face {len(F)}\nproperty list uchar int vertex_indices\nend_header\n")
    rows = np.zeros(len(F), dtype=[("n", "u1"), ("i", "<i4", 3)])
    rows["n"] = 3
    rows["i"] = F
    with open(path, "wb") as f:
        f.write(header.encode())
        f.write(V.tobytes())
        f.write(rows.tobytes())
