"""3D Slicer markups (.mrk.json): the structure of resources/models/phantom-left-cheek.mrk.json."""
import json

import numpy as np

SCHEMA = ("https://raw.githubusercontent.com/slicer/slicer/main/Modules/Loadable/Markups/Resources/"
          "Schema/markups-schema-v1.0.3.json#")


def write_closed_curve(path, points_mm, label="C"):
    points = [{"id": str(i + 1), "label": f"{label}-{i + 1}", "locked": False,
               "position": [float(x) for x in p], "positionStatus": "defined", "selected": True,
               "visibility": True} for i, p in enumerate(points_mm)]
    doc = {"@schema": SCHEMA,
           "markups": [{"controlPoints": points, "coordinateSystem": "LPS", "coordinateUnits": "mm",
                        "labelFormat": f"{label}-%d", "locked": False, "type": "ClosedCurve"}]}
    with open(path, "w") as f:
        json.dump(doc, f, indent=2)


def read_points_mm(path):
    doc = json.load(open(path))
    m = doc["markups"][0]
    assert m.get("coordinateUnits", "mm") == "mm"
    return np.array([c["position"] for c in m["controlPoints"]], float)
