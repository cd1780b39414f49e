"""The volumetric reference for one site: skin patch -> tissue layer -> neo-Hookean equilibrium
around a fluid pocket of the requested volume.

Materials (parameters; defaults are mid-range literature values, to be read as orders of magnitude):
- skin (epidermis + dermis) E = 150 kPa: in-vivo indentation and suction of facial and forearm
  skin give roughly 0.1-0.3 MPa for the dermis (e.g. Flynn, Taberner & Nielsen 2011, Biomech Model
  Mechanobiol 10:27; Luboz et al. 2014, J Mech Behav Biomed Mater, for the face).
- fat (subcutaneous adipose) E = 2 kPa: 1-3 kPa in small-strain tests (Samani, Zubovits & Plewes
  2007, Phys Med Biol 52:1565, breast fat 3.2 kPa; Comley & Fleck 2012, Int J Solids Struct, ~1 kPa).
- nu = 0.45 for both: near-incompressible tissue, kept at 0.45 because P1 tets lock above it.
- Thickness 10 mm (2 mm skin over 8 mm fat), the order of malar soft tissue.
Gravity is left out (the fluid's weight, rho g h ~ 0.1 kPa over a 10 mm graft, is small against
the pocket pressure; the fast model is then run with --gravity off for a like-for-like comparison).
"""
from dataclasses import dataclass, field
import time

import numpy as np

import fluid_pocket
import neo_hookean
import pocket_solve
import quadratic_layer
import skin_patch
import tissue_layer


@dataclass
class ReferenceParams:
    h: float = 3.0              # lattice spacing (mm)
    order: int = 2              # 1: linear tets, 2: quadratic tets (see quadratic_layer)
    margin: float = 15.0        # surroundings beyond the outline (mm)
    thickness: float = 10.0     # soft tissue (mm)
    skin: float = 2.0           # skin part of it (mm)
    skin_layers: int = 1
    fat_layers: int = 2
    E_skin: float = 150.0       # kPa
    E_fat: float = 2.0          # kPa
    nu: float = 0.45
    load_steps: int = 5
    tol: float = 1e-6


@dataclass
class Reference:
    patch: object
    layer: object
    solution: object
    skin_V: np.ndarray          # deformed skin surface: nodes (all of the layer's; only skin_F's are used)
    skin_F: np.ndarray          # #S x 3 its triangles
    seconds: float
    info: dict = field(default_factory=dict)


def solve_reference(V, F, markers, volume_mm3, prm=ReferenceParams()):
    t0 = time.perf_counter()
    patch = skin_patch.cut_patch(V, F, markers, prm.margin, prm.h)
    layer = tissue_layer.extrude(patch, prm.thickness, prm.skin, prm.skin_layers, prm.fat_layers)
    if prm.order == 2:
        layer = quadratic_layer.to_quadratic(layer)
    E = np.where(layer.is_skin, prm.E_skin, prm.E_fat)
    material = neo_hookean.NeoHookean(layer.X, layer.tets, E, np.full(len(E), prm.nu))
    pocket = fluid_pocket.Pocket(layer.X, layer.pocket_faces)
    sol = pocket_solve.solve_pocket(material, pocket, layer.X, layer.fixed, volume_mm3,
                                    load_steps=prm.load_steps, tol=prm.tol)
    seconds = time.perf_counter() - t0
    info = {"nodes": len(layer.X), "tets": len(layer.tets), "order": prm.order, "newton": sol.newton_steps,
            "pressure_kpa": sol.pressure, "pocket_cm3": sol.volume / 1000}
    return Reference(patch, layer, sol, sol.x, layer.skin_faces, seconds, info)
