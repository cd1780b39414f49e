"""Surface queries on a head in millimetres (trimesh): load, closest point, local normal, projection
of a point onto the surface along a normal. V #V x 3 (mm), F #F x 3."""
import numpy as np
import trimesh


def load_mm(path: str, mm_per_unit: float) -> trimesh.Trimesh:
    """The mesh as the file has it (no merging, no reordering: vertex i stays vertex i), in mm."""
    m = trimesh.load(path, process=False, force="mesh")
    return trimesh.Trimesh(np.asarray(m.vertices, float) * mm_per_unit, np.asarray(m.faces, np.int64),
                           process=False)


def closest(mesh: trimesh.Trimesh, points):
    """(closest points #P x 3, distances #P, triangle ids #P)."""
    p, d, t = trimesh.proximity.closest_point(mesh, np.atleast_2d(np.asarray(points, float)))
    return p, d, t


def local_normal(mesh: trimesh.Trimesh, point, radius_mm=8.0):
    """Area-weighted mean face normal within radius of point: a tangent plane that does not follow
    every facet."""
    c = mesh.triangles_center
    near = np.linalg.norm(c - point, axis=1) < radius_mm
    if not near.any():
        near = np.argmin(np.linalg.norm(c - point, axis=1), keepdims=True)
    n = (mesh.face_normals[near] * mesh.area_faces[near, None]).sum(0)
    return n / np.linalg.norm(n)


def project_along(mesh: trimesh.Trimesh, points, normal, reach_mm=40.0):
    """Each point moved onto the surface along +-normal (the hit nearest the point); the closest
    surface point where the line misses."""
    points = np.atleast_2d(points)
    origins = points + normal * reach_mm
    dirs = np.tile(-normal, (len(points), 1))
    locs, rays, _ = mesh.ray.intersects_location(origins, dirs, multiple_hits=True)
    out, _, _ = closest(mesh, points)
    best = np.full(len(points), np.inf)
    for loc, r in zip(locs, rays):
        d = np.linalg.norm(loc - points[r])
        if d < best[r] and d < reach_mm:
            best[r] = d
            out[r] = loc
    return out


def tangent_basis(normal, toward):
    """Unit (u, v) spanning the plane normal to `normal`, u the projection of `toward`."""
    u = toward - normal * np.dot(toward, normal)
    if np.linalg.norm(u) < 1e-9:
        u = np.cross(normal, [0.0, 0.0, 1.0]) if abs(normal[2]) < 0.9 else np.cross(normal, [1.0, 0.0, 0.0])
    u = u / np.linalg.norm(u)
    return u, np.cross(normal, u)
