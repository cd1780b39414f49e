"""The heads the broad sets run on: where the file is, how the CLI loads it, and the factor that
takes the file's own coordinates to the millimetres the marker files use (the CLI's store frame:
file unit x --scale, in --units)."""
import os
from dataclasses import dataclass

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SHARED = os.path.abspath(os.path.join(REPO, "..", "shared", "models", "lee-perry-smith-head.ply"))

_MM_PER_UNIT = {"mm": 1.0, "cm": 10.0, "dm": 100.0, "m": 1000.0}


@dataclass(frozen=True)
class Head:
    name: str       # "phantom" | "shared"
    path: str       # the closed PLY
    units: str      # --units
    scale: float    # --scale

    @property
    def mm_per_file_unit(self) -> float:
        return _MM_PER_UNIT[self.units] * self.scale


PHANTOM = Head("phantom", os.path.join(REPO, "resources", "models", "phantom-head.ply"), "mm", 1.0)
# 1 file unit ~ 0.5 dm (shared/models/README.md): --units dm --scale 0.5, so 1 unit = 50 mm.
SHARED_HEAD = Head("shared", SHARED, "dm", 0.5)


def heads(which: str):
    """which: phantom | shared | both. The shared head only where ../shared is present."""
    out = []
    if which in ("phantom", "both"):
        out.append(PHANTOM)
    if which in ("shared", "both") and os.path.exists(SHARED):
        out.append(SHARED_HEAD)
    return out
