"""Where the facial fat-grafting sites and the landmarks are on each head: data, in the head file's
own frame and unit (phantom: mm; shared head: file units, 1 unit = 50 mm), snapped to the surface
(closest point) before use.

How they were found:
- phantom: from the generator's own feature table (resources/tools/make_phantom.cpp,
  faceFeatures(): nose ridge/tip, brow, eye sockets at azimuth +-0.36 / elevation 0.07, cheeks at
  +-0.58/-0.22, mouth line at elevation -0.43, chin at -0.68, ears at +-1.5/0). Each site's centre is
  an (azimuth, elevation) chosen relative to those features, turned into a point where the ray from
  the head's centre meets the mesh (the same construction the generator uses for its cheek loop).
- shared head: from a front-view render of the scan (rays along -z, Lambert shading, a 0.1-unit grid:
  tests/broad/render_landmarks.py draws these points over it). Read off the picture: closed eyelids
  at y~1.65 (x~0.45 left, -0.65 right), nose tip (-0.1, 1.05), nostrils y~0.95, mouth line y~0.43
  (corners x~0.37 / -0.55), chin y~-0.1, brows y~2.0, ears at the sides y 0.7..1.9; the face's
  midline is x~-0.1. z is where the front ray meets the scan; temples and ears: rays from the side.
  The repository's fixture tests/fixtures/head-left-cheek.mrk.json (x 0.36..1.04, y 0.28..1.12 in
  file units) agrees with the cheek placed here.
+x is the patient's left (L) on both heads; +y up; the face looks along +z.
"""
from dataclasses import dataclass


@dataclass(frozen=True)
class SiteKind:
    name: str
    major_mm: float      # semi-axis along `angle_deg`
    minor_mm: float
    angle_deg: float     # major axis, in the front (x,y) plane, for the LEFT side; 0 = along +x
    volume_cm3: tuple    # (low, high) typical for the site
    markers: int = 10


KINDS = {
    "malar": SiteKind("malar", 22.5, 17.5, 35.0, (3.0, 8.0)),
    "submalar": SiteKind("submalar", 20.0, 15.0, 20.0, (2.0, 5.0)),
    "temple": SiteKind("temple", 20.0, 15.0, 90.0, (3.0, 6.0)),
    "tear_trough": SiteKind("tear_trough", 15.0, 5.0, -20.0, (0.5, 1.0), 8),
    "nasolabial": SiteKind("nasolabial", 17.5, 6.0, -77.0, (1.0, 2.0), 8),
    "upper_lip": SiteKind("upper_lip", 22.0, 6.0, 0.0, (1.0, 2.0), 10),
    "lower_lip": SiteKind("lower_lip", 22.0, 6.0, 0.0, (1.0, 2.0), 10),
    "chin": SiteKind("chin", 20.0, 15.0, 0.0, (2.0, 5.0)),
    "prejowl": SiteKind("prejowl", 15.0, 10.0, -30.0, (1.0, 3.0), 8),
    "forehead": SiteKind("forehead", 40.0, 20.0, 0.0, (5.0, 10.0), 12),
}

# (kind, side) -> approximate centre in the file's frame and unit. side: L, R or C (midline).
SITES = {
    "phantom": {
        # (azimuth, elevation) -> point, see the docstring
        ("malar", "L"): (48.62, -6.71, 68.10), ("malar", "R"): (-48.62, -6.71, 68.10),        # (+-0.62, -0.08)
        ("submalar", "L"): (40.55, -30.72, 70.83), ("submalar", "R"): (-40.55, -30.72, 70.83),  # (+-0.52, -0.36)
        ("temple", "L"): (60.80, 16.71, 43.48), ("temple", "R"): (-60.80, 16.71, 43.48),      # (+-0.95, 0.22)
        ("tear_trough", "L"): (21.37, -4.16, 80.32), ("tear_trough", "R"): (-21.37, -4.16, 80.32),  # (+-0.26, -0.05)
        ("nasolabial", "L"): (13.95, -28.24, 81.26), ("nasolabial", "R"): (-13.95, -28.24, 81.26),  # (+-0.17, -0.33)
        ("upper_lip", "C"): (0.0, -32.21, 83.04),    # (0, -0.37)
        ("lower_lip", "C"): (0.0, -42.16, 79.04),    # (0, -0.49)
        ("chin", "C"): (0.0, -62.85, 77.72),         # (0, -0.68)
        ("prejowl", "L"): (20.70, -53.48, 72.00), ("prejowl", "R"): (-20.70, -53.48, 72.00),  # (+-0.28, -0.62)
        ("forehead", "C"): (0.0, 37.99, 78.64),      # (0, 0.45)
    },
    "shared": {
        ("malar", "L"): (0.70, 1.25, 1.826), ("malar", "R"): (-0.90, 1.25, 1.852),
        ("submalar", "L"): (0.62, 0.78, 1.972), ("submalar", "R"): (-0.82, 0.78, 2.007),
        ("temple", "L"): (1.25, 2.0, 1.15), ("temple", "R"): (-1.45, 2.0, 1.15),
        ("tear_trough", "L"): (0.30, 1.45, 1.862), ("tear_trough", "R"): (-0.50, 1.45, 1.894),
        ("nasolabial", "L"): (0.33, 0.70, 2.126), ("nasolabial", "R"): (-0.53, 0.70, 2.133),
        ("upper_lip", "C"): (-0.10, 0.52, 2.319),
        ("lower_lip", "C"): (-0.10, 0.33, 2.293),
        ("chin", "C"): (-0.10, -0.12, 2.266),
        ("prejowl", "L"): (0.38, 0.0, 2.064), ("prejowl", "R"): (-0.58, 0.0, 2.047),
        ("forehead", "C"): (-0.10, 2.45, 2.128),
    },
}

# Landmarks the random set centres some of its loops on (over folds: eyes, lips, nose, ears).
LANDMARKS = {
    "phantom": {
        "eye_L": (27.09, 5.39, 71.97), "eye_R": (-27.09, 5.39, 71.97),
        "nose_tip": (0.0, -21.81, 102.32), "nose_side_L": (8.60, -11.53, 95.26),
        "nose_side_R": (-8.60, -11.53, 95.26), "mouth": (0.0, -36.24, 79.02),
        "ear_L": (75.85, 0.0, 5.38), "ear_R": (-75.85, 0.0, 5.38),
        "cheek_L": (47.40, -19.34, 72.34), "cheek_R": (-47.40, -19.34, 72.34),
    },
    "shared": {
        "eye_L": (0.45, 1.65, 1.947), "eye_R": (-0.65, 1.65, 1.933),
        "nose_tip": (-0.10, 1.05, 2.578), "nose_side_L": (0.12, 1.30, 2.129),
        "nose_side_R": (-0.32, 1.30, 2.227), "mouth": (-0.10, 0.43, 2.241),
        "ear_L": (1.394, 1.25, 0.105), "ear_R": (-1.542, 1.25, 0.171),
        "cheek_L": (0.70, 0.70, 1.921), "cheek_R": (-0.90, 0.70, 1.954),
    },
}

# Open versions: holes cut around these (file units), and the planes of the cuts.
HOLES = {
    # eye holes and mouth hole: radius in mm around the landmark
    "phantom": {"eyes": [("eye_L", 12.0), ("eye_R", 12.0)], "mouth": [("mouth", 9.0)],
                "face_min_z": 20.0, "neck_max_y": -85.0},
    "shared": {"eyes": [("eye_L", 12.0), ("eye_R", 12.0)], "mouth": [("mouth", 10.0)],
               "face_min_z": 0.9, "neck_max_y": -1.0},
}
